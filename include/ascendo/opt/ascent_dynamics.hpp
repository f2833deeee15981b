#pragma once
/// \file
/// The ascent's equations of motion as collocation dynamics, and the quantities the
/// optimiser constrains at injection.
///
/// The forces come from the one force model of dynamics/ascent.hpp
/// (`ascent_derivative`: J2 gravity, thrust, drag and lift), the function the
/// simulator's right-hand side calls too; only the models differ: the optimiser
/// flies smooth (C2) stand-ins of the atmosphere and the drag coefficient because
/// Ipopt needs second derivatives (tests/opt/test_ascent_dynamics.cpp evaluates
/// both consumers at the same states with the same models).
///
/// State x = (r_eci, v_eci, m), Cartesian ECI (dynamics/cartesian.hpp). Control
/// u ∈ R³ of a burn: the thrust direction, thrust = T u/|u| (the program adds
/// |u|² = 1 as a path constraint).

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/types.hpp"
#include "ascendo/dynamics/ascent.hpp"
#include "ascendo/dynamics/cartesian.hpp"
#include "ascendo/opt/problem.hpp"
#include "ascendo/vehicle/vehicle.hpp"

namespace ascendo::opt {

/// The aerodynamics the optimiser flies: the vehicle's reference area and CL with a
/// smooth drag coefficient (`operator()(mach)`), in the interface of AeroModel.
template <class DragCoefficient>
struct SmoothAero {
  DragCoefficient cd_model;
  double cl = 0.0;
  double reference_area_m2 = 0.0;
  template <class T>
  T cd(const T& mach) const {
    return cd_model(mach);
  }
};

/// dx/dt of the state x with the thrust along u[0..2]/|u[0..2]|, vacuum thrust and mass
/// flow given: the one force model (ascent_derivative) on the collocation's arrays.
template <class T, class Atmosphere, class Aero>
void powered_rate(const EarthModel& earth, const Atmosphere& atmosphere, const Aero& aero,
                  const std::optional<WindProfile>& wind, double exit_area_m2, const T* x, const T* u, const T& thrust,
                  const T& mdot, T* dx) {
  using std::sqrt;
  const Vec3<T> dir(u[0], u[1], u[2]);
  Vec7<T> xx;
  xx << x[0], x[1], x[2], x[3], x[4], x[5], x[6];
  const Vec7<T> d = ascent_derivative(earth, atmosphere, aero, xx, Vec3<T>(dir / sqrt(dir.squaredNorm())), thrust,
                                      mdot, wind ? &*wind : nullptr, exit_area_m2);
  for (int i = 0; i < 7; ++i) dx[i] = d(i);
}

/// Equations of motion of one burn phase: vacuum thrust and mass flow `thrust_N`
/// and `mass_flow_kgps`, the thrust along u/|u|. With the phase's engines in
/// `engine` (Vehicle::burn_phases) the thrust loses p_a·A_e and follows the stage's
/// throttle schedule from `ignition_time_s`, as in the simulator (BurnPhase::vacuum_thrust_at).
template <class Atmosphere, class DragCoefficient>
struct BurnDynamics {
  static constexpr int kStates = 7, kControls = 3, kParams = 0;
  EarthModel earth;
  Atmosphere atmosphere;
  SmoothAero<DragCoefficient> aero;
  double thrust_N = 0.0;
  double mass_flow_kgps = 0.0;
  std::optional<WindProfile> wind;  ///< the mission's wind (none: still air)
  BurnPhase engine{};           ///< exit area and throttle (default: neither)
  double ignition_time_s = 0.0; ///< the stage's ignition, on the program's clock

  template <class T>
  void operator()(const T& t, const T* x, const T* u, const T*, T* dx) const {
    T thrust = T(thrust_N), mdot = T(mass_flow_kgps);
    if (!engine.throttle.empty()) engine.vacuum_thrust_at(T(t - ignition_time_s), thrust, mdot);
    powered_rate(earth, atmosphere, aero, wind, engine.exit_area_m2, x, u, thrust, mdot, dx);
  }
};

/// Equations of motion of a burn whose core-stage throttle the optimiser chooses:
/// control u = (d, τ), the thrust along d/|d| (|d|² = 1 is the program's path
/// constraint) and the throttle τ in the stage's bounds as the control's fourth
/// component. Vacuum thrust and mass flow are BurnPhase::vacuum_thrust_at_throttle(τ)
/// of the phase's engines, the formula the simulator's schedule goes through, and the
/// thrust loses p_a·A_e in the one force model.
template <class Atmosphere, class DragCoefficient>
struct ThrottledBurnDynamics {
  static constexpr int kStates = 7, kControls = 4, kParams = 0;
  EarthModel earth;
  Atmosphere atmosphere;
  SmoothAero<DragCoefficient> aero;
  std::optional<WindProfile> wind;  ///< the mission's wind (none: still air)
  BurnPhase engine{};               ///< full-throttle thrust and mass flow, exit area

  template <class T>
  void operator()(const T&, const T* x, const T* u, const T*, T* dx) const {
    T thrust, mdot;
    engine.vacuum_thrust_at_throttle(u[3], thrust, mdot);
    powered_rate(earth, atmosphere, aero, wind, engine.exit_area_m2, x, u, thrust, mdot, dx);
  }
};

/// Equations of motion of an unpowered coast (gravity and aerodynamics, no control).
template <class Atmosphere, class DragCoefficient>
struct CoastDynamics {
  static constexpr int kStates = 7, kControls = 0, kParams = 0;
  EarthModel earth;
  Atmosphere atmosphere;
  SmoothAero<DragCoefficient> aero;
  std::optional<WindProfile> wind;  ///< the mission's wind (none: still air)

  template <class T>
  void operator()(const T&, const T* x, const T*, const T*, T* dx) const {
    Vec7<T> xx;
    xx << x[0], x[1], x[2], x[3], x[4], x[5], x[6];
    const Vec7<T> d = ascent_derivative(earth, atmosphere, aero, xx, Vec3<T>(Vec3<T>::Zero()), T(0.0), T(0.0),
                                        wind ? &*wind : nullptr);
    for (int i = 0; i < 7; ++i) dx[i] = d(i);
  }
};

/// ε² with ε the angle between u and w (any lengths). Exact and smooth at ε = 0:
/// with t² = |u×w|²/(u·w)², small angles use atan(t)² = t² − 2t⁴/3 + 23t⁶/45
/// (error below 1e-24 where it is used) so no square root of zero is differentiated.
template <class T>
T angle_squared(const Vec3<T>& u, const Vec3<T>& w) {
  using std::atan2;
  using std::sqrt;
  const T s = u.cross(w).squaredNorm();
  const T c = u.dot(w);
  if (value_of(c) > 0.0) {
    const T t2 = s / (c * c);
    if (value_of(t2) < 1e-6) return t2 * (1.0 + t2 * (-2.0 / 3.0 + t2 * (23.0 / 45.0)));
  }
  const T e = atan2(sqrt(s), c);
  return e * e;
}

/// Frame of the velocity in injection conditions.
enum class VelocityFrameKind { kInertial, kEarthRelative };

/// Injection conditions at the end of the last burn: radius, speed and flight angle
/// from the local vertical. No defaults: a target is always stated (the paper's
/// Table 3 is the [target] of its case file).
struct InjectionTarget {
  double radius_m = 0.0;
  double speed_mps = 0.0;
  double flight_angle_deg = 0.0;
  VelocityFrameKind frame = VelocityFrameKind::kInertial;
  /// Throws InputError (file "injection target") for a radius below the surface, a
  /// speed that is not positive or a flight angle outside (0°, 180°).
  void validate(const EarthModel& earth) const;
};

/// Radius, speed and flight angle from the vertical of a Cartesian ECI state.
struct InjectionState {
  double radius_m = 0.0;
  double speed_mps = 0.0;
  double flight_angle_deg = 0.0;
};

template <class T>
std::array<T, 3> injection_functions(const EarthModel& earth, const T* x, VelocityFrameKind frame) {
  using std::atan2;
  using std::sqrt;
  const Vec3<T> r(x[0], x[1], x[2]);
  Vec3<T> v(x[3], x[4], x[5]);
  if (frame == VelocityFrameKind::kEarthRelative) v = relative_velocity(earth, r, v);
  return {sqrt(r.squaredNorm()), sqrt(v.squaredNorm()), atan2(sqrt(r.cross(v).squaredNorm()), r.dot(v))};
}

inline InjectionState injection_state(const EarthModel& earth, const Eigen::VectorXd& x, VelocityFrameKind frame) {
  const auto f = injection_functions<double>(earth, x.data(), frame);
  return {f[0], f[1], f[2] * kDegPerRad};
}

/// Sampled initial guess (times, ECI states, thrust directions) per burn phase, as
/// the forward simulator produces it.
struct AscentGuess {
  std::vector<PhaseGuess> phases;
  /// Per burn phase (or empty): the sampled coast before its ignition, for the
  /// burns preceded by a free coast (an entry without samples: the state at the
  /// previous burnout, held for a quarter of the maximum coast, at most 60 s).
  std::vector<PhaseGuess> coasts;
};

}  // namespace ascendo::opt
