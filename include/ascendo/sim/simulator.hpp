#pragma once
/// \file
/// Forward simulation of an ascent with staging, and of every spent stage to impact.
///
/// The vehicle is integrated in the Cartesian ECI form (dynamics/cartesian.hpp)
/// from the pad, where the spherical form is singular. The flight is cut into
/// segments at every discontinuity (end of the vertical rise, end of the kick,
/// burnout, separation, ignition); the integrator is restarted at each. Within a
/// segment, events are found by root finding: maximum dynamic pressure
/// (dq/dt = 0, falling), apogee (ṙ = 0, falling) and impact (altitude = 0,
/// falling). Each separated stage becomes its own body, propagated with drag to
/// impact (or to `max_coast_s` if it stays in orbit), and so is every jettisoned
/// mass that has its own drag data (Jettison::followed).
///
/// Every flight ends in a FlightOutcome decided from its last state: an orbit, an
/// escape, a fall back to the ground (the vehicle is followed past the last burnout
/// to its impact when the burnout state is bound with its perigee below the
/// surface), or a limit of the integration. Only invalid input throws.
///
/// SUNDIALS appears only in the compiled library (src/sim/).

#include <optional>
#include <string>
#include <vector>

#include "ascendo/core/orbit.hpp"
#include "ascendo/core/types.hpp"
#include "ascendo/sim/mission.hpp"

namespace ascendo {

enum class IntegratorKind {
  kCvodeAdams,  ///< CVODE, Adams–Moulton with fixed-point iteration (non-stiff; default)
  kCvodeBdf,    ///< CVODE, BDF with Newton iteration and a dense linear solver
  kIda,         ///< IDA on the residual form F(t, x, x') = x' − f(t, x) = 0
};

const char* to_string(IntegratorKind k);
/// "adams", "bdf" or "ida"; throws InputError(file, key, ...) otherwise.
IntegratorKind integrator_from_string(const std::string& s, const std::string& file = "",
                                      const std::string& key = "integrator");

struct SimOptions {
  IntegratorKind integrator = IntegratorKind::kCvodeAdams;
  // Defaults from the tolerance study in docs/reproduction.md: at rtol 1e-9 the
  // paper's injection radius is within 2 m of the rtol 1e-13 answer.
  double rtol = 1e-9;            ///< relative tolerance
  double atol_position_m = 1e-3; ///< absolute tolerance on position components
  double atol_velocity_mps = 1e-6;
  double atol_mass_kg = 1e-5;
  double output_step_s = 1.0;    ///< sample spacing of the trajectories (0: events only)
  double max_coast_s = 20000.0;  ///< a spent stage still flying after this is "in orbit"
  long max_steps = 200000;       ///< integrator steps per flight segment before the body's flight is stopped
  bool propagate_stages = true;  ///< follow spent stages to impact

  /// Throws InputError naming `file` and the option for any invalid value.
  void validate(const std::string& file = "") const;

  /// Bounds checked by validate(): output_step_s is 0 or in [kMinOutputStepS,
  /// kMaxOutputStepS]; max_coast_s in [1 s, kMaxCoastS]; max_steps at most kMaxSteps.
  static constexpr double kMinOutputStepS = 1e-3;
  static constexpr double kMaxOutputStepS = 1e5;
  static constexpr double kMaxCoastS = 1e7;
  static constexpr long kMaxSteps = 100000000;
  /// The simulator stops with InputError (key output.step_s) rather than record
  /// more trajectory samples than this over all bodies (about 350 MB).
  static constexpr long kMaxSamples = 2000000;
};

enum class EventKind { kLiftoff, kEndOfRise, kEndOfKick, kBurnout, kSeparation, kIgnition,
                       kMaxDynamicPressure, kApogee, kImpact, kInjection, kEndOfCoast,
                       kStepLimit, kJettison, kCutoff, kRestart };
/// "liftoff", ..., "end_of_coast"; kStepLimit is "step_limit": the body's flight was
/// stopped after SimOptions::max_steps integrator steps in one segment; kJettison is
/// "jettison": the vehicle dropped one of Vehicle::jettisons (FlightEvent::jettison);
/// kCutoff ("cutoff") and kRestart ("restart"): a stage's engine shuts down for a
/// coast and re-ignites after it (Stage::restart_cutoff_s).
const char* to_string(EventKind k);

/// How the vehicle's flight ended. The vehicle is followed from lift-off through
/// the last burnout ("injection"); the burnout state's osculating orbit decides what
/// comes next.
enum class FlightOutcome {
  kOrbit,       ///< the last stage burnt out on a bound orbit (e < 1) with its perigee above the surface
  kSuborbital,  ///< the vehicle hit the ground: during the ascent, or after the last burnout (the
                ///< payload with the last stage, on a bound path whose perigee is below the surface)
  kEscape,      ///< the last stage burnt out on an unbound path (e >= 1): `orbit` holds its elements
  kMaxSteps,    ///< the vehicle's flight was stopped by SimOptions::max_steps in one segment
  kMaxCoast,    ///< after a suborbital burnout the vehicle was still falling SimOptions::max_coast_s later
};
/// "orbit", "suborbital", "escape", "max_steps" or "max_coast".
const char* to_string(FlightOutcome o);

/// Quantities derived from a Cartesian ECI state at time t (SI, angles in degrees).
struct FlightPoint {
  double t_s = 0.0;
  Vec7<double> x_eci = Vec7<double>::Zero();  ///< (r, v, m) in ECI
  double r_m = 0.0, altitude_m = 0.0;
  double latitude_deg = 0.0, longitude_deg = 0.0;  ///< geocentric, Earth-fixed
  double speed_mps = 0.0;            ///< relative to the rotating Earth
  double flight_angle_deg = 0.0;     ///< of the relative velocity, from the vertical
  double azimuth_deg = 0.0;          ///< heading of the relative velocity
  double inertial_speed_mps = 0.0;
  double inertial_flight_angle_deg = 0.0;
  double dynamic_pressure_pa = 0.0;
  double mach = 0.0;
  double mass_kg = 0.0;
  double downrange_km = 0.0;         ///< great-circle distance from the pad
  /// Set on the trajectory samples recorded at an event (several events can share
  /// one time, e.g. burnout, separation and ignition, with the mass jumping between).
  std::optional<EventKind> event;
};


struct FlightEvent {
  EventKind kind;
  int body = 0;   ///< index into SimulationResult::bodies
  int stage = 0;  ///< 1-based stage number the event refers to (0: none)
  FlightPoint at;
  /// 1-based booster group (Vehicle::boosters) for the ignition, burnout and
  /// separation of strap-on boosters; 0 for events of a core stage or of a body.
  int booster = 0;
  /// 1-based Vehicle::jettisons entry of a kJettison event (0 otherwise).
  int jettison = 0;
};

/// One flying body: the vehicle (body 0), a spent stage, a dropped booster group or
/// a followed jettisoned mass (Jettison::followed).
struct BodyTrajectory {
  std::string name;  ///< "vehicle", "stage 1", "booster <name>", "jettison <name>", ...
  int stage = 0;     ///< 1-based stage number of a spent stage; 0 for the vehicle, boosters, jettisons
  std::vector<FlightPoint> samples;
  /// 1-based booster group of a dropped booster body (0 otherwise). The motors of a
  /// group separate together and, without separation dynamics, fly the same path:
  /// one body stands for all `count` of them, with the mass of one.
  int booster = 0;
  int count = 1;
  /// 1-based Vehicle::jettisons entry of a jettisoned body (0 otherwise).
  int jettison = 0;
  /// The body as a file or identifier token: "vehicle", "stage_K", "booster_K" or
  /// "jettison_K" (the CSV file names, the OEM's OBJECT_ID).
  std::string key() const;
};

/// One burn phase as flown (Vehicle::burn_phases): the states at its start (after
/// the ignitions and drops at that boundary) and at its end (before the drops).
struct BurnRecord {
  int phase = 0;  ///< 1-based, in firing order
  int stage = 0;  ///< 1-based core stage
  FlightPoint begin, end;
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long root_evaluations = 0;
  int segments = 0;
};

struct SimulationResult {
  std::vector<BodyTrajectory> bodies;
  std::vector<FlightEvent> events;  ///< in time order per body
  FlightOutcome outcome = FlightOutcome::kSuborbital;  ///< how the vehicle's flight ended
  std::string termination;          ///< the same, in words, with the time and the reason
  /// The vehicle at the burnout of its last stage (whatever the outcome), if it got there.
  std::optional<FlightPoint> injection;
  /// Osculating elements at injection: an orbit, a hyperbola (kEscape) or the
  /// ballistic arc of a suborbital burnout.
  std::optional<OrbitalElements> orbit;
  std::vector<BurnRecord> burns;     ///< the burn phases flown, in order
  IntegratorStats stats;

  /// Injection on a bound orbit with its perigee above the surface.
  bool reached_orbit() const { return outcome == FlightOutcome::kOrbit; }
  /// Where the vehicle hit the ground (outcome kSuborbital), or null.
  const FlightPoint* impact() const;
  /// The vehicle's last recorded state: the injection for an orbit or an escape, the
  /// impact, or where the integration stopped.
  const FlightPoint& last_state() const;

  /// The first event of `kind` for `body` (and `stage` if non-zero) of a core stage
  /// (booster 0) or of booster group `booster` (1-based), if any.
  const FlightEvent* find(EventKind kind, int body = 0, int stage = 0, int booster = 0) const;
  /// The largest-q event of the vehicle.
  const FlightEvent* max_q() const;
  /// Index into `bodies` of the separated body of core stage `stage` (1-based), or
  /// of booster group `group` (1-based); -1 when there is none (find() then finds
  /// nothing for it).
  int stage_body(int stage) const;
  int booster_body(int group) const;
  /// Index into `bodies` of the followed body of Vehicle::jettisons entry `entry`
  /// (1-based), or -1.
  int jettison_body(int entry) const;
};

/// Derived flight quantities of a state (altitude, Mach, q, speeds, angles, ...).
FlightPoint describe_state(const Mission& mission, double t_s, const Vec7<double>& x_eci);

/// The Cartesian ECI state of the vehicle on the pad at t = 0: at rest on the
/// rotating Earth (or moving at the pitch program's initial speed and flight angle
/// towards the azimuth), full lift-off mass.
Vec7<double> liftoff_state(const Mission& mission);

/// The equations of motion the simulator integrates for a flying body: the one
/// force model (dynamics/ascent.hpp, ascent_derivative) with the mission's Earth,
/// atmosphere and aerodynamics, thrust `thrust_N` along the unit vector
/// `thrust_dir_eci` and mass flow `mdot_kgps` (0 and 0 on a coast); `thrust_N` is
/// the vacuum thrust, less the ambient pressure times `exit_area_m2` (vehicle/engine.hpp). The
/// optimiser's collocation dynamics call the same function (opt/ascent_dynamics.hpp).
Vec7<double> flight_rate(const Mission& mission, const Vec7<double>& x_eci, const Vec3<double>& thrust_dir_eci,
                         double thrust_N, double mdot_kgps, double exit_area_m2 = 0.0);

/// Simulates the mission. Throws InputError for an invalid mission or options and
/// SolveError when the integrator itself fails (a SUNDIALS error); every flight
/// of valid input is a result whose `outcome` says how it ended.
SimulationResult simulate(const Mission& mission, const SimOptions& options = {});

/// A thrust-direction program that replaces the gravity turn after the pitch kick
/// (for instance an optimised steering law being re-flown). `direction` returns a
/// unit vector in ECI for the vehicle at time t in state x during burn phase
/// `phase` (1-based, Vehicle::burn_phases; without boosters the phase is the stage
/// number). It must be continuous within a phase: the integrator restarts only at
/// the segment boundaries.
class SteeringLaw {
 public:
  virtual ~SteeringLaw() = default;
  virtual Vec3<double> direction(double t_s, const Vec7<double>& x_eci, int phase) const = 0;
};

/// Simulates the mission flying `steering` from the end of the pitch kick on.
SimulationResult simulate(const Mission& mission, const SimOptions& options,
                          const SteeringLaw& steering);

/// Follows one unpowered body of `mission` (its Earth, atmosphere, wind and the
/// vehicle's aerodynamics, as a spent stage flies) from ECI state `x_eci` at time
/// `t_s` to its impact, or until SimOptions::max_coast_s later: a result with that
/// one body ("body") and its events (apogee, impact or end_of_coast). Throws
/// InputError for an invalid mission or options, or a state that is not finite or
/// has no positive mass.
SimulationResult simulate_coast(const Mission& mission, const SimOptions& options, double t_s,
                                const Vec7<double>& x_eci);

/// The SUNDIALS release this library was compiled against, e.g. "6.4.1" (sundials_config.h).
std::string sundials_version();

}  // namespace ascendo
