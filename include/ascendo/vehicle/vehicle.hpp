#pragma once
/// \file
/// A multi-stage vehicle as the simulator and the optimiser fly it: core stages
/// burning one after another with constant mass flow (paper Eq. 8, T = ve·ṁ),
/// optional groups of strap-on boosters burning beside a core stage, a payload, and
/// one aerodynamic model shared by the vehicle and everything it drops (the paper's
/// assumption: same Cd curve, nose-first, same reference area).
///
/// Burn phases. Thrust and mass flow are piecewise constant: they change whenever a
/// core stage or a booster group ignites or burns out. `burn_phases` cuts the
/// flight into those intervals; the simulator restarts its integrator at each
/// boundary and the optimiser gives each one its own collocation phase, so the
/// staging sequence of the case file defines the phases (three for the paper's
/// rocket, one per stage). A throttle schedule also cuts a phase at each of its
/// corners, where the thrust and the mass flow change slope: within each phase they
/// are then smooth, and neither consumer steps or collocates across a kink.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/vehicle/aero.hpp"
#include "ascendo/vehicle/engine.hpp"

namespace ascendo {

/// A core stage of a vehicle: propellant burnt over `burn_time_s`, the structure
/// dropped at separation. The one stage type of the library: the simulator, the
/// optimiser and the sizing (staging.hpp) all read it.
///
/// Engines (vehicle/engine.hpp): `exhaust_velocity_mps` is the vacuum value and
/// `exit_area_m2` the total nozzle exit area of the stage's engines, so the thrust at
/// ambient pressure p is τ·thrust_N() − p·exit_area_m2 (0: the paper's motors, no
/// pressure term). With a throttle schedule τ(t) the mass flow is τ·mdot_kgps():
/// `burn_time_s` is then the time after ignition at which the propellant is exhausted,
/// mdot_kgps() the full-throttle mass flow that burns it exactly in that time.
struct Stage {
  std::string name;
  double propellant_kg = 0.0;
  double structure_kg = 0.0;
  double exhaust_velocity_mps = 0.0;  ///< ve = Isp_vac·g0
  double burn_time_s = 0.0;
  double exit_area_m2 = 0.0;          ///< all its engines together
  int engines = 1;                    ///< engine count (reports; thrust and area are the stage's)
  ThrottleSchedule throttle{};        ///< empty: full throttle
  bool liquid = false;                ///< described by its engines (thrust_vac_n): may throttle
  /// Throttle bounds the optimiser may choose the throttle within, τ ∈ [throttle_min,
  /// throttle_max] (0, 0: not throttleable, the schedule is fixed). The schedule is then
  /// the optimiser's start, its corners are not burn-phase boundaries, and the burn
  /// lasts until the propellant is exhausted at the full-throttle mass flow mdot_kgps().
  double throttle_min = 0.0, throttle_max = 0.0;
  bool throttleable() const { return throttle_max > 0.0; }

  /// Flies `schedule` (a dense one from a solution, or any) with the engines' mass flow
  /// kept: the burn time becomes the time at which that schedule exhausts the propellant.
  void fly_throttle(ThrottleSchedule schedule) {
    const double full = mdot_kgps();
    throttle = std::move(schedule);
    burn_time_s = throttle.time_for_integral(propellant_kg / full);
  }

  bool solid = false;                 ///< a solid motor (case key propellant_type): no restart
  /// Restarts of a liquid stage: the engine shuts down after `cutoff_s[i]` seconds of
  /// burning since the ignition, coasts unpowered for `coast_s[i]` seconds and
  /// re-ignites, with the same mass flow, the propellant left shared by the burns.
  /// Empty: one burn. The stage's clock of burn phases, timed jettisons and
  /// `burn_time_s` counts burning seconds only (the coasts excluded).
  std::vector<double> restart_cutoff_s;
  std::vector<double> restart_coast_s;  ///< one per restart_cutoff_s entry
  /// The coasts of the restarts together, s.
  double restart_coast_total_s() const {
    double c = 0.0;
    for (double v : restart_coast_s) c += v;
    return c;
  }

  double mdot_kgps() const {
    return throttle.empty() ? propellant_kg / burn_time_s : propellant_kg / throttle.integral(burn_time_s);
  }
  /// Propellant burnt `t_s` seconds after ignition.
  double propellant_burnt_kg(double t_s) const {
    return throttle.empty() ? mdot_kgps() * t_s : mdot_kgps() * throttle.integral(t_s);
  }
  double thrust_N() const { return exhaust_velocity_mps * mdot_kgps(); }
  double isp_s() const { return exhaust_velocity_mps / kG0_mps2; }
  double mass_kg() const { return propellant_kg + structure_kg; }
};

/// `count` identical solid strap-on motors attached to core stage `stage` (1-based).
/// They ignite together `ignition_delay_s` after that stage ignites (0: with it, on
/// the pad for stage 1; > 0: air-lit) and are dropped together at their burnout,
/// which must come no later than the end of the core stage's thrust. Masses, burn
/// time and exhaust velocity are per motor.
struct BoosterGroup {
  std::string name;
  int count = 1;
  double propellant_kg = 0.0;         ///< per motor
  double structure_kg = 0.0;          ///< per motor, dropped at burnout
  double exhaust_velocity_mps = 0.0;
  double burn_time_s = 0.0;
  int stage = 1;                      ///< core stage it is strapped to (1-based)
  double ignition_delay_s = 0.0;      ///< after the core stage's ignition
  double exit_area_m2 = 0.0;          ///< nozzle exit area per motor (0: no pressure term)

  double mdot_kgps() const { return count * propellant_kg / burn_time_s; }  ///< whole group
  double thrust_N() const { return exhaust_velocity_mps * mdot_kgps(); }    ///< whole group
  double mass_kg() const { return count * (propellant_kg + structure_kg); } ///< whole group
  double dropped_kg() const { return count * structure_kg; }                ///< whole group, at burnout
  double burnout_s() const { return ignition_delay_s + burn_time_s; }       ///< after the core's ignition
};

/// A mass the vehicle drops in flight (a payload fairing, an interstage skirt): at a
/// time after the ignition of a core stage, within that stage's burn (`stage` 1:
/// after lift-off), at an altitude reached climbing, when the dynamic pressure falls
/// below a value, or when the free-molecular heat flux ½ρ|v_rel|³ on a surface facing
/// the air-relative velocity falls below a value (the usual criterion of a fairing
/// drop, about 1.1 kW/m²). It is part of the vehicle's mass until then.
///
/// With a drag area and a drag coefficient (both, or neither) the dropped mass is a
/// body of its own that the simulator follows to its impact like a spent stage:
/// unpowered, with its own mass, and drag D = q·cd·A along the air-relative
/// velocity (a constant cd: a tumbling fairing half has no Mach table of its own).
/// Without them the mass just leaves the vehicle.
struct Jettison {
  enum class Trigger { kTime, kAltitude, kDynamicPressureBelow, kHeatFluxBelow };
  /// The case-file key that gives the trigger's value.
  static const char* key_of(Trigger t) {
    switch (t) {
      case Trigger::kTime: return "time_s";
      case Trigger::kAltitude: return "altitude_m";
      case Trigger::kDynamicPressureBelow: return "dynamic_pressure_below_pa";
      case Trigger::kHeatFluxBelow: return "heat_flux_below_w_m2";
    }
    return "time_s";
  }
  std::string name;
  double mass_kg = 0.0;
  Trigger trigger = Trigger::kTime;
  double value = 0.0;  ///< s after the stage's ignition, m of altitude, or Pa
  int stage = 1;       ///< kTime: the core stage whose ignition starts the clock
  std::optional<double> drag_area_m2;  ///< A of the dropped body, m² (0: no drag)
  std::optional<double> cd;            ///< its drag coefficient (0: no drag)
  /// True when the simulator follows the dropped body (drag area and cd given).
  bool followed() const { return drag_area_m2.has_value() && cd.has_value(); }
};

/// An interval of constant thrust and mass flow (see the file comment). Times are
/// measured from the ignition of the core stage `stage`.
struct BurnPhase {
  int stage = 1;                 ///< 1-based core stage burning
  double begin_s = 0.0, end_s = 0.0;
  double thrust_N = 0.0;         ///< core stage plus the boosters burning
  double mdot_kgps = 0.0;
  std::vector<int> ignites;      ///< booster groups (0-based) lit at begin_s (air-lit only)
  std::vector<int> burns_out;    ///< booster groups that burn out and are dropped at end_s
  std::vector<int> jettisons;    ///< time-triggered Vehicle::jettisons (0-based) dropped at end_s
  double exit_area_m2 = 0.0;     ///< nozzle exit area of everything burning (thrust = T_vac − p·A_e)
  /// > 0: the phase starts with a restart of its stage's engine after an unpowered
  /// coast of this many seconds (Stage::restart_coast_s); begin_s and end_s count
  /// burning seconds, so the phase flies from the ignition plus coast_before_s plus
  /// the coasts of the earlier restarts.
  double coast_before_s = 0.0;
  /// The core stage's throttle; thrust_N and mdot_kgps are full-throttle values, of
  /// which the stage's share (stage_thrust_N, stage_mdot_kgps) is scaled by it.
  ThrottleSchedule throttle;
  double stage_thrust_N = 0.0, stage_mdot_kgps = 0.0;
  double duration_s() const { return end_s - begin_s; }
  /// Mass-flow-weighted exhaust velocity, thrust / ṁ.
  double exhaust_velocity_mps() const { return thrust_N / mdot_kgps; }

  /// Vacuum thrust and mass flow `t_since_ignition_s` after the stage's ignition: the
  /// full values without a throttle schedule, otherwise the boosters' plus τ times the
  /// stage's. The thrust at ambient pressure is thrust_at_pressure(vacuum, exit_area_m2, p).
  template <class T>
  void vacuum_thrust_at(const T& t_since_ignition_s, T& vacuum_thrust_N, T& mass_flow_kgps) const {
    if (throttle.empty()) {
      vacuum_thrust_N = T(thrust_N);
      mass_flow_kgps = T(mdot_kgps);
      return;
    }
    vacuum_thrust_at_throttle(throttle.at(t_since_ignition_s), vacuum_thrust_N, mass_flow_kgps);
  }
  /// Vacuum thrust and mass flow with the core stage at throttle `tau`: the boosters'
  /// plus τ times the stage's (the schedule's τ above, or the optimiser's control).
  template <class T>
  void vacuum_thrust_at_throttle(const T& tau, T& vacuum_thrust_N, T& mass_flow_kgps) const {
    vacuum_thrust_N = tau * stage_thrust_N + (thrust_N - stage_thrust_N);
    mass_flow_kgps = tau * stage_mdot_kgps + (mdot_kgps - stage_mdot_kgps);
  }
  /// Propellant burnt over the phase (the throttle integrated).
  double propellant_burnt_kg() const {
    if (throttle.empty()) return mdot_kgps * duration_s();
    return stage_mdot_kgps * (throttle.integral(end_s) - throttle.integral(begin_s)) +
           (mdot_kgps - stage_mdot_kgps) * duration_s();
  }
};

struct Vehicle {
  std::vector<Stage> stages;  ///< in firing order
  std::vector<BoosterGroup> boosters;  ///< strap-on groups (empty: the paper's serial rocket)
  double payload_kg = 0.0;
  AeroModel aero;
  std::vector<Jettison> jettisons;  ///< masses dropped in flight (empty: none)

  /// Mass at ignition of stage k: that stage and its boosters, every stage above it
  /// with its boosters, the payload, the jettisoned masses dropped during stage k or
  /// later (time-triggered) and, at lift-off, every altitude- or pressure-triggered one.
  double ignition_mass_kg(std::size_t k) const {
    double m = payload_kg;
    for (std::size_t j = k; j < stages.size(); ++j) m += stages[j].mass_kg();
    for (const BoosterGroup& b : boosters)
      if (static_cast<std::size_t>(b.stage) >= k + 1) m += b.mass_kg();
    for (const Jettison& e : jettisons)
      if (e.trigger == Jettison::Trigger::kTime ? static_cast<std::size_t>(e.stage) >= k + 1 : k == 0) m += e.mass_kg;
    return m;
  }
  double liftoff_mass_kg() const { return ignition_mass_kg(0); }

  /// When core stage k (0-based) stops thrusting, from its ignition: its burn time,
  /// shortened by a negative separation offset for every stage but the last (the
  /// simulator's StagingPlan; the optimiser uses offset 0).
  double thrust_end_s(std::size_t k, double separation_offset_s = 0.0) const {
    const double bt = stages.at(k).burn_time_s;
    return k + 1 == stages.size() ? bt : bt + std::min(0.0, separation_offset_s);
  }

  /// The burn phases in firing order: cut at booster events, timed jettisons and the
  /// corners of each stage's throttle schedule. Boundaries closer than 1 µs are merged.
  /// Call validate() first: the booster timeline must fit in its core stage's burn.
  std::vector<BurnPhase> burn_phases(double separation_offset_s = 0.0) const {
    std::vector<BurnPhase> out;
    for (std::size_t k = 0; k < stages.size(); ++k) {
      const int sn = static_cast<int>(k) + 1;
      const double end = thrust_end_s(k, separation_offset_s);
      std::vector<double> cuts{0.0, end};
      for (const BoosterGroup& b : boosters) {
        if (b.stage != sn) continue;
        cuts.push_back(b.ignition_delay_s);
        cuts.push_back(std::min(b.burnout_s(), end));
      }
      for (const Jettison& e : jettisons)
        if (e.trigger == Jettison::Trigger::kTime && e.stage == sn) cuts.push_back(e.value);
      // The corners of the throttle schedule: within a phase the thrust and the mass
      // flow are then smooth (linear in time), which the collocation's polynomials
      // and the integrator's steps resolve without a kink inside them.
      // Not those of a throttleable stage (the optimiser chooses its throttle within one
      // phase) or of a dense schedule (many small kinks the integrator steps over).
      if (!stages[k].throttleable() && !stages[k].throttle.is_dense())
        for (const auto& tp : stages[k].throttle.points())
          if (tp.first > 0.0 && tp.first < end) cuts.push_back(tp.first);
      // The cut-offs of the restarts end a burn: the coast after them is no burn phase.
      for (double c : stages[k].restart_cutoff_s) cuts.push_back(c);
      std::sort(cuts.begin(), cuts.end());
      std::vector<double> u;
      for (double c : cuts)
        if (u.empty() || c - u.back() > kMergeS) u.push_back(c);
      if (end - u.back() <= kMergeS) u.back() = end;
      for (std::size_t i = 0; i + 1 < u.size(); ++i) {
        BurnPhase p;
        p.stage = sn;
        p.begin_s = u[i];
        p.end_s = u[i + 1];
        p.thrust_N = stages[k].thrust_N();
        p.mdot_kgps = stages[k].mdot_kgps();
        p.exit_area_m2 = stages[k].exit_area_m2;
        p.throttle = stages[k].throttle;
        p.stage_thrust_N = p.thrust_N;
        p.stage_mdot_kgps = p.mdot_kgps;
        const Stage& sk = stages[k];
        for (std::size_t r = 0; r < sk.restart_cutoff_s.size(); ++r)
          if (std::fabs(sk.restart_cutoff_s[r] - p.begin_s) <= kMergeS) p.coast_before_s = sk.restart_coast_s[r];
        for (std::size_t g = 0; g < boosters.size(); ++g) {
          const BoosterGroup& b = boosters[g];
          if (b.stage != sn) continue;
          const bool lit = b.ignition_delay_s < p.end_s - kMergeS && b.burnout_s() > p.begin_s + kMergeS;
          if (lit) {
            p.thrust_N += b.thrust_N();
            p.mdot_kgps += b.mdot_kgps();
            p.exit_area_m2 += b.count * b.exit_area_m2;
          }
          if (b.ignition_delay_s > kMergeS && std::fabs(b.ignition_delay_s - p.begin_s) <= kMergeS)
            p.ignites.push_back(static_cast<int>(g));
          if (std::fabs(std::min(b.burnout_s(), end) - p.end_s) <= kMergeS)
            p.burns_out.push_back(static_cast<int>(g));
        }
        for (std::size_t e = 0; e < jettisons.size(); ++e)
          if (jettisons[e].trigger == Jettison::Trigger::kTime && jettisons[e].stage == sn &&
              std::fabs(jettisons[e].value - p.end_s) <= kMergeS)
            p.jettisons.push_back(static_cast<int>(e));
        out.push_back(std::move(p));
      }
    }
    return out;
  }

  /// Mass the vehicle drops at the end of phase j of `phases` (its burn_phases()):
  /// the booster groups burning out there, and the core stage's structure after
  /// the stage's last phase (none after the last stage: that stays with the payload).
  double dropped_after_kg(const std::vector<BurnPhase>& phases, std::size_t j) const {
    const BurnPhase& p = phases.at(j);
    double m = 0.0;
    for (int g : p.burns_out) m += boosters[static_cast<std::size_t>(g)].dropped_kg();
    for (int e : p.jettisons) m += jettisons[static_cast<std::size_t>(e)].mass_kg;
    if (j + 1 < phases.size() && phases[j + 1].stage != p.stage)
      m += stages[static_cast<std::size_t>(p.stage - 1)].structure_kg;
    return m;
  }

  /// Ideal (vacuum, gravity-free) velocity increment of the whole vehicle, phase by
  /// phase (Tsiolkovsky with the phase's thrust/ṁ), dropping burnt-out boosters and
  /// spent stages.
  double ideal_delta_v_mps() const {
    double dv = 0.0;
    double m = liftoff_mass_kg();
    const std::vector<BurnPhase> phases = burn_phases();
    for (std::size_t i = 0; i < phases.size(); ++i) {
      const BurnPhase& p = phases[i];
      const double dm = p.throttle.empty() ? p.mdot_kgps * p.duration_s() : p.propellant_burnt_kg();
      dv += p.exhaust_velocity_mps() * std::log(m / (m - dm));
      m -= dm + dropped_after_kg(phases, i);
    }
    return dv;
  }

  /// Throws InputError naming `file` and the key (e.g. "vehicle.stages[1].burn_time_s")
  /// for non-positive or non-finite masses, velocities and times, a negative
  /// payload, no stages, or a lift-off thrust-to-weight ratio not above 1 (the
  /// rocket would never leave the pad).
  void validate(const std::string& file = "") const {
    if (stages.empty()) throw InputError(file, "vehicle.stages", "at least one stage is required");
    auto positive = [&](double v, const std::string& key) {
      if (!(std::isfinite(v) && v > 0.0)) {
        throw InputError(file, key, "must be positive and finite, got " + number_text(v));
      }
    };
    for (std::size_t k = 0; k < stages.size(); ++k) {
      const std::string p = "vehicle.stages[" + std::to_string(k) + "].";
      positive(stages[k].propellant_kg, p + "propellant_kg");
      positive(stages[k].structure_kg, p + "structure_kg");
      positive(stages[k].exhaust_velocity_mps, p + "exhaust_velocity_mps");
      positive(stages[k].burn_time_s, p + "burn_time_s");
      stages[k].throttle.validate(file, p + "throttle");
      derived_thrust(file, stages[k].thrust_N(), p);
      sea_level_thrust(file, stages[k].throttle.minimum() * stages[k].thrust_N(), stages[k].exit_area_m2, p);
      if (stages[k].engines < 1)
        throw InputError(file, p + "engines", "must be at least 1, got " + std::to_string(stages[k].engines));
      validate_throttle_bounds(file, k, p + "throttle_min");
      validate_restarts(file, k);
    }
    for (std::size_t g = 0; g < boosters.size(); ++g) {
      const BoosterGroup& b = boosters[g];
      const std::string p = "vehicle.boosters[" + std::to_string(g) + "].";
      if (b.count < 1) throw InputError(file, p + "count", "must be at least 1, got " + std::to_string(b.count));
      positive(b.propellant_kg, p + "propellant_kg");
      positive(b.structure_kg, p + "structure_kg");
      positive(b.exhaust_velocity_mps, p + "exhaust_velocity_mps");
      positive(b.burn_time_s, p + "burn_time_s");
      derived_thrust(file, b.thrust_N(), p);
      sea_level_thrust(file, b.thrust_N() / b.count, b.exit_area_m2, p);
      if (b.stage < 1 || b.stage > static_cast<int>(stages.size()))
        throw InputError(file, p + "stage", "must name a core stage, 1 to " + std::to_string(stages.size()) +
                                                ", got " + std::to_string(b.stage));
      if (!(std::isfinite(b.ignition_delay_s) && b.ignition_delay_s >= 0.0))
        throw InputError(file, p + "ignition_delay_s", "must be finite and not negative, got " + number_text(b.ignition_delay_s));
      const double bt = stages[static_cast<std::size_t>(b.stage - 1)].burn_time_s;
      if (b.stage == static_cast<int>(stages.size()) && b.burnout_s() > bt - kMinGapS)
        throw InputError(file, p + "burn_time_s",
                         "a group on the last stage must burn out before it does (at " + number_text(b.burnout_s()) +
                             " s against " + number_text(bt) + " s): it would be dropped after injection");
    }
    for (std::size_t e = 0; e < jettisons.size(); ++e) {
      const Jettison& j = jettisons[e];
      const std::string p = "vehicle.jettison[" + std::to_string(e) + "].";
      positive(j.mass_kg, p + "mass_kg");
      if (j.trigger == Jettison::Trigger::kTime) {
        if (j.stage < 1 || j.stage > static_cast<int>(stages.size()))
          throw InputError(file, p + "stage", "must name a core stage, 1 to " + std::to_string(stages.size()) +
                                                  ", got " + std::to_string(j.stage));
        if (!(std::isfinite(j.value) && j.value > kMinGapS))
          throw InputError(file, p + "time_s", "must be finite and more than 1 ms after the ignition, got " + number_text(j.value));
      } else {
        positive(j.value, p + Jettison::key_of(j.trigger));
      }
      if (j.drag_area_m2.has_value() != j.cd.has_value())
        throw InputError(file, p + (j.cd ? "drag_area_m2" : "cd"),
                         "a followed jettisoned body needs both drag_area_m2 and cd (or neither: not followed)");
      if (j.drag_area_m2 && !(*j.drag_area_m2 >= 0.0 && *j.drag_area_m2 <= 1e4))
        throw InputError(file, p + "drag_area_m2", "must lie in [0, 1e4] m^2, got " + number_text(*j.drag_area_m2));
      if (j.cd && !(*j.cd >= 0.0 && *j.cd <= 100.0))
        throw InputError(file, p + "cd", "must lie in [0, 100], got " + number_text(*j.cd));
    }
    validate_timeline(file, 0.0);
    if (!(std::isfinite(payload_kg) && payload_kg >= 0.0)) {
      throw InputError(file, "vehicle.payload_kg", "must be non-negative and finite, got " + number_text(payload_kg));
    }
    aero.validate(file);
    // Thrust at lift-off: stage 1 and every booster lit with it (at sea-level
    // pressure where a nozzle exit area is given).
    double thrust = thrust_at_pressure(stages[0].throttle.at(0.0) * stages[0].thrust_N(), stages[0].exit_area_m2,
                                       kIspSeaLevelPressure_Pa);
    for (const BoosterGroup& b : boosters)
      if (b.stage == 1 && b.ignition_delay_s <= kMergeS)
        thrust += thrust_at_pressure(b.thrust_N(), b.count * b.exit_area_m2, kIspSeaLevelPressure_Pa);
    const double tw = thrust / (liftoff_mass_kg() * kG0_mps2);
    if (!std::isfinite(liftoff_mass_kg()) || !std::isfinite(tw)) {
      throw InputError(file, "vehicle", "the lift-off mass (" + number_text(liftoff_mass_kg()) + " kg) or thrust-to-weight ratio (" +
                                            number_text(tw) + ") is not finite");
    }
    if (!(tw > 1.0)) {
      throw InputError(file, "vehicle.stages[0]",
                       "lift-off thrust-to-weight ratio is " + number_text(tw) +
                           " (thrust " + number_text(thrust) + " N, lift-off mass " +
                           number_text(liftoff_mass_kg()) + " kg): the rocket never leaves the pad");
    }
  }

  /// Throws InputError (file, `key`) for throttle bounds of stage k that are not
  /// 0 < min <= max <= 1 and finite, or given for a stage that is not liquid.
  void validate_throttle_bounds(const std::string& file, std::size_t k, const std::string& key) const {
    const Stage& s = stages.at(k);
    if (s.throttle_min == 0.0 && s.throttle_max == 0.0) return;
    const std::string got = ", got [" + number_text(s.throttle_min) + ", " + number_text(s.throttle_max) + "]";
    if (!(std::isfinite(s.throttle_min) && std::isfinite(s.throttle_max)))
      throw InputError(file, key, "the throttle bounds must be finite numbers" + got);
    if (!(s.throttle_min > 0.0)) throw InputError(file, key, "the lower throttle bound must be positive" + got);
    if (!(s.throttle_max <= 1.0)) throw InputError(file, key, "the upper throttle bound must be at most 1 (full thrust)" + got);
    if (!(s.throttle_min <= s.throttle_max))
      throw InputError(file, key, "the lower throttle bound must not exceed the upper" + got);
    if (!s.liquid)
      throw InputError(file, key, "stage " + std::to_string(k + 1) +
                                      " is not liquid (given by burn_time_s, not by its engines' thrust_vac_n): it cannot throttle");
    const double t_sl = thrust_at_pressure(s.throttle_min * s.thrust_N(), s.exit_area_m2, kIspSeaLevelPressure_Pa);
    if (!(t_sl > 0.0))
      throw InputError(file, key, "the lower throttle bound leaves a thrust of " + number_text(t_sl) +
                                      " N at sea-level pressure (p A_e " + number_text(kIspSeaLevelPressure_Pa * s.exit_area_m2) +
                                      " N): the engine would not run at sea level" + got);
  }

  /// Largest thrust of a stage or booster group accepted, N (a hundred times the
  /// largest launcher's; far below where the dynamics overflow).
  static constexpr double kMaxThrustN = 1e10;

  /// Thrust is derived (ve * propellant / burn time): checked finite and at most
  /// kMaxThrustN where it is derived, naming the keys it came from.
  static void derived_thrust(const std::string& file, double thrust_N, const std::string& prefix) {
    if (!(std::isfinite(thrust_N) && thrust_N <= kMaxThrustN)) {
      throw InputError(file, prefix + "burn_time_s",
                       "gives a thrust (exhaust_velocity_mps x propellant_kg / burn_time_s) of " + number_text(thrust_N) +
                           " N, more than the limit of " + number_text(kMaxThrustN) + " N");
    }
  }

  /// A nozzle exit area must be finite, not negative, and leave a positive thrust at
  /// sea-level pressure at the smallest throttle (`thrust_N`: that vacuum thrust).
  static void sea_level_thrust(const std::string& file, double thrust_N, double exit_area_m2, const std::string& prefix) {
    if (!(std::isfinite(exit_area_m2) && exit_area_m2 >= 0.0))
      throw InputError(file, prefix + "nozzle_exit_area_m2", "must be finite and not negative, got " + number_text(exit_area_m2));
    const double t_sl = thrust_at_pressure(thrust_N, exit_area_m2, kIspSeaLevelPressure_Pa);
    if (!(t_sl > 0.0))
      throw InputError(file, prefix + "nozzle_exit_area_m2",
                       "leaves a thrust of " + number_text(t_sl) + " N at sea-level pressure (vacuum thrust " +
                           number_text(thrust_N) + " N less 101325 Pa x " + number_text(exit_area_m2) +
                           " m^2): the engine would not run at sea level");
  }

  /// Throws InputError naming vehicle.stages[k].restart_cutoff_s or restart_coast_s:
  /// restarts of a solid stage, with a throttle schedule or strap-on boosters on the
  /// stage, sizes that differ, cut-offs not strictly increasing within the burn (more
  /// than kMinGapS from the ignition, each other and the burnout), coasts not finite
  /// or shorter than kMinGapS.
  void validate_restarts(const std::string& file, std::size_t k) const {
    const Stage& st = stages.at(k);
    if (st.restart_cutoff_s.empty() && st.restart_coast_s.empty()) return;
    const std::string p = "vehicle.stages[" + std::to_string(k) + "].";
    if (st.solid)
      throw InputError(file, p + "restart_cutoff_s", "a solid stage (propellant_type = \"solid\") cannot shut down and restart");
    if (st.restart_coast_s.size() != st.restart_cutoff_s.size())
      throw InputError(file, p + "restart_coast_s", "needs one coast per restart_cutoff_s entry (" +
                                                        std::to_string(st.restart_cutoff_s.size()) + "), got " +
                                                        std::to_string(st.restart_coast_s.size()));
    if (!st.throttle.empty())
      throw InputError(file, p + "restart_cutoff_s", "a stage with restarts flies at full throttle: give no throttle schedule");
    for (const BoosterGroup& b : boosters)
      if (b.stage == static_cast<int>(k) + 1)
        throw InputError(file, p + "restart_cutoff_s", "a stage with strap-on boosters cannot restart");
    double before = 0.0;
    for (std::size_t r = 0; r < st.restart_cutoff_s.size(); ++r) {
      const double c = st.restart_cutoff_s[r], coast = st.restart_coast_s[r];
      const std::string i = "[" + std::to_string(r) + "]";
      if (!(std::isfinite(c) && c > before + kMinGapS && c < st.burn_time_s - kMinGapS))
        throw InputError(file, p + "restart_cutoff_s" + i,
                         "must be finite, after " + number_text(before) + " s and before the burnout (" +
                             number_text(st.burn_time_s) + " s of burning), by more than 1 ms; got " + number_text(c));
      if (!(std::isfinite(coast) && coast >= kMinGapS && coast <= 1e6))
        throw InputError(file, p + "restart_coast_s" + i, "must lie in [0.001, 1e6] s, got " + number_text(coast));
      before = c;
    }
  }

  static constexpr double kMergeS = 1e-6;  ///< phase boundaries closer than this are one
  /// Distinct phase boundaries must lie further apart than this (below it and above
  /// kMergeS the order of the events would be ambiguous).
  static constexpr double kMinGapS = 1e-3;

  /// Throws InputError when a booster group burns out after its core stage stops
  /// thrusting (thrust_end_s with `separation_offset_s`), or when two events of a
  /// stage's booster timeline (its ignition, its end of thrust, every group's
  /// ignition and burnout) are neither the same instant (within kMergeS) nor
  /// kMinGapS apart. validate() checks it with offset 0; the simulator again with
  /// its staging plan's offset.
  void validate_timeline(const std::string& file, double separation_offset_s) const {
    for (std::size_t g = 0; g < boosters.size(); ++g) {
      const BoosterGroup& b = boosters[g];
      const double end = thrust_end_s(static_cast<std::size_t>(b.stage - 1), separation_offset_s);
      if (b.burnout_s() > end + kMergeS)
        throw InputError(file, "vehicle.boosters[" + std::to_string(g) + "].burn_time_s",
                         "the group burns out at " + number_text(b.burnout_s()) + " s after stage " +
                             std::to_string(b.stage) + " ignites, after that stage stops thrusting (" + number_text(end) +
                             " s): boosters are dropped before or with their core stage");
    }
    for (std::size_t k = 0; k < stages.size(); ++k) {
      std::vector<std::pair<double, std::string>> ev{{0.0, "ignition of stage " + std::to_string(k + 1)},
                                                     {thrust_end_s(k, separation_offset_s), "its end of thrust"}};
      for (std::size_t g = 0; g < boosters.size(); ++g) {
        if (boosters[g].stage != static_cast<int>(k) + 1) continue;
        const std::string p = "vehicle.boosters[" + std::to_string(g) + "]";
        ev.push_back({boosters[g].ignition_delay_s, "the ignition of " + p});
        ev.push_back({boosters[g].burnout_s(), "the burnout of " + p});
      }
      for (std::size_t r = 0; r < stages[k].restart_cutoff_s.size(); ++r)
        ev.push_back({stages[k].restart_cutoff_s[r],
                      "the cut-off vehicle.stages[" + std::to_string(k) + "].restart_cutoff_s[" + std::to_string(r) + "]"});
      for (std::size_t e = 0; e < jettisons.size(); ++e) {
        const Jettison& j = jettisons[e];
        if (j.trigger != Jettison::Trigger::kTime || j.stage != static_cast<int>(k) + 1) continue;
        const std::string p = "vehicle.jettison[" + std::to_string(e) + "]";
        const bool last = k + 1 == stages.size();
        if (j.value > thrust_end_s(k, separation_offset_s) + (last ? -kMinGapS : kMergeS))
          throw InputError(file, p + ".time_s",
                           "at " + number_text(j.value) + " s after the ignition of stage " + std::to_string(k + 1) +
                               ", after that stage stops thrusting (" + number_text(thrust_end_s(k, separation_offset_s)) +
                               " s): a timed jettison lies within its stage's burn (before the last stage's burnout)");
        ev.push_back({j.value, "the jettison of " + p});
      }
      for (std::size_t i = 0; i < ev.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) {
          const double d = std::fabs(ev[i].first - ev[j].first);
          if (d > kMergeS && d <= kMinGapS)
            throw InputError(file, "vehicle.boosters",
                             ev[i].second + " and " + ev[j].second + " are " + number_text(d) +
                                 " s apart: make them the same instant or more than 1 ms apart");
        }
    }
  }
};

}  // namespace ascendo
