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
#include "ascendo/core/geodetic.hpp"
#include "ascendo/core/scalar.hpp"
#include "ascendo/core/types.hpp"
#include "ascendo/dynamics/cartesian.hpp"
#include "ascendo/environment/atmosphere.hpp"
#include "ascendo/environment/wind.hpp"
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

/// Free-molecular heat flux on a surface normal to the air-relative velocity,
/// ½ρ|v_rel|³ (W/m², full accommodation): the criterion of a fairing drop.
template <class T>
T free_molecular_heat_flux(const AeroState<T>& a) {
  return 0.5 * a.density_kgpm3 * a.speed_mps * a.speed_mps * a.speed_mps;
}

template <class T>
void local_axes_eci(const Vec3<T>& r, Vec3<T>& up, Vec3<T>& east, Vec3<T>& north);
template <class T>
void local_axes_eci(const EarthModel& earth, const Vec3<T>& r, Vec3<T>& up, Vec3<T>& east, Vec3<T>& north);

/// The wind of `wind` at ECI position r and altitude h, as an ECI vector: its east
/// and north components along the local east and north axes of `earth`'s surface
/// (local_axes_eci(earth, ...): on the ellipsoid the geodetic north, tangent to the
/// ellipsoid, not the geocentric one).
template <class T>
Vec3<T> wind_velocity_eci(const EarthModel& earth, const WindProfile& wind, const Vec3<T>& r, const T& altitude_m) {
  T e, n;
  wind.east_north(altitude_m, e, n);
  Vec3<T> up, east, north;
  local_axes_eci(earth, r, up, east, north);
  return Vec3<T>(e * east + n * north);
}

/// With `wind` (null: still air) the air moves over the rotating Earth, and v_rel is
/// the velocity relative to the air: v − ω × r − w(r, h).
template <class T, class Atm>
AeroState<T> aero_state(const EarthModel& earth, const Atm& atm, const Vec7<T>& x,
                        const WindProfile* wind = nullptr) {
  using std::sqrt;
  const Vec3<T> r = x.template head<3>();
  AeroState<T> s;
  s.altitude_m = surface_height_m(earth, r);  // geodetic on the ellipsoid (core/geodetic.hpp)
  s.v_rel_eci = relative_velocity(earth, r, Vec3<T>(x.template segment<3>(3)));
  if (wind) s.v_rel_eci -= wind_velocity_eci(earth, *wind, r, s.altitude_m);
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
/// (an AeroModel or any type with `cd(mach)`, `cl` and `reference_area_m2`), in
/// the air moving with `wind` (null: still air over the rotating Earth). With a
/// nozzle exit area `exit_area_m2` > 0 the thrust is thrust_N − p_a·A_e at the
/// ambient pressure of the state (0: thrust_N itself).
template <class T, class Atm, class Aero>
Vec7<T> ascent_derivative(const EarthModel& earth, const Atm& atm, const Aero& aero,
                          const Vec7<T>& x, const Vec3<T>& thrust_dir_eci, const T& thrust_N,
                          const T& mdot_kgps, const WindProfile* wind = nullptr, double exit_area_m2 = 0.0) {
  const AeroState<T> s = aero_state(earth, atm, x, wind);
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

/// Local up, east and north of `earth`'s surface at an ECI position: the radial
/// axes above on the sphere, the ellipsoid's normal (geodetic vertical) otherwise.
template <class T>
void local_axes_eci(const EarthModel& earth, const Vec3<T>& r, Vec3<T>& up, Vec3<T>& east, Vec3<T>& north) {
  if (earth.is_sphere()) {
    local_axes_eci(r, up, east, north);
  } else {
    geodetic_axes(earth, r, up, east, north);
  }
}

}  // namespace ascendo
