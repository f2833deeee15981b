#pragma once
/// \file
/// The whole optimisation pipeline behind one call:
///
///     OptimizeReport r = opt::optimize(mission, request);
///
/// 1. the request is validated against the mission (targets before anything else);
/// 2. the smooth models are chosen (opt/optimiser_models.hpp);
/// 3. the mission's gravity turn is simulated for the start and the guess
///    (opt/from_simulation.hpp); where it does not reach the end of the last burn
///    the guess is interpolated towards the target (OptimizeRequest::guess_from);
/// 4. the AscentProgram is built and the request's pieces added to it: the
///    steering cost, the injection or orbit target, path limits, the objective;
///    Ipopt solves it;
/// 5. with a free payload and a start after the pitch kick, the start depends on the
///    lift-off mass: 3–4 are repeated from the solved payload (warm-started) until
///    it changes by less than `payload_tolerance_kg` (a lift-off start does not
///    depend on the payload and is solved once);
/// 6. with a mesh tolerance (MeshRefinement), the error of every segment is estimated
///    (opt/mesh.hpp); segments above the tolerance are split and the program solved
///    again, warm-started from the previous solution interpolated onto the new mesh and
///    its multipliers carried there (MeshRefinement::warm_passes), until every error is
///    below the tolerance or the pass limit stops it (status "mesh_tolerance_unmet");
/// 7. the solution is re-flown open loop with the CVODE simulator and the mission's
///    own models, and the re-flight is judged against the target (opt/verify.hpp);
/// 8. with path limits, the re-flight is judged against them too (verify_path_limits).
///    The limits are imposed at the collocation points only, and the quadratic control
///    between them can carry the vehicle past a bound (at the end of an arc where the
///    bound is active, docs/liquid-launcher.md). When a re-flown maximum exceeds its limit
///    beyond the tolerance, that bound is tightened by the excess plus the tolerance and
///    1–7 are repeated warm from the previous solution, at most `max_backoff_solves`
///    times (PathLimitBackoff); a re-flight still beyond a limit is "path_limit_exceeded".
/// The report says "solved" only when the re-flight meets the target and the limits.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/opt/from_simulation.hpp"
#include "ascendo/opt/mesh.hpp"
#include "ascendo/opt/optimiser_models.hpp"
#include "ascendo/opt/orbit_target.hpp"
#include "ascendo/opt/solver.hpp"
#include "ascendo/opt/verify.hpp"
#include "ascendo/sim/mission.hpp"
#include "ascendo/sim/simulator.hpp"

namespace ascendo::opt {

/// What a user's extension of the program sees: the problem and the handles of the
/// program's phases and payload (docs/architecture.md shows one in use).
struct ProgramPieces {
  Problem& problem;
  const std::vector<PhaseHandle<7, 3, 0>>& burns;   ///< one per burn phase, in firing order
  const std::vector<PhaseHandle<7, 0, 0>>& coasts;  ///< the free coasts, in firing order
  VarBlock payload;
  const Mission& mission;
};

/// Mesh refinement to a stated accuracy of the collocation (opt/mesh.hpp).
struct MeshRefinement {
  double tolerance = 0.0;          ///< largest segment error accepted; 0: no refinement
  int max_passes = 6;              ///< refinement solves after the first solve, at most
  int max_segments_per_phase = 400;  ///< a phase is not split beyond this
  MeshErrorOptions error;
  /// Each pass starts from the previous pass's primal-dual point carried onto the new
  /// mesh (refined_warm_start, opt/mesh.hpp); a warm pass that does not converge is
  /// solved again from the primal point alone. false: every pass from the primal point
  /// alone (the previous solution resampled), Ipopt's own multipliers.
  bool warm_passes = true;

  /// Throws InputError (file "mesh refinement", key the field).
  void validate() const;
};

/// The mesh a report's solution was solved on, and how accurate it is.
struct MeshReport {
  std::vector<int> segments;                 ///< per phase of the program
  std::vector<std::vector<double>> nodes;    ///< per phase: node fractions
  std::vector<std::vector<double>> errors;   ///< per phase: segment errors
  double max_error = 0.0;
  int passes = 0;                            ///< refinement solves made
  double tolerance = 0.0;
  bool tolerance_met = false;
  std::string stopped_by;                    ///< why refinement stopped short ("" when met)
  std::vector<int> pass_iterations;          ///< Ipopt iterations of the first solve and each pass (a retried pass: both solves)
  std::vector<double> pass_max_error;        ///< the largest error after each of them
  /// Per solve as pass_iterations: it started from the previous pass's multipliers
  /// (MeshRefinement::warm_passes; false for the first solve and for a pass solved cold).
  std::vector<bool> pass_warm;
  std::vector<double> pass_wall_s;           ///< Ipopt's wall time of each (a retried pass: both solves), s
  int cold_retries = 0;                      ///< warm passes that failed and were solved cold
  /// Where the solved problem's rows sit on its mesh (with warm_passes): the start of
  /// the next pass is carried from it.
  std::shared_ptr<const MeshPlacement> placement;
};

/// What to optimise and how. Exactly one target: `injection` or a non-empty `orbit`.
struct OptimizeRequest {
  std::optional<InjectionTarget> injection;  ///< radius, speed, flight angle at the end of the last burn
  OrbitTarget orbit;                          ///< orbital elements there
  AscentObjective objective = AscentObjective::kMinimumSteering;
  /// Weight of the steering cost kept beside a mass objective, so that the thrust
  /// direction stays unique where it does not affect the mass. A mass objective
  /// costs 0.01 per kg, so the payload given up is of order weight × J / 0.01 kg
  /// (J in rad²·s: 1e-4 × 3 rad²·s / 0.01 = 0.03 kg).
  double steering_regularisation = 1e-4;
  ProgramOptions program;    ///< start, mesh, yaw, coasts, cut-offs (free_payload: set by the objective)
  MeshRefinement mesh;       ///< refinement (off by default: the uniform mesh of `program`)
  /// A guess replacing the simulated gravity turn (one sampled phase per burn phase,
  /// e.g. read by read_optimize_guess); empty: the simulation's.
  std::optional<AscentGuess> guess;
  AscentPathLimits limits;   ///< q, q·α, α, turn-rate limits (none by default; opt/path_limits.hpp)
  SolverOptions solver;
  SimOptions sim;            ///< the simulator of the guess and of the re-flight
  ReflightTolerances tolerances;
  /// The smooth models; when empty they are loaded from `fits_dir`.
  std::optional<OptimiserModels> models;
  std::string fits_dir;
  int max_solves = 4;                  ///< payload iterations of a kick start
  /// Back-off re-solves at most when the re-flight exceeds a path limit (0: none).
  int max_backoff_solves = 3;
  double payload_tolerance_kg = 0.01;
  double guess_sample_step_s = 1.0;    ///< sampling of the simulated guess
  /// The primal-dual point of an earlier solve of a program with the same layout (the
  /// previous target of a sweep: OptimizeReport::result via WarmStart::from): the first
  /// solve starts from it (the guess still builds the program); a start that does not fit
  /// the program, or from which Ipopt does not converge, falls back to the guess.
  std::optional<WarmStart> warm_start;
  /// Payload iterations and path-limit back-off solves start from the previous solve's
  /// multipliers as well as its primal point (false, the default: the primal point
  /// alone, the multipliers Ipopt's own). Off
  /// by default because the problem is not convex: on the paper case at 400 km the dual
  /// start ends at another local optimum (195.62 kg against 195.46 kg) than the documented
  /// runs; payload_map turns it on for its warm mode.
  bool dual_warm_start = false;
  /// What makes the guess when `guess` is empty (opt/from_simulation.hpp): kAuto
  /// flies the gravity turn and interpolates towards the target where it does not
  /// reach the end of the last burn.
  GuessFrom guess_from = GuessFrom::kAuto;
  /// The rise and kick of the gravity turn that makes the guess (empty: the
  /// mission's); the start after the kick stays the mission's.
  std::optional<PitchProgram> guess_pitch;
  /// Called on every program after the request's own pieces, before the solve: adds
  /// the user's constraints or costs. The re-flight checks only the target.
  std::function<void(ProgramPieces&)> extend;

  /// Throws InputError for a missing or double target, a target the vehicle cannot
  /// reach from its site (OrbitTarget::validate_for_site), invalid options, or a
  /// request the mission cannot have (ProgramOptions::validate).
  void validate(const Mission& mission) const;
};

/// The path-limit back-off of a run (step 8 of the file comment).
struct PathLimitBackoff {
  int solves = 0;  ///< back-off re-solves made
  /// The limits imposed in each solve of the pipeline, the requested ones first; the
  /// report's solution was solved with the last.
  std::vector<AscentPathLimits> imposed;
  /// Ipopt iterations of each of those runs (summed over its payload iterations, fallback
  /// solves and mesh-refinement passes), one per entry of `imposed` that was solved.
  std::vector<int> iterations;
  std::string stopped_by;  ///< why it stopped with a limit still exceeded ("" otherwise)
};

/// Everything a run of the pipeline found.
struct OptimizeReport {
  /// "solved" only when Ipopt converged and the re-flight met the target;
  /// "reflight_mismatch" when it converged and the re-flight did not;
  /// "mesh_tolerance_unmet" when it converged but refinement stopped with a segment
  /// error above the mesh tolerance (the re-flight is still made);
  /// "path_limit_exceeded" when the re-flight met the target but exceeded a requested
  /// path limit beyond its tolerance after the back-off (`path_check`); otherwise
  /// the solver's status (to_string(SolveStatus)).
  std::string status;
  SolveResult result;           ///< the last solve
  ProgramSolution solution;     ///< its reading in the mission's terms
  std::vector<int> burn_stage;  ///< per burn phase: its 1-based stage
  /// The mission as re-flown: the input with the solution's payload and coasts, a
  /// cut-off stage shortened to its solved burn (the unburnt propellant moved to its
  /// structure), and without the rise and kick when steering from lift-off.
  Mission mission;
  ProgramStart start;           ///< of the last solve
  FlightPoint guess_injection;  ///< the guess's end of the last burn (of the simulated gravity turn, or interpolated)
  /// What made the guess of the first solve: "gravity-turn", "interpolate", "file"
  /// (OptimizeRequest::guess), or "warm start" (it started from OptimizeRequest::warm_start,
  /// and no simulated guess was made); and why the gravity turn did not (empty when it did).
  std::string guess_generator;
  std::string guess_note;
  std::optional<FlightPoint> collocation_injection;
  std::optional<Resimulation> resimulated;
  std::optional<ReflightCheck> verification;
  std::optional<PathLimitCheck> path_check;  ///< with path limits and a re-flight
  PathLimitBackoff backoff;
  std::string reflight_error;   ///< why there is no re-flight (the vehicle hit the ground, ...)
  /// The usual values the flight exceeds (path_warnings of the re-flight's extremes,
  /// of the collocation's without a re-flight), with or without limits.
  std::vector<std::string> warnings;
  std::optional<MeshReport> mesh;  ///< with a mesh tolerance: the mesh and its errors
  int solves = 0;
  int iterations_total = 0;  ///< Ipopt iterations summed over the solves (payload iterations, mesh passes)
  bool first_solve_warm_started = false;  ///< the first solve started from the request's warm_start
  double solve_wall_s = 0.0;            ///< Ipopt's time, summed over the solves
  double build_and_solve_wall_s = 0.0;  ///< building the NLP and solving it, summed
  double build_and_solve_cpu_s = 0.0;
  double total_wall_s = 0.0;            ///< the whole pipeline
  std::string atmosphere_model, cd_model;  ///< OptimiserModels' descriptions

  bool converged() const { return result.solved(); }
  /// The re-flight met the target and the requested path limits.
  bool verified() const { return verification && verification->passed() && (!path_check || path_check->passed()); }
};

/// Runs the pipeline (see the file comment). Throws InputError for invalid input
/// and missing fits; a failed solve or re-flight is a report, not an exception.
OptimizeReport optimize(const Mission& mission, const OptimizeRequest& request);

/// Steps 1–3 alone: the models, the start and the guess the pipeline would use.
struct OptimizeSetup {
  OptimiserModels models;
  SimulatedStart start;
  std::vector<ProgramBurn> burns;
};
OptimizeSetup prepare(const Mission& mission, const OptimizeRequest& request);

}  // namespace ascendo::opt
