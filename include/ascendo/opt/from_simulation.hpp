#pragma once
/// \file
/// The optimiser fed and checked by the forward simulator.
///
///  - `start_from_simulation` flies the mission's gravity turn with the CVODE
///    simulator and returns where the optimisation starts (the end of the pitch
///    kick, or lift-off) and the simulated trajectory of every burn phase, with the
///    thrust along the Earth-relative velocity, as the initial guess. Nobody writes
///    a guess by hand.
///  - `CollocationSteering` replays the optimised thrust direction (the quadratic
///    control interpolant of each burn) as a SteeringLaw, and `resimulate` re-flies
///    it open loop with the CVODE simulator from the pad. With the mission's own
///    models (the tables) the gap to the collocation injection holds both the
///    transcription error and the difference between the fits and the tables.
///
/// The optimiser separates stages at burnout, so a mission with a non-zero
/// separation offset is rejected (InputError). A coast before an ignition
/// (StagingPlan::coast_before_s) is sampled into AscentGuess::coasts; `resimulate`
/// steers the burns and flies the coasts of the mission.
///
/// Where the gravity turn gives no guess (it falls back or hits the ground before
/// the end of the last burn), `start_with_guess` makes one without luck:
/// `interpolated_guess` builds the flight between the start and the target's
/// radius, speed and flight angle from the vehicle's own mass history (exact) and a
/// kinematic profile of speed and flight angle along the Δv already spent, whose
/// one shape parameter is solved so that the profile reaches the target radius.

#include <optional>
#include <string>
#include <vector>

#include "ascendo/core/orbit.hpp"
#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/opt/orbit_target.hpp"
#include "ascendo/opt/path_limits.hpp"
#include "ascendo/opt/solver.hpp"
#include "ascendo/sim/mission.hpp"
#include "ascendo/sim/simulator.hpp"

namespace ascendo::opt {

/// What makes the initial guess of a program.
enum class GuessFrom {
  kGravityTurn,  ///< the simulated gravity turn's samples (fails when it does not reach the end of the last burn)
  kInterpolate,  ///< interpolated_guess between the start and the target: always a guess
  /// the gravity turn where it reaches the end of the last burn near the target
  /// (radius within kAutoRadiusMiss times the target's altitude of the target's,
  /// speed within kAutoSpeedMiss of its speed), else the interpolation
  kAuto,
};
inline constexpr double kAutoRadiusMiss = 1.0;
inline constexpr double kAutoSpeedMiss = 0.1;
/// "gravity-turn", "interpolate", "auto".
const char* to_string(GuessFrom g);
/// Inverse of to_string; throws InputError(file, key, ...) naming the accepted values.
GuessFrom guess_from_string(const std::string& s, const std::string& file, const std::string& key);

/// Where a program starts and the guess it starts from, from a simulated gravity turn.
struct SimulatedStart {
  ProgramStart start;
  AscentGuess guess;
  FlightPoint guess_injection;  ///< the guess's injection (end of the last burn)
  GuessFrom generator = GuessFrom::kGravityTurn;  ///< what made `guess` (never kAuto)
  /// Why the gravity turn did not make the guess (empty when it did).
  std::string gravity_turn_failure;
};

/// The end of the last burn a guess heads for: radius, inertial speed and inertial
/// flight angle from the local vertical (90°: horizontal), and the inclination of the
/// orbit when the target fixes it.
struct GuessTarget {
  double radius_m = 0.0;
  double speed_mps = 0.0;
  double flight_angle_deg = 90.0;
  /// The speed and angle above are relative to the rotating Earth (an Earth-relative
  /// injection target) instead of inertial.
  bool earth_relative = false;
  std::optional<double> inclination_deg;
};

/// The GuessTarget of an injection target or of orbit elements (one of them): the
/// injection state itself; for an orbit, its perigee (implied by the elements, else
/// the semi-major axis, else the apogee, else 200 km) flown horizontally at the
/// vis-viva speed of the orbit (the circular speed when the size is not fixed).
GuessTarget guess_target(const EarthModel& earth, const std::optional<InjectionTarget>& injection,
                         const OrbitTarget& orbit);

/// How start_with_guess makes its guess.
struct GuessSettings {
  GuessFrom from = GuessFrom::kAuto;
  /// The vertical rise and pitch kick of the gravity turn that makes the guess
  /// (its rise_duration_s, kick_angle_deg, kick_duration_s); empty: the mission's.
  /// The start of a kick program is always the mission's own kick.
  std::optional<PitchProgram> pitch;
  double sample_step_s = 1.0;  ///< sampling of the guess
  /// Throws InputError (file "guess settings", key naming the field).
  void validate() const;
};

/// The start of `program` (as start_from_simulation: the mission's own rise and
/// kick, or the pad) and a guess by `settings.from`. With kAuto a gravity turn that
/// does not reach the end of the last burn, or ends far from `target` (GuessFrom),
/// gives way to interpolated_guess (the reason in SimulatedStart::gravity_turn_failure); with kGravityTurn it throws
/// InputError as start_from_simulation does. Throws InputError for an invalid
/// mission or settings and for a mission whose start the simulator cannot reach.
SimulatedStart start_with_guess(const Mission& mission, const SimOptions& sim, const ProgramOptions& program,
                                const GuessTarget& target, const GuessSettings& settings);

/// A guess of every burn phase (and of every coast before an ignition) of
/// `program` from `start` to `target`, flown on the nominal timeline: burns of
/// their nominal duration, the mission's coasts (StagingPlan::coast_before_s). Per
/// sample: the mass of the vehicle's flow and drops (exact at full throttle); the
/// speed relative to the Earth from the start's to the target's in proportion to
/// the ideal Δv spent, the flight angle from the start's to the target's as
/// (Δv fraction)^q, with q solved (bisection) so that the integrated radius ends on
/// the target's (scaled onto it when no q reaches it); the ground track a great
/// circle at the launch azimuth (with an inclination target and yaw allowed, the
/// azimuth of that inclination nearest to it); the thrust along the relative
/// velocity (vertical at rest). The first sample is `start.state` exactly; the
/// difference between the start and the profile fades out over the first burn.
AscentGuess interpolated_guess(const Mission& mission, const ProgramOptions& program, const ProgramStart& start,
                               const GuessTarget& target, double sample_step_s = 1.0);

/// Flies `mission`'s gravity turn with `sim` (its tolerances and integrator; the
/// trajectory sampled every `sample_step_s`, spent stages not propagated) and
/// returns the start of the steering (SteerFrom::kKick: where the simulator hands
/// the thrust to a steering law, the end of the pitch kick — of the vertical rise
/// without a kick, lift-off when the mission starts with an initial speed and
/// flight angle instead; kLiftoff: the pad at t = 0) and the samples of every burn
/// phase from there as the guess. Throws InputError for an invalid mission or
/// options, a mission the optimiser cannot represent, a gravity turn that does not
/// reach the end of the last burn, and a kick start that is still vertical.
SimulatedStart start_from_simulation(const Mission& mission, const SimOptions& sim, SteerFrom steer_from,
                                     double sample_step_s = 1.0);

/// The mission the simulator flies with a program's steering: `mission` itself
/// after the pitch kick; from lift-off, the same without its vertical rise, kick
/// and initial speed (the steering law flies from t = 0).
Mission steered_mission(const Mission& mission, SteerFrom steer_from);

/// The optimised thrust direction as a SteeringLaw: the control interpolant of the
/// burn phase `phase` at time t, normalised (the state is not used: open loop).
class CollocationSteering final : public SteeringLaw {
 public:
  /// One collocation phase per burn phase, in firing order (the burns of
  /// SolveResult::phases of an ascent).
  explicit CollocationSteering(std::vector<PhaseTrajectory> phases);
  /// Per burn phase, the collocation phases that steer it one after another (several
  /// where the program cuts the burn at an event jettison, ProgramStart::event_jettisons).
  explicit CollocationSteering(std::vector<std::vector<PhaseTrajectory>> pieces);
  Vec3<double> direction(double t_s, const Vec7<double>& x_eci, int phase) const override;

 private:
  void check() const;
  std::vector<std::vector<PhaseTrajectory>> phases_;
};

/// The re-flown vehicle at one recorded sample of a steered burn: the thrust
/// direction the steering flew there (the body axis) and what it met.
struct ReflownAttitude {
  double t_s = 0.0;
  int burn = 0;  ///< 1-based burn phase
  Vec3<double> thrust_dir_eci = Vec3<double>::Zero();
  double dynamic_pressure_pa = 0.0;
  double angle_of_attack_deg = 0.0;  ///< between thrust_dir_eci and the air-relative velocity
};

/// A re-flown solution.
struct Resimulation {
  SimulationResult simulation;
  FlightPoint injection;
  OrbitalElements orbit;
  /// q, q·α and α over the vehicle's recorded samples up to injection, per burn
  /// phase and coast (opt/path_limits.hpp): q with the mission's atmosphere and wind
  /// at every sample, α and q·α at the samples steered by the solution (from the
  /// start of the steering; the rise and kick before it are the mission's).
  PathExtremes path;
  std::vector<ReflownAttitude> attitude;  ///< the steered samples (a boundary's in both phases)
};

/// Re-flies `result` with the CVODE simulator: simulate(mission, sim, steering)
/// with CollocationSteering of its phases, and measures its path extremes. Throws InputError when the result does
/// not have one burn per burn phase of the mission, and when the re-flown vehicle has
/// no injection point (it hit the ground).
/// `event_jettisons`: where the program cut the burns at altitude- or pressure-triggered
/// jettisons (ProgramStart::event_jettisons); the re-flight drops them by their triggers.
Resimulation resimulate(const Mission& mission, const SimOptions& sim, const SolveResult& result,
                        const std::vector<JettisonTiming>& event_jettisons = {});

/// The injection point of a collocation solution: the last state of the last burn,
/// described as the simulator describes its states.
FlightPoint collocation_injection(const Mission& mission, const SolveResult& result);

/// Steering angles of a thrust direction u at state x (ECI), in degrees.
struct SteeringAngles {
  double pitch_deg = 0.0;           ///< angle of u from the local vertical
  double yaw_deg = 0.0;             ///< heading of u's horizontal part, from north, clockwise
  double angle_of_attack_deg = 0.0; ///< angle between u and the Earth-relative velocity
};
SteeringAngles steering_angles(const EarthModel& earth, const Vec7<double>& x_eci,
                               const Vec3<double>& u);

}  // namespace ascendo::opt
