#pragma once
/// \file
/// The ascent force model on the Cartesian ECI state: J2 gravity, thrust along a
/// given unit direction (less the ambient pressure times the nozzle exit area,
/// vehicle/engine.hpp), drag D = q·Cd(M)·A along −v_rel and lift L = q·CL·A
/// normal to v_rel in the vertical plane (CL = 0 in the paper). Templated on the
/// scalar and on the atmosphere and aerodynamic models, so the simulator (tables)
/// and the optimiser (smooth fits, AD scalars) share one source.

#include <cmath>
#include <type_traits>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/scalar.hpp"
#include "ascendo/core/types.hpp"
#include "ascendo/dynamics/cartesian.hpp"
#include "ascendo/environment/atmosphere.hpp"
#include "ascendo/vehicle/engine.hpp"

namespace ascendo {

/// Atmosphere state from either the runtime variant or a concrete model type.
template <class Atm, class T>
AtmosphereState<T> atmosphere_at(const Atm& atm, const T& altitude_m) {
  if constexpr (std::is_same_v<Atm, AtmosphereModel>) {
    return evaluate(atm, altitude_m);
  } else {
    return atm.template at<T>(altitude_m);
  }
}

/// Aerodynamic quantities of the state x = (r_eci, v_eci, m).
template <class T>
struct AeroState {
  T altitude_m;
  Vec3<T> v_rel_eci;  ///< velocity relative to the rotating air
  T speed_mps;        ///< |v_rel|
  T density_kgpm3;
  T speed_of_sound_mps;
  T mach;
  T dynamic_pressure_pa;
  T pressure_pa;  ///< ambient static pressure (the nozzle's back pressure)
};

template <class T, class Atm>
AeroState<T> aero_state(const EarthModel& earth, const Atm& atm, const Vec7<T>& x) {
  using std::sqrt;
  const Vec3<T> r = x.template head<3>();
  AeroState<T> s;
  s.altitude_m = sqrt(r.squaredNorm()) - earth.radius_m;
  s.v_rel_eci = relative_velocity(earth, r, Vec3<T>(x.template segment<3>(3)));
  const T v2 = s.v_rel_eci.squaredNorm();
  // sqrt has an infinite derivative at 0: the pad state (v_rel = 0) gets speed 0
  // without differentiating through it.
  s.speed_mps = value_of(v2) > 0.0 ? T(sqrt(v2)) : T(0.0 * v2);
  const AtmosphereState<T> a = atmosphere_at(atm, s.altitude_m);
  s.density_kgpm3 = a.density_kgpm3;
  s.speed_of_sound_mps = a.speed_of_sound_mps;
  s.mach = s.speed_mps / a.speed_of_sound_mps;
  s.dynamic_pressure_pa = 0.5 * a.density_kgpm3 * v2;
  s.pressure_pa = a.pressure_Pa;
  return s;
}

/// dx/dt of the Cartesian state with vacuum thrust `thrust_N` along the unit vector
/// `thrust_dir_eci`, mass flow `mdot_kgps`, and the aerodynamic forces of `aero`
/// (an AeroModel or any type with `cd(mach)`, `cl` and `reference_area_m2`). With a
/// nozzle exit area `exit_area_m2` > 0 the thrust is thrust_N − p_a·A_e at the
/// ambient pressure of the state (0: thrust_N itself).
template <class T, class Atm, class Aero>
Vec7<T> ascent_derivative(const EarthModel& earth, const Atm& atm, const Aero& aero,
                          const Vec7<T>& x, const Vec3<T>& thrust_dir_eci, const T& thrust_N,
                          const T& mdot_kgps, double exit_area_m2 = 0.0) {
  const AeroState<T> s = aero_state(earth, atm, x);
  Vec3<T> force = thrust_at_pressure(thrust_N, exit_area_m2, s.pressure_pa) * thrust_dir_eci;
  if (value_of(s.speed_mps) > 0.0 && value_of(s.dynamic_pressure_pa) > 0.0) {
    const T qa = s.dynamic_pressure_pa * aero.reference_area_m2;
    const Vec3<T> along = s.v_rel_eci / s.speed_mps;
    force -= qa * aero.cd(s.mach) * along;
    if (aero.cl != 0.0) {
      const VelocityFrame<T> fr = velocity_frame(Vec3<T>(x.template head<3>()), s.v_rel_eci);
      force += qa * aero.cl * fr.normal;
    }
  }
  return cartesian_derivative(earth, x, force, mdot_kgps);
}

/// Local up, east and north unit vectors at an ECI position (z = spin axis).
/// East is undefined exactly on the axis; there x is used.
template <class T>
void local_axes_eci(const Vec3<T>& r, Vec3<T>& up, Vec3<T>& east, Vec3<T>& north) {
  using std::sqrt;
  up = r / sqrt(r.squaredNorm());
  Vec3<T> e(-r(1), r(0), T(0.0));
  const T ee = e.squaredNorm();
  if (value_of(ee) > 0.0) {
    e /= sqrt(ee);
  } else {
    e = Vec3<T>(T(0.0), T(1.0), T(0.0));
  }
  east = e;
  north = up.cross(east);
}

}  // namespace ascendo
