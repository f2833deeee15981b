#pragma once
/// \file
/// The optimiser fed and checked by the forward simulator.
///
///  - `ascent_setup_from_simulation` turns a Mission into the paper's collocation
///    problem: it flies the mission's gravity turn with the CVODE simulator, starts
///    the optimisation at the end of the pitch kick (the simulated state there) and
///    samples the simulated trajectory of every burn, with the thrust along the
///    Earth-relative velocity, as the initial guess. Nobody writes a guess by hand.
///  - `load_optimiser_models` reads the smooth (C2) fits of the mission's own
///    atmosphere and Cd table (data/fits/), which Ipopt needs; `solve_ascent_smooth`
///    solves the problem with them (compiled once in ascendo_opt).
///  - The start is where the simulator hands the thrust over to a steering law:
///    the end of the pitch kick (of the vertical rise without a kick, or lift-off
///    when the mission starts with an initial speed and flight angle instead).
///  - `CollocationSteering` replays the optimised thrust direction (the quadratic
///    control interpolant of each burn) as a SteeringLaw, and `resimulate` re-flies
///    it open loop with the CVODE simulator from the pad: the same vertical rise and
///    kick, then the optimised program. With the mission's own models (the tables)
///    the gap to the collocation injection holds both the transcription error and
///    the difference between the fits and the tables.
///
/// The optimiser's vehicle has no lift and separates at burnout, so a mission with
/// CL ≠ 0 or a non-zero separation offset is rejected (InputError). A coast before
/// an ignition (StagingPlan::coast_before_s) is sampled into AscentGuess::coasts;
/// `resimulate` steers the burns and flies the coasts of the mission.

#include <string>
#include <vector>

#include "ascendo/core/orbit.hpp"
#include "ascendo/environment/smooth_atmosphere.hpp"
#include "ascendo/vehicle/smooth_cd.hpp"
#include "ascendo/opt/ascent.hpp"
#include "ascendo/opt/solver.hpp"
#include "ascendo/sim/mission.hpp"
#include "ascendo/sim/simulator.hpp"

namespace ascendo::opt {

/// The problem and guess built from a simulation, with the simulated points that
/// anchor them.
struct AscentSetup {
  AscentSpec spec;
  AscentGuess guess;
  FlightPoint guess_injection;  ///< the gravity turn's injection (end of the last burn)
};

/// Builds the paper problem for `mission`: one burn per burn phase of the vehicle
/// (Vehicle::burn_phases; one per stage without boosters), payload, Earth, reference area
/// and azimuth from the mission, `target` at the end of the last burn,
/// `segments_per_burn` Hermite–Simpson segments in every burn. The gravity turn is
/// flown with `sim` (its tolerances and integrator; the trajectory is sampled every
/// `sample_step_s`, spent stages are not propagated). Throws InputError for an
/// invalid mission, options, a mission the optimiser cannot represent, or a gravity
/// turn that does not reach the end of the last burn.
AscentSetup ascent_setup_from_simulation(const Mission& mission, const SimOptions& sim,
                                         const AscentTarget& target = {},
                                         int segments_per_burn = 20,
                                         double sample_step_s = 1.0);

/// Smooth models for the optimiser and the files they came from.
struct OptimiserModels {
  SmoothAtmosphere atmosphere;
  SmoothCd cd;
  std::string atmosphere_file;
  std::string cd_file;
};

/// The smooth models the optimiser flies for the mission's own models:
///  - a smooth atmosphere or Cd in the case (models.atmosphere_fit, vehicle.cd_fit):
///    that model itself;
///  - a constant Cd (vehicle.cd_constant, or a table of one value): that constant
///    exactly, no fit;
///  - a Cd table or a named atmosphere: the fit in `fits_dir` whose recorded content
///    hash (fit/fit_key.hpp) is that of the table's nodes or the model's values:
///    "<stem of the Cd table file>.json" and "atmosphere_<model name>.json" (the
///    names `ascendo fit` writes) first, then any other fit file of the directory.
/// A fit is never chosen by its name alone: with no matching fit, throws InputError
/// (the mission's file, key vehicle.cd_table or models.atmosphere) saying which fit
/// was found and what it was fitted to, and the `ascendo fit` command to run
/// (ascendo::opt does not link Ceres, so it does not refit). Throws InputError
/// naming the file for an invalid fit file.
OptimiserModels load_optimiser_models(const Mission& mission, const std::string& fits_dir);

/// solve_ascent with the smooth models (the exact-Hessian AD code is instantiated
/// once, in the library).
AscentSolution solve_ascent_smooth(const AscentSpec& spec, const OptimiserModels& models,
                                   const AscentGuess& guess, const SolverOptions& options = {});

/// The RK4 re-integration (resimulate_rk4) of a solution with the smooth models:
/// the same models as the collocation, an independent integrator.
Vec7<double> resimulate_rk4_smooth(const AscentSpec& spec, const OptimiserModels& models,
                                   const SolveResult& result, double dt = 0.1);

/// The optimised thrust direction as a SteeringLaw: the control interpolant of the
/// burn phase `phase` at time t, normalised (the state is not used: open loop).
class CollocationSteering final : public SteeringLaw {
 public:
  /// One collocation phase per burn phase, in firing order (the burns of
  /// SolveResult::phases of an ascent).
  explicit CollocationSteering(std::vector<PhaseTrajectory> phases);
  Vec3<double> direction(double t_s, const Vec7<double>& x_eci, int phase) const override;

 private:
  std::vector<PhaseTrajectory> phases_;
};

/// A re-flown solution.
struct Resimulation {
  SimulationResult simulation;
  FlightPoint injection;
  OrbitalElements orbit;
};

/// Re-flies `result` with the CVODE simulator: simulate(mission, sim, steering)
/// with CollocationSteering of its phases. Throws InputError when the result does
/// not have one burn per burn phase of the mission, and when the re-flown vehicle has
/// no injection point (it hit the ground).
Resimulation resimulate(const Mission& mission, const SimOptions& sim, const SolveResult& result);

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
