// `ascendo optimize`: options into an opt::OptimizeRequest, opt::optimize, and the
// report printed (io/optimize_report.hpp).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/io/optimiser_fits.hpp"
#include "ascendo/io/optimize_report.hpp"
#include "ascendo/opt/optimize.hpp"
#include "cli_input.hpp"
#include "commands.hpp"
#include "help_text.hpp"
#include "progress.hpp"
#include "report.hpp"

namespace ascendo::cli {
namespace {

struct OptimizeArgs {
  ProgramForm form;
  std::string case_path, hessian = "exact", csv_dir, fits_dir, export_guess, maximize, guess_dir;
  std::string steer_from = "kick";
  int segments = 20, max_iterations = 500, aoa_stages = 0, mesh_max_passes = 6, limit_backoff = 3;
  double mesh_tol = 0.0;
  bool json = false, allow_yaw = false, mesh_cold = false;
  ProgressChoice progress;
  std::vector<std::string> targets, cutoffs, reflight_tols, throttles;  // KEY=VALUE items
  std::string epoch;  // --epoch: the UTC instant of lift-off
  std::string guess_from;  // --guess-from (empty: auto)
  double guess_kick_deg = std::nan(""), guess_rise_s = std::nan("");
  double coast_max_s = 0.0, max_q_kpa = 0.0, max_q_alpha_kpa_deg = 0.0, max_aoa_deg = 0.0, cutoff_min_s = 0.0,
         max_pitch_rate_dps = 0.0;
};

opt::OptimizeRequest make_request(const OptimizeArgs& a, const CaseFile& c) {
  const std::size_t stages = c.mission.vehicle.stages.size();
  opt::OptimizeRequest rq;
  for (const auto& [key, value] : key_values(a.targets, "--target")) {
    try {
      opt::set_orbit_element(rq.orbit, key, value);
    } catch (const InputError& e) {
      throw InputError("command line", "--target", e.problem());
    }
  }
  if (rq.orbit.empty()) {
    if (!c.target)
      throw InputError("command line", "--target", c.mission.source + " has no [target]: give orbit elements with --target");
    rq.injection = opt::InjectionTarget{c.target->radius_m, c.target->inertial_speed_mps,
                                        c.target->inertial_flight_angle_deg, opt::VelocityFrameKind::kInertial};
  }
  if (a.maximize == "payload") rq.objective = opt::AscentObjective::kMaximumPayload;
  else if (a.maximize == "final-mass") rq.objective = opt::AscentObjective::kMaximumFinalMass;
  else if (!a.maximize.empty()) throw InputError("command line", "--maximize", "expected payload or final-mass, got '" + a.maximize + "'");
  if (a.hessian == "lbfgs") rq.solver.hessian = opt::HessianMode::kLimitedMemory;
  else if (a.hessian != "exact") throw InputError("command line", "--hessian", "expected exact or lbfgs, got '" + a.hessian + "'");
  set_program_form(a.form, rq.solver, rq.program);
  rq.solver.max_iterations = a.max_iterations;
  rq.program.steer_from = opt::steer_from_string(a.steer_from, "command line", "--steer-from");
  rq.program.segments_per_burn = a.segments;
  rq.program.allow_yaw = a.allow_yaw;
  rq.program.cutoff_min_s = stage_cutoffs(a.cutoffs, a.cutoff_min_s, stages);
  if (!(a.coast_max_s >= 0.0 && a.coast_max_s <= 1e6)) throw InputError("command line", "--coast-max", "must lie in [0, 1e6] s");
  if (a.coast_max_s > 0.0) {
    if (stages < 2) throw InputError("command line", "--coast-max", "needs at least two stages");
    rq.program.coast_max_s.assign(stages, 0.0);
    rq.program.coast_max_s.back() = a.coast_max_s;
  }
  rq.limits.max_dynamic_pressure_pa = a.max_q_kpa * 1e3;
  rq.limits.max_q_alpha_pa_rad = a.max_q_alpha_kpa_deg * 1e3 * kRadPerDeg;
  rq.limits.max_angle_of_attack_deg = a.max_aoa_deg;
  rq.limits.aoa_stages = a.aoa_stages;
  rq.limits.max_pitch_rate_dps = a.max_pitch_rate_dps;
  rq.max_backoff_solves = a.limit_backoff;
  if (a.aoa_stages > 0 && !(a.max_aoa_deg > 0.0))
    throw InputError("command line", "--aoa-stages", "restricts the --max-aoa-deg bound, which is not given");
  for (const auto& [key, value] : key_values(a.reflight_tols, "--reflight-tol")) {
    try {
      rq.tolerances.set(key, value);
    } catch (const InputError& e) {
      throw InputError("command line", "--reflight-tol " + key, e.problem());
    }
  }
  if (!a.guess_from.empty()) {
    if (!a.guess_dir.empty())
      throw InputError("command line", "--guess-from", "a guess read with --guess replaces the generator: give one of them");
    rq.guess_from = opt::guess_from_string(a.guess_from, "command line", "--guess-from");
  }
  if (!std::isnan(a.guess_kick_deg) || !std::isnan(a.guess_rise_s)) {
    if (rq.guess_from == opt::GuessFrom::kInterpolate || !a.guess_dir.empty())
      throw InputError("command line", std::isnan(a.guess_kick_deg) ? "--guess-rise-s" : "--guess-kick-deg",
                       "sets the gravity turn of the guess, which --guess-from interpolate and --guess do not fly");
    PitchProgram p = c.mission.pitch;
    if (!std::isnan(a.guess_kick_deg)) {
      if (!(std::fabs(a.guess_kick_deg) < 90.0)) throw InputError("command line", "--guess-kick-deg", "must lie in (-90, 90) deg");
      p.kick_angle_deg = a.guess_kick_deg;
    }
    if (!std::isnan(a.guess_rise_s)) {
      if (!(a.guess_rise_s >= 0.0 && a.guess_rise_s <= 1e4)) throw InputError("command line", "--guess-rise-s", "must lie in [0, 1e4] s");
      p.rise_duration_s = a.guess_rise_s;
    }
    rq.guess_pitch = p;
  }
  rq.mesh.tolerance = a.mesh_tol;
  rq.mesh.max_passes = a.mesh_max_passes;
  rq.mesh.warm_passes = !a.mesh_cold;
  rq.sim = c.sim;
  // Validated here so that the errors name the command line's keys: "--target
  // apogee_km and e" for the target's "apogee_altitude and eccentricity".
  try {
    rq.validate(c.mission);
  } catch (const InputError& e) {
    if (e.file() != "orbit target" && e.file() != "program options" && e.file() != "path limits" &&
        e.file() != "mesh refinement")
      throw;
    std::string key = e.key();
    for (const opt::OrbitTargetKey& k : opt::kOrbitTargetKeys)
      if (const std::size_t at = key.find(k.field); at != std::string::npos) key.replace(at, std::string(k.field).size(), k.key);
    static const std::pair<const char*, const char*> kOptions[] = {
        {"coast_max_s", "--coast-max"}, {"segments_per_burn", "--segments"}, {"max_dynamic_pressure_pa", "--max-q-kpa"},
        {"max_q_alpha_pa_rad", "--max-q-alpha"}, {"max_angle_of_attack_deg", "--max-aoa-deg"},
        {"aoa_stages", "--aoa-stages"}, {"max_pitch_rate_dps", "--max-pitch-rate-dps"},
        {"tolerance", "--mesh-tol"}, {"max_passes", "--mesh-max-passes"}};
    for (const auto& [field, option] : kOptions)
      if (key.rfind(field, 0) == 0) key = option;
    if (key.rfind("cutoff_min_s[", 0) == 0) key = "--cutoff " + std::to_string(std::stoul(key.substr(13)) + 1);
    throw InputError("command line", e.file() == "orbit target" ? "--target " + key : key, e.problem());
  }
  if (!rq.orbit.empty() && rq.orbit.needs_dog_leg(c.mission.site.latitude_deg))
    std::fprintf(stderr, "ascendo optimize: note: inclination %.4g deg lies outside what a direct ascent from latitude "
                 "%.4g deg reaches; the ascent must yaw to turn the plane (a dog-leg), at a cost in payload\n",
                 *rq.orbit.inclination_deg, c.mission.site.latitude_deg);
  return rq;
}

void run(const OptimizeArgs& a) {
  CaseFile c = load_case_or_default(a.case_path);
  if (!a.epoch.empty())
    set_launch_epoch(c, parse_utc_epoch(a.epoch, "command line", "--epoch"), "command line", "--epoch");
  set_throttle_bounds(a.throttles, c.mission.vehicle);
  opt::OptimizeRequest rq = make_request(a, c);
  // The fits: --fits DIR first, then the data search path, the built-in fits and the
  // user cache; a missing fit is made and cached (io/optimiser_fits.hpp).
  FitSearch search;
  search.fits_dir = a.fits_dir;
  rq.models = optimiser_models(c.mission, search);
  if (!a.guess_dir.empty()) {
    // The program's burn phases: the vehicle's, each cut once more where an altitude-,
    // pressure- or heat-flux-triggered jettison drops its mass (as --csv numbers them).
    std::size_t phases = c.mission.vehicle.burn_phases().size();
    for (const Jettison& j : c.mission.vehicle.jettisons) phases += j.trigger == Jettison::Trigger::kTime ? 0 : 1;
    rq.guess = read_optimize_guess(a.guess_dir, c.mission.earth, phases);
  }
  if (!a.export_guess.empty()) {
    const nlohmann::json j = ascent_problem_json(c.mission, rq, opt::prepare(c.mission, rq));
    // nlohmann_json writes doubles round-trip exact; every write is checked.
    write_user_file(a.export_guess, j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n",
                    "problem file (--export-guess)");
    return;
  }
  // One line per Ipopt iteration; a free payload or coast solves again (iteration 0 anew).
  ProgressLine progress(a.progress, "ascendo optimize");
  int solve = 0;
  if (progress.enabled())
    rq.solver.progress = [&](const opt::IterationProgress& p) {
      if (p.iteration == 0 && !p.restoration) ++solve;
      progress.show("solve %d, iteration %d, objective %.9g, violation %.3g%s", solve, p.iteration, p.objective,
                    p.constraint_violation, p.restoration ? " (restoration)" : "");
    };
  const opt::OptimizeReport rep = opt::optimize(c.mission, rq);
  progress.finish();
  // Files only for a verified answer: a failed re-flight must not replace an earlier output.
  if (!a.csv_dir.empty() && rep.verified()) write_files_atomically(a.csv_dir, optimize_csv_files(rep));
  for (const std::string& w : rep.warnings) std::fprintf(stderr, "ascendo optimize: warning: %s\n", w.c_str());
  if (a.json) std::cout << json_text(optimize_json(c.mission.name, rq, rep)) << "\n";
  else std::fputs(optimize_summary(c.mission.name, rq, rep).c_str(), stdout);
  if (!rep.converged())
    throw SolveError("the collocation problem was not solved: " + std::string(opt::to_string(rep.result.status)) +
                     " (" + rep.result.ipopt_status + ")");
  if (rep.status == "mesh_tolerance_unmet")
    throw SolveError("the mesh refinement stopped with a segment error of " + number_text(rep.mesh->max_error) +
                     " above the tolerance " + number_text(rep.mesh->tolerance) + ": stopped by " + rep.mesh->stopped_by);
  if (rep.status == "path_limit_exceeded")
    throw VerificationError("the CVODE re-flight exceeds a path limit (status path_limit_exceeded): " +
                            rep.path_check->failures() +
                            (rep.backoff.stopped_by.empty() ? "" : "; back-off stopped by " + rep.backoff.stopped_by));
  if (!rep.verified())
    throw VerificationError("the CVODE re-flight misses the target (status reflight_mismatch): " +
                            (rep.verification ? rep.verification->failures() : rep.reflight_error));
  if (!a.json && !a.csv_dir.empty()) std::printf("  pitch program and trajectories written to %s/\n", a.csv_dir.c_str());
}

}  // namespace

void add_optimize_command(CLI::App& app) {
  auto a = std::make_shared<OptimizeArgs>();
  auto* cmd = app.add_subcommand("optimize", "Optimal ascent by direct collocation (Ipopt), verified by a CVODE re-flight");
  cmd->add_option("case", a->case_path, "Case file (TOML); default: the embedded paper case");
  cmd->add_option("--segments", a->segments, "Collocation segments per burn (default 20, at least 2, at most " +
                                                 std::to_string(opt::ProgramOptions::kMaxSegmentsPerBurn) + ")")->check(integer_in(-1000000000, 1000000000));
  cmd->add_option("--hessian", a->hessian, "exact | lbfgs (default exact)");
  add_program_form_options(cmd, a->form);
  cmd->add_flag("--json", a->json, "Print one JSON document on stdout");
  cmd->add_option("--csv", a->csv_dir, "Write the pitch program, the state history and the re-flown trajectory here");
  cmd->add_option("--epoch", a->epoch,
                  "UTC instant of lift-off, YYYY-MM-DDThh:mm:ssZ (overrides the case's flight.launch_epoch_utc): ties "
                  "the inertial frame and the RAAN of the target to it");
  cmd->add_option("--fits", a->fits_dir, "Directory searched first for the smooth model fits (then ASCENDO_DATA, the installed data, the built-in fits "
                  "and the user cache; a missing fit is made and cached, docs/data-files.md)");
  cmd->add_option("--max-iterations", a->max_iterations, "Ipopt iteration limit (default 500, at most 100000)")
      ->check(integer_in(0, 100000));
  cmd->add_option("--export-guess", a->export_guess,
                  "Write the problem (minimum steering, or maximum payload from lift-off; injection state or orbit elements) and its initial guess as JSON to this file and stop (no solve)");
  cmd->add_option("--target", a->targets, "Orbit element at the end of the last burn, KEY=VALUE, repeatable: circular_km, "
                  "a_km, e, perigee_km, apogee_km, inclination_deg, raan_deg, arg_perigee_deg (default: the case's [target] "
                  "injection state)");
  cmd->add_option("--maximize", a->maximize, "payload | final-mass (default: minimum steering)");
  cmd->add_option("--steer-from", a->steer_from, "kick | liftoff: steer after the case's pitch kick (default) or freely "
                  "from lift-off (docs/optimizer.md)");
  cmd->add_option("--mesh-tol", a->mesh_tol, "Refine the mesh until every segment's error (the state integrated across it "
                  "against the collocation, relative to the canonical units: 1e-7 = 0.64 m, 0.79 mm/s) is below this "
                  "(docs/optimizer.md); default 0: no refinement")->check(decimal_number());
  cmd->add_option("--mesh-max-passes", a->mesh_max_passes, "Refinement solves at most (default 6); the status is "
                  "mesh_tolerance_unmet (exit 3) when they do not reach --mesh-tol")->check(integer_in(0, 50));
  cmd->add_flag("--mesh-cold", a->mesh_cold, "Start each refinement pass from the previous solution alone (default: "
                "with its multipliers carried onto the new mesh; docs/optimizer.md)");
  cmd->add_option("--guess", a->guess_dir, "Start from the states.csv and pitch_program.csv that --csv wrote into this "
                  "directory (any mesh: interpolated onto this one)");
  cmd->add_option("--guess-from", a->guess_from, "gravity-turn | interpolate | auto: what makes the initial guess "
                  "(default auto: the simulated gravity turn, or where it does not reach the end of the last burn the "
                  "flight interpolated towards the target; docs/optimizer.md)");
  cmd->add_option("--guess-kick-deg", a->guess_kick_deg, "Pitch kick of the gravity turn that makes the guess (default: "
                  "the case's; the start after the kick stays the case's) [deg]")->check(decimal_number());
  cmd->add_option("--guess-rise-s", a->guess_rise_s, "Vertical rise of the gravity turn that makes the guess (default: "
                  "the case's) [s]")->check(decimal_number());
  add_progress_options(cmd, a->progress);
  cmd->add_flag("--allow-yaw", a->allow_yaw, "Let the thrust leave the vertical plane (for plane targets)");
  cmd->add_option("--coast-max", a->coast_max_s, "Allow a coast of free duration up to this many seconds before the last "
                  "stage ignites")->check(decimal_number());
  cmd->add_option("--max-q-kpa", a->max_q_kpa, "Dynamic pressure limit in every burn and coast [kPa]")->check(decimal_number());
  cmd->add_option("--max-q-alpha", a->max_q_alpha_kpa_deg, "q-alpha limit in every burn [kPa deg]")->check(decimal_number());
  cmd->add_option("--max-aoa-deg", a->max_aoa_deg, "Angle-of-attack bound in every burn of every stage, boosters included "
                  "(not in coasts: no attitude there) [deg]")->check(decimal_number());
  cmd->add_option("--aoa-stages", a->aoa_stages, "Apply --max-aoa-deg only in the burns of stages 1..N (default 0: every "
                  "stage)")->check(integer_in(0, 1000));
  cmd->add_option("--max-pitch-rate-dps", a->max_pitch_rate_dps, "Turn-rate limit of the thrust direction in every burn, "
                  "between consecutive collocation points and from the kick's attitude [deg/s]")->check(decimal_number());
  cmd->add_option("--limit-backoff", a->limit_backoff, "Re-solves at most with a bound tightened by the re-flown "
                  "excess when the CVODE re-flight exceeds a path limit (default 3; 0: none); a re-flight still beyond "
                  "a limit is path_limit_exceeded (exit 4)")->check(integer_in(0, 10));
  cmd->add_option("--cutoff-min", a->cutoff_min_s, "Let the last stage cut off early (liquid), after at least this many "
                  "seconds of burn")->check(decimal_number());
  cmd->add_option("--throttle", a->throttles, "STAGE=MIN:MAX, repeatable: let the optimiser choose that liquid stage's "
                  "throttle within [MIN, MAX] (fractions of full thrust; as the case keys throttle_min/throttle_max); its "
                  "schedule is then the start and its burn lasts until the propellant is exhausted");
  cmd->add_option("--cutoff", a->cutoffs, "STAGE=MIN_S, repeatable: let that stage (1-based) cut off early (liquid) after at "
                  "least MIN_S seconds of burn; its unburnt propellant separates with it");
  const opt::ReflightTolerances d;
  char defaults[160];
  std::snprintf(defaults, sizeof defaults, "; defaults %g km, %g m/s, %g deg, %g km, %g, %g deg, %g deg", d.radius_m / 1e3,
                d.speed_mps, d.flight_angle_deg, d.altitude_m / 1e3, d.eccentricity, d.angle_deg, d.arg_perigee_deg);
  cmd->add_option("--reflight-tol", a->reflight_tols,
                  std::string("KEY=VALUE, repeatable: how far the CVODE re-flight may land from the target before the answer "
                              "counts as wrong (status reflight_mismatch, exit 4; aoa_deg, q_rel and rate_dps: how far the re-flight "
                              "may exceed the path limits, status path_limit_exceeded); keys ") +
                      opt::kReflightToleranceKeys + defaults + " (docs/optimizer.md)");
  cmd->footer(kOptimizeHelp);
  cmd->callback([a] { run(*a); });
}

}  // namespace ascendo::cli
