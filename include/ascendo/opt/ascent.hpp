#pragma once
/// \file
/// The paper's optimal ascent as a multi-phase collocation problem, templated on the
/// atmosphere (`at(altitude)` -> AtmosphereState) and the drag coefficient
/// (`operator()(mach)`), so the smooth Ceres fits, the analytic models or any user
/// model plug in unchanged.
///
/// Formulation (docs/optimizer.md):
///  - State x = (r_eci, v_eci, m), Cartesian ECI (dynamics/cartesian.hpp), no
///    singularity anywhere on the ascent.
///  - Control u ∈ R³: thrust direction in ECI, thrust = T u/|u|, with the path
///    constraint |u|² = 1 at every node and midpoint (it removes the scale freedom of
///    u and keeps the control bounded).
///  - One phase per burn, durations fixed (solid motors), linked with the structure
///    mass dropped at each staging. Stage 1 ignites at t = 0; the optimisation starts
///    after the vertical rise and the pitch kick (`start_time_s`, `start_state`,
///    from the simulator or `liftoff_rk4`), because at lift-off the Earth-relative
///    velocity is zero and the steering angle is not defined, and because the kick
///    is what sets the launch azimuth. The first phase lasts burn_time_1 − start_time_s.
///  - Unless `allow_yaw`, the thrust stays in the vertical plane of the relative
///    velocity, u·(r × v_rel) = 0 (the paper's bank σ = 0): the heading then evolves
///    as in the paper's gravity turn and the launch azimuth is kept. With yaw the
///    plane is free and nothing in the cost holds the azimuth.
///  - Downrange thrust: u·ĥ_A >= 0 at every point, ĥ_A the horizontal unit vector at
///    the launch azimuth A at the current position. Without it the vehicle may tip
///    back over the vertical while slow and fly the mirror trajectory at azimuth
///    A + 180° (cheaper in ε when the target is Earth-relative): a second local
///    minimum the gravity turn never visits.
///  - Cost ∫ ε² dt over all phases, ε the angle between the thrust and the
///    Earth-relative velocity (ε ≡ 0 is the pure gravity turn).
///  - Terminal constraints at the end of the last burn: radius, speed and flight
///    angle from the local vertical, of the inertial or the Earth-relative velocity.
///  - Static parameter: payload mass (fixed unless `free_payload`); the first
///    state's mass is start mass − nominal payload + payload.
///  - Options for other goals (used by opt/orbit_target.hpp): no injection
///    conditions (`injection_target`), a weighted steering cost, unpowered coasts of
///    free duration before an ignition (`coast_max_s`) and an early cut-off of the
///    last burn (`last_burn_min_s`) or of any stage burning in one phase
///    (`burn_min_s`), its unburnt propellant separating with it.
///  - Canonical units: Re, sqrt(μ/Re), the start mass and sqrt(Re³/μ).

#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/types.hpp"
#include "ascendo/dynamics/cartesian.hpp"
#include "ascendo/opt/problem.hpp"
#include "ascendo/opt/solver.hpp"
#include "ascendo/sim/runge_kutta.hpp"

namespace ascendo::opt {

/// One solid-motor burn.
struct AscentStage {
  double propellant_kg = 0.0;
  double structure_kg = 0.0;   ///< dropped at the end of this burn (not after the last)
  double burn_time_s = 0.0;
  double exhaust_velocity_mps = 2160.0;
  double mass_flow_kgps() const { return propellant_kg / burn_time_s; }
  double thrust_N() const { return exhaust_velocity_mps * mass_flow_kgps(); }
};

/// Frame of the velocity in the terminal conditions.
enum class VelocityFrameKind { kInertial, kEarthRelative };

/// Injection conditions at the end of the last burn.
struct AscentTarget {
  double radius_m = 6649.7e3;            ///< paper Table 3
  double speed_mps = 8041.57;            ///< paper Table 3
  double flight_angle_deg = 90.94;       ///< from the local vertical, paper Table 3
  VelocityFrameKind frame = VelocityFrameKind::kInertial;  ///< Table 3: "inertial"
};

struct AscentSpec {
  EarthModel earth = EarthModel::paper();
  std::vector<AscentStage> stages;
  double payload_kg = 200.0;
  bool free_payload = false;            ///< payload as a decision variable
  bool allow_yaw = false;               ///< out-of-plane steering (see file comment)
  double launch_azimuth_deg = 45.0;     ///< from north, clockwise (downrange side)
  double payload_lower_kg = 0.0, payload_upper_kg = 1e4;
  double reference_area_m2 = kPi;       ///< π (1 m)²
  double start_time_s = 0.0;            ///< end of the vertical rise
  Vec7<double> start_state = Vec7<double>::Zero();  ///< ECI state there (mass includes payload)
  AscentTarget target;
  bool injection_target = true;         ///< impose `target`; false: the caller adds its own
                                        ///< terminal conditions (opt/orbit_target.hpp)
  double steering_cost_weight = 1.0;    ///< weight of ∫ ε² dt (0: no steering cost)
  /// Optional unpowered coast of free duration in (0, coast_max_s[k]] before stage k
  /// ignites (after stage k−1 separates); one entry per stage, entry 0 must be 0,
  /// 0 elsewhere means no coast. Empty: back-to-back burns.
  std::vector<double> coast_max_s;
  /// > 0: the last burn may cut off early (a liquid stage): its duration is free in
  /// [last_burn_min_s, burn time] (measured from its ignition), the unburnt propellant
  /// stays in the final mass. 0: the full burn (solid motor).
  double last_burn_min_s = 0.0;
  /// Per burn (empty: none): > 0 lets that burn, which must be its stage's only
  /// burn (no boosters), cut off early (a liquid stage) after at least this much
  /// burn from its ignition (from lift-off for burn 0). The unburnt propellant
  /// separates with the stage (or, for the last burn, stays in the final mass). The
  /// last burn may use either field.
  std::vector<double> burn_min_s;
  /// The duration burn k has when it burns to the end (burn 0 starts at start_time_s).
  double nominal_duration_s(std::size_t k) const {
    return stages.at(k).burn_time_s - (k == 0 ? start_time_s : 0.0);
  }
  /// The mass burn k leaves behind at its end when it lasted `duration_s`: its
  /// structure and, for a burn that may cut off, the propellant it left unburnt.
  double dropped_after_burn_kg(std::size_t k, double duration_s) const {
    const double unburnt = burn_min_of(k) > 0.0
                               ? stages.at(k).mass_flow_kgps() * (nominal_duration_s(k) - duration_s)
                               : 0.0;
    return stages.at(k).structure_kg + unburnt;
  }
  /// The shortest burn allowed for burn k (0: the full burn).
  double burn_min_of(std::size_t k) const {
    if (k + 1 == stages.size() && last_burn_min_s > 0.0) return last_burn_min_s;
    return k < burn_min_s.size() ? burn_min_s[k] : 0.0;
  }
  /// Whether burn k is the last of its stage (the only burns that may cut off).
  bool ends_stage(std::size_t k) const { return k + 1 == stages.size() || starts_stage(k + 1); }
  std::vector<int> segments;            ///< per burn; empty: `default_segments` each
  int default_segments = 20;
  /// Per burn: the 1-based core stage it belongs to. A vehicle with strap-on
  /// boosters has several burns per stage (Vehicle::burn_phases: one per interval
  /// of constant thrust), each an AscentStage with the summed thrust and ṁ and,
  /// as `structure_kg`, the booster or stage structure dropped at its end. Empty:
  /// burn k is stage k + 1 (the paper's rocket).
  std::vector<int> burn_stage;
  int stage_of_burn(std::size_t k) const {
    return burn_stage.empty() ? static_cast<int>(k) + 1 : burn_stage.at(k);
  }
  /// Whether burn k starts its stage (the only burns a coast may precede).
  bool starts_stage(std::size_t k) const { return k == 0 || stage_of_burn(k) != stage_of_burn(k - 1); }

  /// The paper's rocket (Tables 1 and 2; burn times are inputs, see docs).
  static std::vector<AscentStage> paper_stages() {
    return {{50416.36, 5601.81, 130.4, 2160.0}, {7313.36, 812.60, 188.4, 2160.0},
            {1060.87, 117.85, 150.0, 2160.0}};
  }
  /// Lift-off mass: every stage, propellant and structure, and the payload.
  double liftoff_mass_kg() const {
    double m = payload_kg;
    for (const auto& s : stages) m += s.propellant_kg + s.structure_kg;
    return m;
  }
  double coast_max_of(std::size_t k) const { return k < coast_max_s.size() ? coast_max_s[k] : 0.0; }
  int coast_segments = 10;              ///< Hermite–Simpson segments of a coast phase
  int segments_of(std::size_t k) const {
    return segments.empty() ? default_segments : segments.at(k);
  }
  /// Throws InputError (file "ascent", key naming the field) on bad input.
  void validate() const {
    const char* f = "ascent";
    if (!earth.is_valid()) throw InputError(f, "earth", "invalid Earth model");
    if (stages.empty()) throw InputError(f, "stages", "at least one stage is needed");
    for (std::size_t k = 0; k < stages.size(); ++k) {
      const auto& s = stages[k];
      const std::string key = "stages[" + std::to_string(k) + "]";
      if (!(s.propellant_kg > 0.0)) throw InputError(f, key + ".propellant_kg", "must be positive");
      if (!(s.structure_kg >= 0.0)) throw InputError(f, key + ".structure_kg", "must not be negative");
      if (!(s.burn_time_s > 0.0)) throw InputError(f, key + ".burn_time_s", "must be positive");
      if (!(s.exhaust_velocity_mps > 0.0))
        throw InputError(f, key + ".exhaust_velocity_mps", "must be positive");
    }
    if (!(start_time_s >= 0.0 && start_time_s < stages.front().burn_time_s))
      throw InputError(f, "start_time_s", "must lie within the first burn");
    if (!(start_state.head<3>().norm() >= earth.radius_m * 0.999))
      throw InputError(f, "start_state", "position is below the surface");
    if (!(start_state(6) > 0.0)) throw InputError(f, "start_state", "mass must be positive");
    if (!(payload_kg >= 0.0)) throw InputError(f, "payload_kg", "must not be negative");
    if (!(reference_area_m2 > 0.0)) throw InputError(f, "reference_area_m2", "must be positive");
    if (!segments.empty() && segments.size() != stages.size())
      throw InputError(f, "segments", "one value per stage");
    for (std::size_t k = 0; k < stages.size(); ++k)
      if (segments_of(k) < 1) throw InputError(f, "segments", "at least one segment per phase");
    if (!(target.radius_m > earth.radius_m)) throw InputError(f, "target.radius_m", "below the surface");
    if (!(target.speed_mps > 0.0)) throw InputError(f, "target.speed_mps", "must be positive");
    if (!coast_max_s.empty() && coast_max_s.size() != stages.size())
      throw InputError(f, "coast_max_s", "one value per burn");
    if (!burn_stage.empty()) {
      if (burn_stage.size() != stages.size()) throw InputError(f, "burn_stage", "one value per burn");
      for (std::size_t k = 0; k < burn_stage.size(); ++k)
        if (burn_stage[k] < 1 || (k > 0 && burn_stage[k] < burn_stage[k - 1]) ||
            (k > 0 && burn_stage[k] > burn_stage[k - 1] + 1) || (k == 0 && burn_stage[k] != 1))
          throw InputError(f, "burn_stage", "stages must run 1, 2, ... in firing order");
      for (std::size_t k = 0; k < coast_max_s.size(); ++k)
        if (coast_max_s[k] > 0.0 && !starts_stage(k))
          throw InputError(f, "coast_max_s[" + std::to_string(k) + "]",
                           "a coast can only precede the first burn of a stage");
    }
    for (std::size_t k = 0; k < coast_max_s.size(); ++k)
      if (!(std::isfinite(coast_max_s[k]) && coast_max_s[k] >= 0.0 && (k > 0 || coast_max_s[k] == 0.0)))
        throw InputError(f, "coast_max_s[" + std::to_string(k) + "]",
                         k == 0 ? "must be 0 (no coast before stage 1)" : "must be finite and not negative");
    if (coast_segments < 1) throw InputError(f, "coast_segments", "at least one segment");
    if (!burn_min_s.empty()) {
      if (burn_min_s.size() != stages.size()) throw InputError(f, "burn_min_s", "one value per burn");
      for (std::size_t k = 0; k < burn_min_s.size(); ++k) {
        const std::string key = "burn_min_s[" + std::to_string(k) + "]";
        const double b = burn_min_s[k];
        if (!(std::isfinite(b) && b >= 0.0)) throw InputError(f, key, "must be finite and not negative");
        if (b == 0.0) continue;
        if (!(starts_stage(k) && ends_stage(k)))
          throw InputError(f, key, "only a stage that burns in one phase (no boosters) can cut off early");
        if (!(b < stages[k].burn_time_s && (k > 0 || b > start_time_s)))
          throw InputError(f, key, "must lie in (0, burn time) (and after the start for burn 0)");
      }
      if (last_burn_min_s > 0.0 && burn_min_s.back() > 0.0)
        throw InputError(f, "burn_min_s", "the last burn's cut-off is set twice (last_burn_min_s too)");
    }
    if (!(last_burn_min_s >= 0.0 && last_burn_min_s < stages.back().burn_time_s &&
          (stages.size() > 1 || last_burn_min_s == 0.0 || last_burn_min_s > start_time_s)))
      throw InputError(f, "last_burn_min_s",
                       "must lie in [0, last burn time) (and after the start for a single stage)");
    if (!(steering_cost_weight >= 0.0))
      throw InputError(f, "steering_cost_weight", "must not be negative");
    if (!(target.flight_angle_deg > 0.0 && target.flight_angle_deg < 180.0))
      throw InputError(f, "target.flight_angle_deg", "must lie in (0, 180)");
  }
  double length_unit_m() const { return earth.radius_m; }
  double speed_unit_mps() const { return std::sqrt(earth.mu_m3ps2 / earth.radius_m); }
  double time_unit_s() const { return length_unit_m() / speed_unit_mps(); }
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

/// The drag factor k = ½ ρ |v_rel| Cd(Mach) A of a body at ECI position r moving
/// at v_rel relative to the air, so that the drag is −k v_rel. Shared by the burn
/// and coast dynamics (one operation order, so both record the same AD tape).
template <class T, class Atmosphere, class DragCoefficient>
T drag_factor(const EarthModel& earth, const Atmosphere& atmosphere, const DragCoefficient& cd,
              double reference_area_m2, const Vec3<T>& r, const Vec3<T>& v_rel) {
  using std::sqrt;
  const T speed_rel = sqrt(v_rel.squaredNorm());
  const auto air = atmosphere.at(sqrt(r.squaredNorm()) - earth.radius_m);
  const T mach = speed_rel / air.speed_of_sound_mps;
  return 0.5 * air.density_kgpm3 * speed_rel * cd(mach) * reference_area_m2;
}

/// Equations of motion of one burn in the optimiser's form.
template <class Atmosphere, class DragCoefficient>
struct AscentDynamics {
  static constexpr int kStates = 7, kControls = 3, kParams = 0;
  EarthModel earth;
  Atmosphere atmosphere;
  DragCoefficient cd;
  double thrust_N = 0.0;
  double mass_flow_kgps = 0.0;
  double reference_area_m2 = kPi;

  template <class T>
  void operator()(const T&, const T* x, const T* u, const T*, T* dx) const {
    using std::sqrt;
    const Vec3<T> r(x[0], x[1], x[2]);
    const Vec3<T> v(x[3], x[4], x[5]);
    const Vec3<T> dir(u[0], u[1], u[2]);
    const Vec3<T> v_rel = relative_velocity(earth, r, v);
    const T k_drag = drag_factor(earth, atmosphere, cd, reference_area_m2, r, v_rel);
    const Vec3<T> force = (thrust_N / sqrt(dir.squaredNorm())) * dir - k_drag * v_rel;
    Vec7<T> xx;
    xx << x[0], x[1], x[2], x[3], x[4], x[5], x[6];
    const Vec7<T> d = cartesian_derivative(earth, xx, force, T(mass_flow_kgps));
    for (int i = 0; i < 7; ++i) dx[i] = d(i);
  }
};

/// Equations of motion of an unpowered coast (drag and gravity; no control).
template <class Atmosphere, class DragCoefficient>
struct CoastDynamics {
  static constexpr int kStates = 7, kControls = 0, kParams = 0;
  EarthModel earth;
  Atmosphere atmosphere;
  DragCoefficient cd;
  double reference_area_m2 = kPi;

  template <class T>
  void operator()(const T&, const T* x, const T*, const T*, T* dx) const {
    const Vec3<T> r(x[0], x[1], x[2]);
    const Vec3<T> v(x[3], x[4], x[5]);
    const Vec3<T> v_rel = relative_velocity(earth, r, v);
    const Vec3<T> force = -drag_factor(earth, atmosphere, cd, reference_area_m2, r, v_rel) * v_rel;
    Vec7<T> xx;
    xx << x[0], x[1], x[2], x[3], x[4], x[5], x[6];
    const Vec7<T> d = cartesian_derivative(earth, xx, force, T(0.0));
    for (int i = 0; i < 7; ++i) dx[i] = d(i);
  }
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
  return {sqrt(r.squaredNorm()), sqrt(v.squaredNorm()),
          atan2(sqrt(r.cross(v).squaredNorm()), r.dot(v))};
}

inline InjectionState injection_state(const EarthModel& earth, const Eigen::VectorXd& x,
                                      VelocityFrameKind frame) {
  const auto f = injection_functions<double>(earth, x.data(), frame);
  return {f[0], f[1], f[2] * kDegPerRad};
}

/// A built ascent problem: the program (extend it before solving) and its handles.
struct AscentProblem {
  Problem problem;
  std::vector<PhaseHandle<7, 3, 0>> burns;
  std::vector<PhaseHandle<7, 0, 0>> coasts;  ///< in firing order (only the stages with a coast)
  VarBlock payload;
  AscentSpec spec;
};

/// Sampled initial guess per burn (times, ECI states, thrust directions), as the
/// forward simulator produces it.
struct AscentGuess {
  std::vector<PhaseGuess> phases;
  /// Per stage (or empty): the sampled coast before its ignition, for the stages
  /// with `coast_max_s` > 0 (an entry without samples: the state at the previous
  /// burnout, held for a quarter of the maximum coast, at most 60 s).
  std::vector<PhaseGuess> coasts;
};

template <class Atmosphere, class DragCoefficient>
AscentDynamics<Atmosphere, DragCoefficient> ascent_dynamics(const AscentSpec& spec,
                                                            std::size_t stage,
                                                            const Atmosphere& atm,
                                                            const DragCoefficient& cd) {
  const AscentStage& s = spec.stages.at(stage);
  return {spec.earth, atm, cd, s.thrust_N(), s.mass_flow_kgps(), spec.reference_area_m2};
}

/// Links burn k to the phase that follows it: the state carries over, less the
/// structure dropped at the end of the burn and, for a burn that may cut off, the
/// propellant it leaves unburnt, ṁ (D_nominal − D).
template <class Next>
void link_after_burn(Problem& p, const AscentSpec& spec, std::size_t k, PhaseHandle<7, 3, 0> burn,
                     Next next) {
  // −dropped(D) = −structure + ṁ (D − D_nominal) for a burn that may cut off.
  const double nominal = spec.nominal_duration_s(k);
  std::vector<double> jump(7, 0.0), per_second(7, 0.0);
  jump[6] = -spec.stages[k].structure_kg;
  if (spec.burn_min_of(k) > 0.0) per_second[6] = spec.stages[k].mass_flow_kgps();
  p.link_phases(burn, next, jump, per_second, nominal);
}

/// Builds the transcription of the paper's problem. The guess must hold one
/// sampled phase per stage.
template <class Atmosphere, class DragCoefficient>
AscentProblem build_ascent_problem(const AscentSpec& spec, const Atmosphere& atm,
                                   const DragCoefficient& cd, const AscentGuess& guess) {
  spec.validate();
  if (guess.phases.size() != spec.stages.size())
    throw InputError("ascent", "guess", "one sampled phase per stage is needed");
  AscentProblem out;
  out.spec = spec;
  Problem& p = out.problem;
  const double L = spec.length_unit_m(), V = spec.speed_unit_mps(), Tu = spec.time_unit_s();
  const double M = spec.start_state(6);
  out.payload = p.add_variables("payload_kg", {spec.free_payload ? spec.payload_lower_kg : spec.payload_kg},
                                {spec.free_payload ? spec.payload_upper_kg : spec.payload_kg},
                                {std::max(spec.payload_kg, 1.0)}, {spec.payload_kg});
  double t0 = spec.start_time_s;
  double coast_total = 0.0;   // the latest ignition is t0 + the sum of the coasts so far
  double cutoff_total = 0.0;  // the earliest is t0 − the sum of the cut-off margins so far
  for (std::size_t k = 0; k < spec.stages.size(); ++k) {
    const double cmax = spec.coast_max_of(k);
    if (k > 0 && cmax > 0.0) {
      PhaseSpec cs;
      cs.name = "coast before burn " + std::to_string(k + 1);
      cs.segments = spec.coast_segments;
      cs.start_time_lower_s = t0 - cutoff_total;
      cs.start_time_upper_s = t0 + coast_total;
      cs.duration_lower_s = 1e-3;
      cs.duration_upper_s = cmax;
      cs.time_scale_s = Tu;
      cs.state_lower = {-2 * L, -2 * L, -2 * L, -2 * V, -2 * V, -2 * V, 1.0};
      cs.state_upper = {2 * L, 2 * L, 2 * L, 2 * V, 2 * V, 2 * V, 2 * M};
      cs.state_scale = {L, L, L, V, V, V, M};
      const CoastDynamics<Atmosphere, DragCoefficient> cdyn{spec.earth, atm, cd, spec.reference_area_m2};
      const auto c = p.add_phase(cs, cdyn);
      out.coasts.push_back(c);
      PhaseGuess cg;
      if (k < guess.coasts.size() && !guess.coasts[k].time_s.empty()) {
        cg = guess.coasts[k];
      } else {
        const PhaseGuess& prev = guess.phases[k - 1];
        Eigen::VectorXd x = prev.state.back();
        x(6) -= spec.stages[k - 1].structure_kg;
        cg.time_s = {prev.time_s.back(), prev.time_s.back() + std::min(0.25 * cmax, 60.0)};
        cg.state = {x, x};
        cg.control = {Eigen::VectorXd(0), Eigen::VectorXd(0)};
      }
      p.set_phase_guess(c, cg);
      link_after_burn(p, spec, k - 1, out.burns[k - 1], c);
      coast_total += cmax;
    }
    PhaseSpec ps;
    ps.name = "burn " + std::to_string(k + 1);
    ps.segments = spec.segments_of(k);
    const double D = spec.nominal_duration_s(k);
    ps.start_time_lower_s = t0 - cutoff_total;
    ps.start_time_upper_s = t0 + coast_total;
    ps.duration_lower_s = ps.duration_upper_s = D;
    if (spec.burn_min_of(k) > 0.0) {  // cut-off allowed
      ps.duration_lower_s = spec.burn_min_of(k) - (k == 0 ? spec.start_time_s : 0.0);
      cutoff_total += D - ps.duration_lower_s;
    }
    ps.time_scale_s = Tu;
    ps.state_lower = {-2 * L, -2 * L, -2 * L, -2 * V, -2 * V, -2 * V, 1.0};
    ps.state_upper = {2 * L, 2 * L, 2 * L, 2 * V, 2 * V, 2 * V, 2 * M};
    ps.state_scale = {L, L, L, V, V, V, M};
    ps.control_lower = {-1.5, -1.5, -1.5};
    ps.control_upper = {1.5, 1.5, 1.5};
    ps.control_scale = {1.0, 1.0, 1.0};
    const auto h = p.add_phase(ps, ascent_dynamics(spec, k, atm, cd));
    out.burns.push_back(h);
    p.set_phase_guess(h, guess.phases[k]);
    // |u|² = 1 at every point.
    p.add_path_constraint<7, 3, 0, 1>(
        h, "unit thrust direction (" + ps.name + ")",
        [](const auto&, const auto*, const auto* u, const auto*, auto* g) {
          g[0] = u[0] * u[0] + u[1] * u[1] + u[2] * u[2] - 1.0;
        },
        {0.0}, {0.0}, {1.0});
    const EarthModel earth = spec.earth;
    if (!spec.allow_yaw) {
      // u · n = 0, n the unit normal of the plane of r and v_rel.
      p.add_path_constraint<7, 3, 0, 1>(
          h, "no yaw steering (" + ps.name + ")",
          [earth](const auto&, const auto* x, const auto* u, const auto*, auto* g) {
            using T = std::decay_t<decltype(x[0])>;
            using std::sqrt;
            const Vec3<T> r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
            const Vec3<T> n = r.cross(relative_velocity(earth, r, v));
            g[0] = Vec3<T>(u[0], u[1], u[2]).dot(n) / sqrt(n.squaredNorm());
          },
          {0.0}, {0.0}, {1.0});
    }
    const double az = spec.launch_azimuth_deg * kRadPerDeg;
    p.add_path_constraint<7, 3, 0, 1>(
        h, "downrange thrust (" + ps.name + ")",
        [az](const auto&, const auto* x, const auto* u, const auto*, auto* g) {
          using T = std::decay_t<decltype(x[0])>;
          using std::sqrt;
          const Vec3<T> r(x[0], x[1], x[2]);
          const Vec3<T> east(-r(1), r(0), T(0.0));  // ẑ × r
          const Vec3<T> north = r.cross(east);
          const Vec3<T> hA = std::sin(az) * east / sqrt(east.squaredNorm()) +
                             std::cos(az) * north / sqrt(north.squaredNorm());
          g[0] = Vec3<T>(u[0], u[1], u[2]).dot(hA);
        },
        {0.0}, {kInf}, {1.0});
    // w ∫ ε² dt.
    const double w = spec.steering_cost_weight;
    if (w > 0.0)
      p.add_lagrange_cost(h, "steering angle squared (" + ps.name + ")",
                          [earth, w](const auto&, const auto* x, const auto* u, const auto*) {
                            using T = std::decay_t<decltype(x[0])>;
                            const Vec3<T> r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
                            return w * angle_squared(Vec3<T>(u[0], u[1], u[2]),
                                                     relative_velocity(earth, r, v));
                          });
    if (k > 0 && cmax > 0.0) {
      p.link_phases(out.coasts.back(), h, std::vector<double>(7, 0.0));
    } else if (k > 0) {
      link_after_burn(p, spec, k - 1, out.burns[k - 1], h);
    }
    t0 += D;
  }
  // Initial state: position and velocity fixed, mass through the payload.
  const PhaseLayout& first = p.phase(out.burns.front());
  p.fix({first.initial_state().offset, 6},
        {spec.start_state(0), spec.start_state(1), spec.start_state(2), spec.start_state(3),
         spec.start_state(4), spec.start_state(5)});
  const double base = spec.start_state(6) - spec.payload_kg;
  p.add_function_constraint<2, 1>(
      "initial mass", gather_inputs<2>({scalar_block(first.initial_state()[6]), out.payload}),
      [base](const auto* in, auto* g) { g[0] = in[0] - in[1] - base; }, {0.0}, {0.0}, {M});
  // Injection.
  const PhaseLayout& last = p.phase(out.burns.back());
  const AscentTarget tg = spec.target;
  const EarthModel earth = spec.earth;
  const double gamma = tg.flight_angle_deg * kRadPerDeg;
  if (spec.injection_target)
    p.add_function_constraint<6, 3>(
        "injection radius, speed, flight angle",
        gather_inputs<6>({{last.final_state().offset, 6}}),
        [earth, tg, gamma](const auto* in, auto* g) {
          using T = std::decay_t<decltype(in[0])>;
          const T x[6] = {in[0], in[1], in[2], in[3], in[4], in[5]};
          const auto f = injection_functions<T>(earth, x, tg.frame);
          g[0] = f[0] - tg.radius_m;
          g[1] = f[1] - tg.speed_mps;
          g[2] = f[2] - gamma;
        },
        {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {L, V, 1.0});
  p.set_objective_scale(Tu * 1e-3);
  return out;
}

/// The outcome of `solve_ascent`: the solver result and the injection state of the
/// collocation solution (end of the last burn, in the target's frame).
struct AscentSolution {
  SolveResult result;
  InjectionState injection;
};

/// Builds and solves the paper's problem (the entry point for the CLI). Throws
/// InputError on invalid input; a failed solve is reported in `result.status`.
template <class Atmosphere, class DragCoefficient>
AscentSolution solve_ascent(const AscentSpec& spec, const Atmosphere& atm,
                            const DragCoefficient& cd, const AscentGuess& guess,
                            const SolverOptions& options = {}) {
  AscentProblem ap = build_ascent_problem(spec, atm, cd, guess);
  AscentSolution out;
  out.result = solve(ap.problem, options);
  if (!out.result.phases.empty())
    out.injection = injection_state(spec.earth, out.result.phases.back().state.back(),
                                    spec.target.frame);
  return out;
}

// ---- RK4 helpers (independent of the collocation; the CVODE simulator is the
// ---- production source of guesses and verification) ----------------------------

/// ECI state after the lift-off manoeuvre: a vertical rise of `rise_time_s` from
/// the pad at geocentric latitude/longitude, then `kick_time_s` with the thrust at
/// `kick_angle_rad` from the local vertical towards `azimuth_rad` (RK4, step dt).
/// The time of the returned state is rise_time_s + kick_time_s.
template <class Atmosphere, class DragCoefficient>
Vec7<double> liftoff_rk4(const AscentSpec& spec, const Atmosphere& atm, const DragCoefficient& cd,
                         double latitude_rad, double longitude_rad, double rise_time_s,
                         double azimuth_rad, double kick_angle_rad, double kick_time_s,
                         double dt = 0.01) {
  const EarthModel& e = spec.earth;
  const Vec3<double> up(std::cos(latitude_rad) * std::cos(longitude_rad),
                        std::cos(latitude_rad) * std::sin(longitude_rad), std::sin(latitude_rad));
  Vec7<double> x;
  x.head<3>() = e.radius_m * up;
  x.segment<3>(3) = Vec3<double>(-e.omega_radps * x(1), e.omega_radps * x(0), 0.0);
  x(6) = spec.liftoff_mass_kg();
  const auto dyn = ascent_dynamics(spec, 0, atm, cd);
  const auto f = [&](double t, const Vec7<double>& y) {
    // "Up" is the current radial direction; the kick tilts it towards the azimuth.
    const Vec3<double> u_up = y.head<3>().normalized();
    const Vec3<double> east = Vec3<double>(0.0, 0.0, 1.0).cross(u_up).normalized();
    const Vec3<double> north = u_up.cross(east);
    const double k = t < rise_time_s ? 0.0 : kick_angle_rad;
    const Vec3<double> u = std::cos(k) * u_up +
                           std::sin(k) * (std::sin(azimuth_rad) * east + std::cos(azimuth_rad) * north);
    Vec7<double> d;
    dyn(t, y.data(), u.data(), static_cast<const double*>(nullptr), d.data());
    return d;
  };
  const auto n = [dt](double span) { return static_cast<std::size_t>(std::max(1.0, std::ceil(span / dt))); };
  x = rk4_integrate(f, 0.0, x, rise_time_s, n(rise_time_s));
  return rk4_integrate(f, rise_time_s, x, rise_time_s + kick_time_s, n(kick_time_s));
}

/// The gravity turn from the spec's start state (thrust along the Earth-relative
/// velocity, every stage), sampled every `dt` seconds, for use as a guess.
template <class Atmosphere, class DragCoefficient>
AscentGuess gravity_turn_guess_rk4(const AscentSpec& spec, const Atmosphere& atm,
                                   const DragCoefficient& cd, double dt = 0.5) {
  const EarthModel& e = spec.earth;
  AscentGuess g;
  Vec7<double> x = spec.start_state;
  double t = spec.start_time_s;
  const auto direction = [&](double, const Vec7<double>& y) {
    const Vec3<double> r = y.head<3>();
    return Vec3<double>(relative_velocity(e, r, Vec3<double>(y.segment<3>(3))).normalized());
  };
  for (std::size_t k = 0; k < spec.stages.size(); ++k) {
    const auto dyn = ascent_dynamics(spec, k, atm, cd);
    const auto f = [&](double tt, const Vec7<double>& y) {
      const Vec3<double> u = direction(tt, y);
      Vec7<double> d;
      dyn(tt, y.data(), u.data(), static_cast<const double*>(nullptr), d.data());
      return d;
    };
    const double D = spec.nominal_duration_s(k);
    const int steps = std::max(2, static_cast<int>(std::ceil(D / dt)));
    const double h = D / steps;
    PhaseGuess pg;
    for (int i = 0; i <= steps; ++i) {
      pg.time_s.push_back(t);
      pg.state.push_back(x);
      pg.control.push_back(direction(t, x));
      if (i < steps) {
        x = rk4_step(f, t, x, h);
        t += h;
      }
    }
    g.phases.push_back(std::move(pg));
    x(6) -= spec.stages[k].structure_kg;
  }
  return g;
}

/// Re-integrates the optimal control (quadratic interpolant, normalised by the
/// dynamics) with RK4 from the solution's first state; returns the state at the end
/// of the last burn. Steps of at most `dt` seconds, aligned with the mesh.
template <class Atmosphere, class DragCoefficient>
Vec7<double> resimulate_rk4(const AscentSpec& spec, const Atmosphere& atm,
                            const DragCoefficient& cd, const SolveResult& result,
                            double dt = 0.1) {
  ASCENDO_CHECK(result.phases.size() == spec.stages.size(), "result does not match the spec");
  Vec7<double> x = result.phases.front().state.front();
  for (std::size_t k = 0; k < spec.stages.size(); ++k) {
    const PhaseTrajectory& ph = result.phases[k];
    const auto dyn = ascent_dynamics(spec, k, atm, cd);
    const auto f = [&](double tt, const Vec7<double>& y) {
      const Eigen::VectorXd u = ph.control_at(tt);
      Vec7<double> d;
      dyn(tt, y.data(), u.data(), static_cast<const double*>(nullptr), d.data());
      return d;
    };
    const int segments = static_cast<int>(ph.time_s.size() - 1) / 2;
    const double hseg = (ph.end_time_s() - ph.start_time_s()) / segments;
    const int sub = std::max(1, static_cast<int>(std::ceil(hseg / dt)));
    for (int s = 0; s < segments; ++s)
      x = rk4_integrate(f, ph.start_time_s() + s * hseg, x, ph.start_time_s() + (s + 1) * hseg,
                        static_cast<std::size_t>(sub));
    if (k + 1 < spec.stages.size()) x(6) -= spec.dropped_after_burn_kg(k, ph.end_time_s() - ph.start_time_s());
  }
  return x;
}

}  // namespace ascendo::opt
