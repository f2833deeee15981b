#pragma once
/// \file
/// Judging the CVODE re-flight of an optimised ascent against its target.
///
/// The collocation solution satisfies its terminal conditions to Ipopt's tolerance
/// by construction, so it proves nothing about the trajectory the vehicle would
/// fly. The independent check is the re-flight (`resimulate`): the optimised thrust
/// direction replayed open loop by the CVODE simulator with the mission's own
/// models (tables, not fits). `verify_reflight` compares the re-flown end of the
/// last burn with what was asked for, one check per target quantity, and a result
/// is only "solved" when every check passes.
///
///  - The paper's injection state (InjectionTarget): radius, speed and flight angle in
///    the target's frame (inertial for the paper).
///  - An orbit target (OrbitTarget): each requested element of the re-flown
///    osculating orbit; a circular target checks the perigee and the apogee
///    altitude against the circular altitude.
///
/// The default tolerances and the measurements behind them are in
/// docs/optimizer.md ("Verification"). Check names carry their unit
/// ("r_km", "inertial_speed_mps", "perigee_alt_km", "e", "raan_deg", ...): the values
/// of a check are in that unit.

#include <string>
#include <vector>

#include "ascendo/core/orbit.hpp"
#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/from_simulation.hpp"
#include "ascendo/opt/orbit_target.hpp"
#include "ascendo/opt/path_limits.hpp"
#include "ascendo/sim/simulator.hpp"

namespace ascendo::opt {

/// How far the re-flight may land from the target. SI except the angles.
struct ReflightTolerances {
  double radius_m = 1000.0;          ///< injection radius
  double speed_mps = 1.0;            ///< injection speed
  double flight_angle_deg = 0.02;    ///< injection flight angle
  double altitude_m = 5000.0;        ///< circular, perigee and apogee altitudes, semi-major axis
  double eccentricity = 1e-3;
  double angle_deg = 0.02;           ///< inclination and right ascension of the node
  double arg_perigee_deg = 0.5;      ///< argument of perigee
  /// Requested path limits (verify_path_limits): how far the re-flown angle of attack
  /// may exceed its bound, and q and q·α their limits, relative to the limit.
  double angle_of_attack_deg = 0.01;
  double path_relative = 0.002;
  /// How far the re-flown turn rate of the thrust direction (reflown_turn_rate) may
  /// exceed the turn-rate limit, deg/s.
  double turn_rate_dps = 0.01;

  /// Throws InputError (file "reflight tolerances") for a tolerance that is not
  /// finite and positive.
  void validate() const;

  /// Sets the tolerance named by `key` (the keys of `--reflight-tol`: r_km, v_mps,
  /// gamma_deg, alt_km, e, angle_deg, argp_deg, aoa_deg, q_rel, rate_dps) from `value` in that key's unit.
  /// Throws InputError (file "reflight tolerances", key `key`) for an unknown key or
  /// a value that is not finite and positive.
  void set(const std::string& key, double value);
};

/// The `set` keys, comma-separated, for help texts and messages.
inline constexpr const char* kReflightToleranceKeys = "r_km, v_mps, gamma_deg, alt_km, e, angle_deg, argp_deg, aoa_deg, q_rel, rate_dps";

/// One compared quantity.
struct ReflightCheckItem {
  std::string name;          ///< with its unit: "r_km", "apogee_alt_km", "e", "inclination_deg", ...
  double target = 0.0;
  double reflown = 0.0;
  double difference = 0.0;   ///< re-flown minus target (angles wrapped to (-180, 180])
  double tolerance = 0.0;
  bool passed = false;       ///< |difference| <= tolerance (false for a non-finite value)
};

/// Every check of one re-flight.
struct ReflightCheck {
  std::vector<ReflightCheckItem> checks;

  /// True when there is at least one check and all of them passed.
  bool passed() const;
  /// The failed checks in one line: "r_km: re-flown 6646.355, target 6649.7,
  /// difference -3.345 exceeds 1; ...". Empty when all passed.
  std::string failures() const;
};

/// The status word a verified solve reports: "reflight_mismatch" when the solve
/// converged but the check failed, otherwise to_string(result.status).
const char* verified_status(const SolveResult& result, const ReflightCheck& check);

/// One requested path limit against the re-flight: the largest excess over the
/// limit among the re-flown samples, and where it occurs.
struct PathLimitCheckItem {
  std::string name;       ///< "q_kpa", "q_alpha_kpa_deg", "angle_of_attack_deg" or "turn_rate_dps"; values in that unit
  double limit = 0.0;     ///< the requested limit where the excess is largest (α: the faded bound there)
  double reflown = 0.0;   ///< the re-flown value there
  double excess = 0.0;    ///< reflown − limit (negative: within it)
  double tolerance = 0.0;
  double t_s = 0.0;
  int burn = 0;           ///< 1-based burn phase (for a coast, the burn after it)
  int stage = 0;
  bool coast = false;
  bool passed = false;    ///< excess <= tolerance
};

/// Every requested path limit against the re-flight (empty without limits).
struct PathLimitCheck {
  std::vector<PathLimitCheckItem> checks;
  bool passed() const;  ///< true when every check passed (also without checks)
  /// The failed checks in one line: "angle_of_attack_deg: re-flown 5.127 at t = 56.00 s
  /// (burn 3, stage 1), limit 5, excess 0.127 exceeds 0.01". Empty when all passed.
  std::string failures() const;
};

/// The largest turn rate of the re-flown thrust direction: over consecutive steered
/// samples of the same burn (Resimulation::attitude; a sample less than 1 ms after the
/// last one measured is skipped), the angle between their thrust directions over
/// their time apart, in deg/s, and where (the later sample's time and burn). Not
/// measured: the hand-over from the pitch kick (or the pad) to the steering and the
/// shared instant of two burns, where the flown direction jumps by design (the
/// collocation bounds the jump by the limit times a step, opt/path_limits.hpp). Zero
/// without two such samples.
struct TurnRate {
  double max_dps = 0.0;
  double t_s = 0.0;
  int burn = 0;
};
TurnRate reflown_turn_rate(const Resimulation& reflight);

/// The mean turn rate (deg/s) from direction `a` to direction `b` (any lengths) over
/// `dt_s` > 0: the angle between them over the time; 0 for dt_s <= 0.
double turn_rate_dps(const Vec3<double>& a, const Vec3<double>& b, double dt_s);

/// The re-flight against the requested limits, with the tolerances
/// ReflightTolerances::angle_of_attack_deg, path_relative and turn_rate_dps: q over
/// every recorded sample of the burns and coasts, q·α and α over the steered samples
/// (Resimulation::attitude); α in the burns of the stages the bound applies to, against
/// the bound as the program imposes it, faded with q (AscentPathLimits); the turn rate
/// as reflown_turn_rate measures it.
PathLimitCheck verify_path_limits(const AscentPathLimits& limits, const Resimulation& reflight,
                                  const ReflightTolerances& tolerances = {});

/// The re-flown injection point against the paper's injection state.
ReflightCheck verify_reflight(const InjectionTarget& target, const FlightPoint& reflown,
                              const ReflightTolerances& tolerances = {});

/// Whether the re-flight ended in an orbit (FlightOutcome::kOrbit), as the check
/// "reached_orbit": target 1, re-flown 1 or 0, tolerance 0. An injection state
/// (radius, speed, flight angle) can be met within its tolerances by a re-flight
/// that falls back or escapes; `optimize` adds this check to an injection target's
/// (an orbit target's perigee floor covers it already).
ReflightCheckItem reached_orbit_check(const SimulationResult& reflight);

/// The re-flown osculating orbit against each requested element (altitudes above
/// `earth`'s radius). Throws InputError for an empty target.
ReflightCheck verify_reflight(const OrbitTarget& target, const EarthModel& earth,
                              const OrbitalElements& reflown, const ReflightTolerances& tolerances = {});


}  // namespace ascendo::opt
