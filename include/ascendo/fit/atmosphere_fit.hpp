#pragma once
/// \file
/// Fits SmoothAtmosphere to a standard atmosphere (ARDC 1959, US 1976 or any model
/// given as a function of altitude), with the same code for every model.
///
/// Model form: clamped cubic B-splines in altitude, with natural ends, for
/// ln(density) and ln(pressure) (both strictly decreasing by construction) and for
/// temperature and speed of sound (free). The knots are spaced per altitude segment:
/// by default 1 km up to 130 km, where the layer boundaries put slope kinks into
/// every quantity and the density falls by a factor e every 6-8 km; 5 km up to
/// 300 km; 10 km up to 700 km. The samples are taken from the model,
/// `samples_per_span` per knot span. A small curvature penalty regularises the
/// splines where the data leave them free; the accuracy is set by the knot spacing.
/// Fitting ln(rho) makes the least-squares error a relative density error, which is
/// what the targets are stated in.
///
/// The fit quality is measured on a check grid (every `check_spacing_m`) that is
/// finer than, and offset from, the fitting samples: relative errors
/// (fit/model - 1) of density, pressure, temperature and speed of sound, per
/// altitude band.

#include <functional>
#include <string>
#include <vector>

#include "ascendo/environment/atmosphere.hpp"
#include "ascendo/environment/smooth_atmosphere.hpp"
#include "ascendo/fit/spline_fit.hpp"

namespace ascendo {

/// Knots every `spacing_m` from the previous segment's top up to `top_m`.
struct KnotSegment {
  double top_m = 0.0;
  double spacing_m = 0.0;
};

struct AtmosphereFitOptions {
  double bottom_m = 0.0;
  std::vector<KnotSegment> knots{{130e3, 1e3}, {300e3, 5e3}, {700e3, 10e3}};
  int samples_per_span = 8;
  /// Curvature penalties, with altitude in km: lambda * integral (f'')^2 dh_km.
  double log_density_smoothing = 1e-3;
  double log_pressure_smoothing = 1e-3;
  double temperature_smoothing = 1e-3;
  double speed_of_sound_smoothing = 1e-3;
  RobustLoss loss;                   ///< none by default: the models are exact
  double check_spacing_m = 50.0;     ///< statistics grid
  std::vector<double> band_edges_m{0.0, 50e3, 90e3, 120e3, 200e3, 400e3, 700e3};
  double split_m = 120e3;            ///< the targets: <= 1 % below, <= 5 % above
  void validate(const std::string& context) const;  ///< throws InputError
  double top_m() const { return knots.empty() ? bottom_m : knots.back().top_m; }
};

/// Relative errors (fit / model - 1), overall and per band.
struct QuantityReport {
  ErrorStats all;
  std::vector<BandStats> bands;
  ErrorStats below_split;  ///< altitude < split_m
  ErrorStats above_split;  ///< altitude >= split_m
};

struct AtmosphereFitReport {
  QuantityReport density, pressure, temperature, speed_of_sound;
};

struct AtmosphereFitResult {
  SmoothAtmosphere model;
  SplineFitSummary log_density_fit, log_pressure_fit, temperature_fit, speed_of_sound_fit;
  AtmosphereFitReport report;
  AtmosphereFitOptions options;
  std::string source;       ///< model name ("ardc1959", "us1976", ...)
  std::string content_hash; ///< of the model's values (fit/fit_key.hpp)
  bool converged() const {
    return log_density_fit.converged && log_pressure_fit.converged &&
           temperature_fit.converged && speed_of_sound_fit.converged;
  }
};

/// The model to fit, as a function of geometric altitude in metres.
using AtmosphereSampler = std::function<AtmosphereState<double>(double altitude_m)>;

/// Fits `model`; `source` names it (error messages, metadata). Throws InputError for
/// bad options or a model that returns non-finite or non-positive values, and
/// SolveError if Ceres fails.
AtmosphereFitResult fit_atmosphere(const AtmosphereSampler& model, const std::string& source,
                                   const AtmosphereFitOptions& options = {});

/// Fits a named standard atmosphere ("ardc1959", "us1976"; see
/// atmosphere_from_name in environment/atmosphere.hpp).
AtmosphereFitResult fit_atmosphere(const std::string& model_name,
                                   const AtmosphereFitOptions& options = {});

}  // namespace ascendo
