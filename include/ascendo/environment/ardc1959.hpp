#pragma once
/// \file
/// ARDC Model Atmosphere 1959 (Minzner, Champion & Pond, AFCRC-TR-59-267), the
/// atmosphere of Murcia-Piñeros & Portilla (2013), with a documented continuation.
///
/// 0 to 105 km' geopotential (0 to 106.76 km geometric): seven layers linear in the
/// molecular-scale temperature T_M over geopotential altitude h' = r0 z / (r0 + z),
/// r0 = 6356.766 km: bases 0, 11, 25, 47, 53, 79, 90 km', top 105 km', gradients
/// −6.5, 0, +3.0, 0, −4.5, 0, +4.0 K/km'; T0 = 288.16 K, P0 = 101325 Pa, g0 = 9.80665.
///     P = P_b (T_b / T_M)^(g0 / (R L))   or   P_b exp(−g0 (h' − h'_b) / (R T_b)),
///     ρ = P / (R T_M),    a = sqrt(γ R T_M),   γ = 1.4.
/// The gas constant is R = 287.04 J/(kg·K). The model's stated constants,
/// R* = 8314.36 J/(kmol·K) and M0 = 28.966, give R*/M0 = 287.0386; with that value the
/// published ρ(20 km), P(20 km), ρ(50 km) and P(50 km) are missed in the fifth figure
/// (e.g. P(50 km) = 87.855 Pa against the published 87.858). All check values come out
/// to the published five figures exactly when R exceeds R*/M0 by 3.7 to 5.2 ppm; R*/M0
/// rounded to five figures, 287.04 (4.9 ppm), is such a value. See
/// docs/model-atmosphere.md.
/// `temperature_K` is the molecular-scale temperature T_M (equal to the kinetic
/// temperature where M = M0).
///
/// Above 105 km' (106.76 km geometric) to 700 km: the U.S. Standard Atmosphere 1976
/// profile, scaled by constant factors so that pressure and density are continuous
/// at the join: P = f_P P76(z), ρ = f_ρ ρ76(z), with f = ARDC / US76 at the join
/// (f_P = 0.6697, f_ρ = 0.6723: ARDC is the thinner of the two there). T_M = P/(ρ R)
/// and a = sqrt(γ P/ρ) continue the ARDC definitions, so they are continuous too. The
/// authors' source above 105 km is not at hand; the continuation keeps the ARDC
/// density where the two models meet and the 1976 standard's shape above.
///
/// Out of range: below 0 m the sea-level state; above 700 km ρ = P = 0 with T_M and a
/// held at their 700 km values. NaN altitude throws InputError.

#include <cmath>
#include <cstddef>

#include "ascendo/core/scalar.hpp"
#include "ascendo/environment/atmosphere_state.hpp"
#include "ascendo/environment/geopotential.hpp"
#include "ascendo/environment/linear_layers.hpp"
#include "ascendo/environment/us1976.hpp"

namespace ascendo {

namespace detail {

/// Base pressures follow from the layer definition with R = 287.04 J/(kg·K);
/// tests/environment/test_atmosphere.cpp recomputes them.
inline constexpr LinearLayer kArdc1959Layers[] = {
    {0.0, -6.5e-3, 288.16, 101325.0},
    {11000.0, 0.0, 216.66, 22631.88140127611},
    {25000.0, 3.0e-3, 216.66, 2488.6071310545472},
    {47000.0, 0.0, 282.66, 120.4418050250796},
    {53000.0, -4.5e-3, 282.66, 58.320543646117592},
    {79000.0, 0.0, 165.66, 1.0094488842037466},
    {90000.0, 4.0e-3, 165.66, 0.10443700508494726},
};

}  // namespace detail

/// ARDC 1959 model atmosphere, 0–700 km geometric altitude (continued above 105 km').
class Ardc1959 {
 public:
  static constexpr double kSeaLevelTemperature_K = 288.16;
  static constexpr double kSeaLevelPressure_Pa = 101325.0;
  static constexpr double kMolecularWeight_kgpkmol = 28.966;        ///< M0 (stated)
  static constexpr double kUniversalGasConstant_JpkmolK = 8314.36;  ///< R* (stated)
  /// The gas constant that reproduces the published tables (see the file comment).
  static constexpr double kGasConstant_JpkgK = 287.04;
  /// Top of the defined layers, geopotential metres.
  static constexpr double kLayerTopGeopotential_m = 105000.0;
  static constexpr double kTopAltitude_m = 700000.0;
  /// Geometric altitude of 105 km', where the continuation starts (≈ 106 763.5 m).
  static constexpr double kContinuationBaseAltitude_m =
      kGeopotentialRadius_m * kLayerTopGeopotential_m /
      (kGeopotentialRadius_m - kLayerTopGeopotential_m);

  /// Computes the continuation factors (one US 1976 table evaluation).
  Ardc1959() {
    using std::log;
    const double zj = kContinuationBaseAltitude_m;
    const AtmosphereState<double> below = layers(zj, zj);
    const detail::LogPressureDensity<double> us = detail::us1976_upper_log_state(zj);
    log_pressure_factor_ = log(below.pressure_Pa) - us.log_pressure;
    log_density_factor_ = log(below.density_kgpm3) - us.log_density;
  }

  static constexpr const char* name() { return "ardc1959"; }
  double top_altitude_m() const { return kTopAltitude_m; }

  /// f_P and f_ρ of the continuation (ARDC / US 1976 at the join).
  double continuation_pressure_factor() const { return std::exp(log_pressure_factor_); }
  double continuation_density_factor() const { return std::exp(log_density_factor_); }

  template <class T>
  AtmosphereState<T> at(const T& altitude_m) const {
    const double z = value_of(altitude_m);
    detail::require_altitude(z, name());
    if (z < 0.0) return detail::constant_state(altitude_m, at(0.0));
    if (z > kTopAltitude_m) return detail::vacuum_state(altitude_m, at(kTopAltitude_m));
    if (z < kContinuationBaseAltitude_m) return layers(altitude_m, z);
    return continuation(altitude_m);
  }

 private:
  template <class T>
  static AtmosphereState<T> layers(const T& z_m, double z) {
    return detail::linear_layers_state(detail::kArdc1959Layers, kGasConstant_JpkgK, z_m, z);
  }

  template <class T>
  AtmosphereState<T> continuation(const T& z_m) const {
    using std::exp;
    using std::sqrt;
    const detail::LogPressureDensity<T> s = detail::us1976_upper_log_state(z_m);
    const T p = exp(s.log_pressure + log_pressure_factor_);
    const T rho = exp(s.log_density + log_density_factor_);
    const T tm = p / (kGasConstant_JpkgK * rho);
    const T a = sqrt(kAirHeatCapacityRatio * p / rho);
    return {tm, p, rho, a};
  }

  double log_pressure_factor_ = 0.0;  ///< ln f_P
  double log_density_factor_ = 0.0;   ///< ln f_ρ
};

}  // namespace ascendo
