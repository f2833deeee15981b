#pragma once
/// \file
/// Fits the smooth Cd(Mach) model (SmoothCd) to a Cd table (CdTable).
///
/// Model form: a smoothing cubic B-spline with flat ends (see fit/spline_fit.hpp).
/// The breakpoints are the table's Mach nodes plus `knots_per_interval - 1` evenly
/// spaced ones inside each interval. The data are the table nodes (weight 1 or
/// `node_weights`) plus `infill_per_interval` points per interval taken from the
/// table's monotone PCHIP interpolant (weight `infill_weight`). The infill holds the
/// spline to the monotone reconstruction between nodes, so it cannot ring around the
/// sharp transonic peak. The curvature penalty `smoothing` damps what is left.
/// Why a B-spline rather than a sum of bumps: the fit is linear in its coefficients
/// (one global minimum, deterministic, no start-value dependence), its locality
/// follows the peak without disturbing the flat sub- and hypersonic plateaus, and C2
/// holds by construction.

#include <string>
#include <vector>

#include "ascendo/vehicle/smooth_cd.hpp"
#include "ascendo/fit/spline_fit.hpp"
#include "ascendo/vehicle/aero.hpp"

namespace ascendo {

struct CdFitOptions {
  int knots_per_interval = 3;    ///< spans per table interval (>= 1)
  int infill_per_interval = 8;   ///< PCHIP samples inside each interval (>= 0)
  double infill_weight = 0.5;    ///< weight of an infill sample (a node weighs 1)
  std::vector<double> node_weights;  ///< per-row weights (empty: all 1)
  double smoothing = 1e-7;       ///< lambda, Mach units: integral of (d2Cd/dM2)^2 dM
  RobustLoss loss{LossKind::kHuber, 0.01};  ///< the table is read off a figure
  void validate(const std::string& context) const;  ///< throws InputError
};

/// Fit quality. Errors are absolute (fit - table).
struct CdFitReport {
  ErrorStats nodes;               ///< at the table nodes
  std::vector<BandStats> bands;   ///< nodes by Mach band
  ErrorStats vs_interpolant;      ///< dense grid vs the table's PCHIP (every 0.001 Mach)
  double overshoot = 0.0;         ///< max(fit) - max(table) on the dense grid (>0: above)
  double undershoot = 0.0;        ///< min(table) - min(fit) on the dense grid (>0: below)
};

struct CdFitResult {
  SmoothCd model;
  SplineFitSummary summary;
  CdFitReport report;
  CdFitOptions options;
  std::string source;             ///< the table's source (file path)
  std::string content_hash;       ///< of the table's nodes (fit/fit_key.hpp)
};

/// Fits `table`; throws InputError for bad options, SolveError if Ceres fails.
CdFitResult fit_cd(const CdTable& table, const CdFitOptions& options = {});

/// Mach bands used in the report: subsonic [0, 0.8), transonic [0.8, 1.2),
/// supersonic [1.2, 4), hypersonic [4, inf).
std::vector<BandStats> cd_bands();

}  // namespace ascendo
