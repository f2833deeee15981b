#pragma once
/// \file
/// The hydrostatic solution shared by the ARDC 1959 and US 1976 lower atmospheres:
/// layers in which the molecular-scale temperature T_M is linear in geopotential
/// altitude H, with the pressure at each layer base given. Within a layer of
/// gradient L from base (H_b, T_b, P_b):
///   L ≠ 0:  T_M = T_b + L (H − H_b),  P = P_b (T_M / T_b)^(−g0/(R L))
///   L = 0:  T_M = T_b,                P = P_b exp(−g0 (H − H_b) / (R T_b))
/// The layer is chosen from the value of the altitude; the formula is evaluated in T.

#include <cmath>
#include <cstddef>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/scalar.hpp"
#include "ascendo/environment/atmosphere_state.hpp"
#include "ascendo/environment/geopotential.hpp"

namespace ascendo::detail {

/// One layer: geopotential base, gradient of T_M, and T_M and P at the base.
struct LinearLayer {
  double base_geopotential_m;
  double gradient_Kpm;
  double base_temperature_K;
  double base_pressure_Pa;
};

/// The state at geometric altitude z_m (value z) in a table of `count` layers with
/// gas constant R (J/(kg K)): temperature_K is the molecular-scale temperature T_M,
/// density P/(R T_M), speed of sound sqrt(gamma R T_M).
template <class T, std::size_t count>
AtmosphereState<T> linear_layers_state(const LinearLayer (&layers)[count], double gas_constant_JpkgK,
                                       const T& z_m, double z) {
  using std::exp;
  using std::log;
  using std::sqrt;
  const double hydrostatic_Kpm = kG0_mps2 / gas_constant_JpkgK;
  const double h_value = geopotential_altitude_m(z);
  std::size_t i = count - 1;
  while (i > 0 && h_value < layers[i].base_geopotential_m) --i;
  const LinearLayer& layer = layers[i];
  const T dh = geopotential_altitude_m(z_m) - layer.base_geopotential_m;
  T tm, p;
  if (layer.gradient_Kpm == 0.0) {
    tm = constant_like(z_m, layer.base_temperature_K);
    p = layer.base_pressure_Pa * exp(-hydrostatic_Kpm / layer.base_temperature_K * dh);
  } else {
    tm = layer.base_temperature_K + layer.gradient_Kpm * dh;
    p = layer.base_pressure_Pa *
        exp(-(hydrostatic_Kpm / layer.gradient_Kpm) * log(tm / layer.base_temperature_K));
  }
  return {tm, p, p / (gas_constant_JpkgK * tm),
          sqrt(kAirHeatCapacityRatio * gas_constant_JpkgK * tm)};
}

}  // namespace ascendo::detail
