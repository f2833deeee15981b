// The optimisation pipeline (opt/optimize.hpp).
#include "ascendo/opt/optimize.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <utility>
#include <variant>

#include "ascendo/core/error.hpp"

namespace ascendo::opt {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

PhaseGuess guess_from(const PhaseTrajectory& ph) { return {ph.time_s, ph.state, ph.control}; }

// The previous solution as the guess of the next solve (coasts before their burn).
AscentGuess warm_guess(const SolveResult& r, std::size_t burns) {
  AscentGuess g;
  g.coasts.assign(burns, PhaseGuess{});
  for (const PhaseTrajectory& ph : r.phases) {
    if (ph.is_coast())
      g.coasts[g.phases.size()] = guess_from(ph);
    else
      g.phases.push_back(guess_from(ph));
  }
  return g;
}

ProgramOptions program_options(const OptimizeRequest& rq) {
  ProgramOptions o = rq.program;
  o.free_payload = rq.objective == AscentObjective::kMaximumPayload;
  return o;
}

// The mesh of every phase of a problem and, with a mesh tolerance, its segment errors.
MeshReport mesh_of(const Problem& problem, const SolveResult& r, const MeshRefinement& mesh) {
  MeshReport m;
  m.tolerance = mesh.tolerance;
  for (const PhaseLayout& L : problem.phases()) {
    m.segments.push_back(L.segments);
    m.nodes.push_back(L.mesh.empty() ? uniform_mesh(L.segments) : L.mesh);
  }
  if (mesh.tolerance > 0.0 && r.phases.size() == problem.phases().size()) {
    m.errors = segment_errors(problem, r, mesh.error);
    for (const std::vector<double>& e : m.errors)
      for (double v : e) m.max_error = std::max(m.max_error, v);
  }
  return m;
}

// The history of the refinement passes so far, from the report of an earlier solve.
void keep_pass_history(const MeshReport& from, MeshReport& to) {
  to.passes = from.passes;
  to.pass_iterations = from.pass_iterations;
  to.pass_max_error = from.pass_max_error;
  to.pass_warm = from.pass_warm;
  to.pass_wall_s = from.pass_wall_s;
  to.cold_retries = from.cold_retries;
}

// A solution interpolated onto other meshes (one per phase, in the problem's order)
// as the guess of the next solve.
AscentGuess resampled_guess(const SolveResult& r, const std::vector<std::vector<double>>& meshes, std::size_t burns,
                            const ProgramOptions& program) {
  AscentGuess g;
  g.coasts.assign(burns, PhaseGuess{});
  const int radau = program.collocation == Collocation::kRadau ? program.radau_points : 0;
  for (std::size_t p = 0; p < r.phases.size(); ++p) {
    const PhaseTrajectory& ph = r.phases[p];
    if (ph.is_coast())
      g.coasts[g.phases.size()] = resample(ph, meshes[p], false, radau);
    else
      g.phases.push_back(resample(ph, meshes[p], true, radau));
  }
  return g;
}

GuessSettings guess_settings(const OptimizeRequest& rq) {
  GuessSettings g;
  g.from = rq.guess_from;
  g.pitch = rq.guess_pitch;
  g.sample_step_s = rq.guess_sample_step_s;
  return g;
}

GuessTarget request_guess_target(const Mission& m, const OptimizeRequest& rq) {
  return guess_target(m.earth, rq.injection, rq.orbit);
}

SimulatedStart simulated_start(const Mission& m, const OptimizeRequest& rq) {
  return start_with_guess(m, rq.sim, program_options(rq), request_guess_target(m, rq), guess_settings(rq));
}

// The start alone (the same flight to the same state as simulated_start), its guess the
// gravity turn's samples at most: what a solve from a previous solution needs.
SimulatedStart start_of(const Mission& m, const OptimizeRequest& rq) {
  GuessSettings g = guess_settings(rq);
  g.from = GuessFrom::kGravityTurn;
  g.pitch.reset();
  try {
    return start_with_guess(m, rq.sim, program_options(rq), request_guess_target(m, rq), g);
  } catch (const InputError&) {  // the turn does not reach the end of the last burn
    return simulated_start(m, rq);
  }
}

// Builds the program of `mission` with the request's pieces and solves it. With
// `guess_only_holds_the_start` (the guess is the gravity turn's samples, not the request's
// guess) it solves only from a fitting WarmStart, else returns false without solving.
template <class Atmosphere>
bool solve_once(const Mission& mission, const Atmosphere& atm, const OptimiserModels& models,
                const OptimizeRequest& rq, const ProgramStart& start, const AscentGuess& guess, OptimizeReport& rep,
                const std::vector<std::vector<double>>& phase_mesh = {}, const WarmStart* warm = nullptr,
                bool guess_only_holds_the_start = false,
                const std::function<std::optional<WarmStart>(const Problem&)>& carry = {}) {
  const std::clock_t cpu0 = std::clock();
  const auto wall0 = Clock::now();
  ProgramOptions options = program_options(rq);
  if (!phase_mesh.empty()) options.phase_mesh = phase_mesh;
  AscentProgram<Atmosphere, SmoothCd> program(mission, atm, models.cd, options, start, guess);
  program.add_steering_cost(rq.objective == AscentObjective::kMinimumSteering ? 1.0 : rq.steering_regularisation);
  if (rq.injection)
    program.add_injection_target(*rq.injection);
  else
    program.add_orbit_target(rq.orbit);
  program.add_objective(rq.objective);
  if (rq.limits.any()) program.add_path_limits(rq.limits);
  if (rq.extend) {
    ProgramPieces pieces{program.problem(), program.burns(), program.coasts(), program.payload(), program.mission()};
    rq.extend(pieces);
  }
  // A placeholder guess is no start: without a fitting warm start the caller makes the guess.
  if (guess_only_holds_the_start && !(warm && warm->fits(program.problem()))) return false;
  // A start carried from another mesh of this program (a refinement pass) replaces `warm`.
  const std::optional<WarmStart> carried = carry ? carry(program.problem()) : std::nullopt;
  if (carried) warm = &*carried;
  rep.result = warm ? solve(program.problem(), rq.solver, *warm) : solve(program.problem(), rq.solver);
  rep.build_and_solve_cpu_s += static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  rep.build_and_solve_wall_s += seconds_since(wall0);
  rep.solution = program.read(rep.result);
  rep.burn_stage.clear();
  for (const ProgramBurn& b : program.burn_data()) rep.burn_stage.push_back(b.stage);
  rep.start = start;
  ++rep.solves;
  rep.iterations_total += rep.result.iterations;
  rep.solve_wall_s += rep.result.wall_time_s;
  if (rq.mesh.tolerance > 0.0) {
    MeshReport m = mesh_of(program.problem(), rep.result, rq.mesh);
    if (rep.mesh) keep_pass_history(*rep.mesh, m);
    if (rq.mesh.warm_passes) m.placement = std::make_shared<const MeshPlacement>(place_on_mesh(program.problem()));
    rep.mesh = std::move(m);
  }
  return true;
}

// Splits the segments above the mesh tolerance and solves again from the previous
// solution, until every segment error is below it or a limit stops it. With
// MeshRefinement::warm_passes a pass starts from the previous solution's primal-dual
// point carried onto the new mesh (refined_warm_start); a warm pass that fails is solved
// again from the primal point alone. A pass whose solve fails leaves the previous
// (solved) answer in place.
template <class Atmosphere>
void refine(const Mission& mission, const Atmosphere& atm, const OptimiserModels& models, const OptimizeRequest& rq,
            OptimizeReport& rep) {
  const MeshRefinement& mr = rq.mesh;
  rep.mesh->pass_iterations = {rep.result.iterations};
  rep.mesh->pass_max_error = {rep.mesh->max_error};
  rep.mesh->pass_warm = {false};
  rep.mesh->pass_wall_s = {rep.result.wall_time_s};
  while (true) {
    MeshReport& m = *rep.mesh;
    if (m.max_error <= mr.tolerance) {
      m.tolerance_met = true;
      m.stopped_by.clear();
      return;
    }
    if (m.passes >= mr.max_passes) {
      m.stopped_by = "the pass limit (" + std::to_string(mr.max_passes) + " refinement solves)";
      return;
    }
    std::vector<std::vector<double>> next;
    for (std::size_t p = 0; p < m.nodes.size(); ++p) {
      next.push_back(refine_mesh(m.nodes[p], m.errors[p], mr.tolerance));
      if (static_cast<int>(next.back().size()) - 1 > mr.max_segments_per_phase) {
        m.stopped_by = "the segment limit (" + std::to_string(mr.max_segments_per_phase) + " per phase)";
        return;
      }
    }
    const AscentGuess guess = resampled_guess(rep.result, next, rep.burn_stage.size(), rq.program);
    OptimizeReport before = rep;
    m.passes += 1;
    const std::shared_ptr<const MeshPlacement> placed = m.placement;
    const auto carry = [&](const Problem& problem) -> std::optional<WarmStart> {
      std::optional<MeshWarmStart> w = refined_warm_start(*placed, before.result, problem);
      if (!w) return std::nullopt;
      return std::move(w->start);
    };
    solve_once(mission, atm, models, rq, rep.start, guess, rep, next, nullptr, false,
               mr.warm_passes && placed ? carry : std::function<std::optional<WarmStart>(const Problem&)>{});
    int iterations = rep.result.iterations;
    double wall_s = rep.result.wall_time_s;
    bool warm = rep.result.warm_started;
    if (warm && !rep.result.solved()) {  // the primal start alone, as without warm passes
      solve_once(mission, atm, models, rq, rep.start, guess, rep, next);
      iterations += rep.result.iterations;
      wall_s += rep.result.wall_time_s;
      warm = false;
      rep.mesh->cold_retries += 1;
    }
    rep.mesh->pass_iterations.push_back(iterations);
    rep.mesh->pass_max_error.push_back(rep.mesh->max_error);
    rep.mesh->pass_warm.push_back(warm);
    rep.mesh->pass_wall_s.push_back(wall_s);
    if (!rep.result.solved()) {
      const std::string why = "the solve of pass " + std::to_string(rep.mesh->passes) + " (" +
                              to_string(rep.result.status) + ")";
      MeshReport history = *rep.mesh;
      rep.result = std::move(before.result);
      rep.solution = std::move(before.solution);
      rep.mesh = std::move(before.mesh);
      keep_pass_history(history, *rep.mesh);
      rep.mesh->stopped_by = why;
      return;
    }
  }
}

void fly_solution_throttle(Mission& m, const OptimizeReport& rep) {
  std::size_t burn = 0;
  for (const PhaseTrajectory& ph : rep.result.phases) {
    if (ph.is_coast()) continue;
    const int sn = rep.burn_stage.at(burn++);
    Stage& st = m.vehicle.stages.at(static_cast<std::size_t>(sn - 1));
    if (!st.throttleable() || ph.time_s.empty() || ph.control.front().size() < 4) continue;
    const double ignition_s = sn == 1 ? 0.0 : ph.time_s.front();
    // The collocation's control interpolant (quadratic through each segment's nodes and
    // midpoint, PhaseTrajectory::control_at) sampled kThrottleSamples times per segment,
    // within the bounds the points hold.
    constexpr int kThrottleSamples = 16;
    std::vector<std::pair<double, double>> samples;
    for (std::size_t j = 0; j + 2 < ph.time_s.size(); j += 2)
      for (int i = 0; i < kThrottleSamples; ++i) {
        const double t = ph.time_s[j] + (ph.time_s[j + 2] - ph.time_s[j]) * i / kThrottleSamples;
        samples.emplace_back(t - ignition_s, std::clamp(ph.control_at(t)(3), st.throttle_min, st.throttle_max));
      }
    samples.emplace_back(ph.time_s.back() - ignition_s, ph.control.back()(3));
    st.fly_throttle(st.throttle.followed_by(samples.front().first, samples, "optimiser solution",
                                            "vehicle.stages[" + std::to_string(sn - 1) + "].throttle"));
  }
}

// Steps 3–6 of the pipeline for `rq` (its limits as imposed): the payload's fixed
// point from `warm` (else the request's or the simulated guess) and the mesh
// refinement. Returns the mission with the solved payload and coasts; the report holds
// the last solve (not converged: the run stops there).
template <class Atmosphere>
Mission solve_program(Mission m, const Atmosphere& atm, const OptimiserModels& models, const OptimizeRequest& rq,
                      std::optional<AscentGuess> warm, std::optional<WarmStart> dual, OptimizeReport& rep) {
  const SteerFrom from = rq.program.steer_from;
  for (int k = 0; k < rq.max_solves; ++k) {
    // A solve from a previous solution needs only the start: the simulated guess (an
    // interpolation where the gravity turn misses) is made where a solve starts from it.
    const bool from_solution = warm.has_value() || (dual.has_value() && !rq.guess);
    SimulatedStart s = from_solution ? start_of(m, rq) : simulated_start(m, rq);
    bool simulated_guess = !from_solution;
    const auto make_guess = [&] {
      if (!simulated_guess) s = simulated_start(m, rq);
      simulated_guess = true;
    };
    const bool dual_given = dual.has_value();
    // A warm guess has the previous program's phases: its event jettisons where it chose them.
    ProgramStart start = s.start;
    if (warm) start.event_jettisons = rep.solution.event_jettisons;
    if (!solve_once(m, atm, models, rq, start, warm ? *warm : rq.guess ? *rq.guess : s.guess, rep, {},
                    dual ? &*dual : nullptr, !simulated_guess && !warm)) {
      make_guess();
      solve_once(m, atm, models, rq, s.start, s.guess, rep);
    }
    if (simulated_guess) rep.guess_injection = s.guess_injection;
    if (k == 0 && rep.guess_generator.empty()) {  // the first solve of the run
      rep.guess_generator = rq.guess ? "file" : rep.result.warm_started ? "warm start" : to_string(s.generator);
      rep.guess_note = rq.guess || !simulated_guess ? "" : s.gravity_turn_failure;
    }
    // The request's warm start seeds the first run only; a back-off run's multipliers are its own.
    if (k == 0 && dual_given && rep.backoff.solves == 0) rep.first_solve_warm_started = rep.result.warm_started;
    // The previous payload's solution usually starts the next solve close to its answer;
    // where Ipopt does not converge from it, the simulated gravity turn of this payload
    // is the independent second start.
    if (!rep.result.solved() && (warm || dual)) {
      make_guess();
      rep.guess_injection = s.guess_injection;
      solve_once(m, atm, models, rq, s.start, s.guess, rep);
    }
    if (!rep.result.solved()) return m;
    const double change = rep.solution.payload_kg - m.vehicle.payload_kg;
    m.vehicle.payload_kg = rep.solution.payload_kg;
    if (!rq.program.coast_max_s.empty()) m.staging.coast_before_s = rep.solution.coast_s;
    // Restarts: the next program starts from the chosen split; the coasts of the
    // simulated guess stay short (a long unpowered arc of the gravity turn falls back).
    for (std::size_t i = 0; i < m.vehicle.stages.size(); ++i)
      if (!m.vehicle.stages[i].restart_cutoff_s.empty())
        m.vehicle.stages[i].restart_cutoff_s = rep.solution.restart_cutoff_s.at(i);
    // A lift-off start does not depend on the payload: one solve is exact.
    if (from == SteerFrom::kLiftoff || std::fabs(change) < rq.payload_tolerance_kg) break;
    warm = warm_guess(rep.result, rep.burn_stage.size());
    if (rq.dual_warm_start) dual = WarmStart::from(rep.result);
    else dual.reset();
  }
  if (rq.mesh.tolerance > 0.0) refine(m, atm, models, rq, rep);
  return m;
}

// Step 7: the solution re-flown and judged against the target. False when the
// re-flight has no injection (the status is then set).
bool fly_back(Mission m, const OptimizeRequest& rq, OptimizeReport& rep) {
  // The restarts are re-flown with the split and the coasts the program chose.
  for (std::size_t k = 0; k < m.vehicle.stages.size(); ++k) {
    if (m.vehicle.stages[k].restart_cutoff_s.empty()) continue;
    m.vehicle.stages[k].restart_cutoff_s = rep.solution.restart_cutoff_s.at(k);
    m.vehicle.stages[k].restart_coast_s = rep.solution.restart_coast_s.at(k);
  }
  // A stage that cut off is re-flown with the burn it made; its unburnt propellant
  // counts as structure (it separates with the stage, or stays in the final mass).
  for (std::size_t k = 0; k < m.vehicle.stages.size(); ++k) {
    if (!(rq.program.cutoff_min_of(k) > 0.0)) continue;
    Stage& st = m.vehicle.stages[k];
    const double burn = rep.solution.stage_burn_s.at(k);
    const double unburnt = st.mdot_kgps() * (st.burn_time_s - burn);
    st.propellant_kg -= unburnt;
    st.structure_kg += unburnt;
    st.burn_time_s = burn;
  }
  // A stage whose throttle the program chose is re-flown with that throttle (the
  // collocation's interpolant, the case's schedule before the start), burning until its
  // propellant is exhausted.
  fly_solution_throttle(m, rep);
  rep.mission = steered_mission(m, rq.program.steer_from);
  rep.collocation_injection = collocation_injection(rep.mission, rep.result);
  rep.resimulated.reset();
  rep.verification.reset();
  rep.path_check.reset();
  try {
    rep.resimulated = resimulate(rep.mission, rq.sim, rep.result, rep.start.event_jettisons);
  } catch (const VerificationError& e) {
    rep.reflight_error = e.what();
    rep.status = "reflight_mismatch";
    return false;
  }
  rep.verification = rq.injection ? verify_reflight(*rq.injection, rep.resimulated->injection, rq.tolerances)
                                  : verify_reflight(rq.orbit, m.earth, rep.resimulated->orbit, rq.tolerances);
  if (rq.injection) rep.verification->checks.push_back(reached_orbit_check(rep.resimulated->simulation));
  return true;
}

// Step 8: the imposed limits tightened by each failed check's excess plus its
// tolerance (the excess is over the requested limit, so a structural overshoot of
// the interpolation between points is taken off the bound once).
AscentPathLimits backed_off(AscentPathLimits imposed, const PathLimitCheck& check) {
  for (const PathLimitCheckItem& c : check.checks) {
    if (c.passed) continue;
    const double by = c.excess + c.tolerance;
    if (c.name == "q_kpa") imposed.max_dynamic_pressure_pa -= by * 1e3;
    else if (c.name == "q_alpha_kpa_deg") imposed.max_q_alpha_pa_rad -= by * 1e3 * kRadPerDeg;
    else if (c.name == "angle_of_attack_deg") imposed.max_angle_of_attack_deg -= by;
    else if (c.name == "turn_rate_dps") imposed.max_pitch_rate_dps -= by;
  }
  return imposed;
}

template <class Atmosphere>
void run(const Mission& input, const Atmosphere& atm, const OptimiserModels& models, const OptimizeRequest& rq,
         OptimizeReport& rep) {
  Mission m = input;
  const std::size_t n_stages = m.vehicle.stages.size();
  // The guess flies each free coast at a quarter of its bound (at most 60 s: a long
  // unpowered arc of the gravity turn falls back to the ground).
  if (!rq.program.coast_max_s.empty()) {
    m.staging.coast_before_s.assign(n_stages, 0.0);
    for (std::size_t k = 1; k < n_stages; ++k)
      m.staging.coast_before_s[k] = std::min(0.25 * rq.program.coast_max_s[k], 60.0);
  }
  // Restarts: the bound of their coasts from the case (ProgramOptions::restart_coast_max_s),
  // the guess flying each at most 60 s like the free coasts above.
  OptimizeRequest imposed = rq;
  double longest = 0.0;
  for (Stage& st : m.vehicle.stages)
    for (double& c : st.restart_coast_s) {
      longest = std::max(longest, c);
      c = std::min(c, 60.0);
    }
  if (longest > 0.0 && rq.program.restart_coast_max_s == 0.0) imposed.program.restart_coast_max_s = 2.0 * longest;
  std::optional<AscentGuess> warm;
  std::optional<OptimizeReport> before;  // the answer before a back-off solve
  rep.backoff.imposed = {rq.limits};
  for (;;) {
    // The request's warm start (primal and multipliers) seeds the first solve; a back-off
    // solve starts from the previous answer's primal point, and with dual_warm_start from
    // its multipliers too (the program's layout is the same, only the limits' bounds move).
    std::optional<WarmStart> dual = rq.warm_start;
    if (rep.backoff.solves > 0) dual = rq.dual_warm_start ? std::optional<WarmStart>(WarmStart::from(rep.result)) : std::nullopt;
    const int iterations_before = rep.iterations_total;
    const Mission solved = solve_program(m, atm, models, imposed, warm, dual, rep);
    rep.backoff.iterations.push_back(rep.iterations_total - iterations_before);
    const bool flown = rep.result.solved() && fly_back(solved, imposed, rep);
    if (!flown && before) {  // a failed back-off solve leaves the previous answer reported
      const std::string why = "the back-off solve " + std::to_string(rep.backoff.solves) + " (" +
                              (rep.result.solved() ? std::string("its re-flight failed") : to_string(rep.result.status)) +
                              ")";
      // The previous answer, with the counts and times of every solve made, the failed ones too.
      const int solves = rep.solves, iterations = rep.iterations_total;
      const double solve_wall = rep.solve_wall_s, build_wall = rep.build_and_solve_wall_s,
                   build_cpu = rep.build_and_solve_cpu_s;
      PathLimitBackoff b = rep.backoff;
      rep = std::move(*before);
      rep.solves = solves;
      rep.iterations_total = iterations;
      rep.solve_wall_s = solve_wall;
      rep.build_and_solve_wall_s = build_wall;
      rep.build_and_solve_cpu_s = build_cpu;
      rep.backoff = std::move(b);
      rep.backoff.stopped_by = why;
      return;
    }
    if (!flown) {
      if (!rep.result.solved()) rep.mission = solved;
      return;
    }
    if (!rq.limits.any()) return;
    rep.path_check = verify_path_limits(rq.limits, *rep.resimulated, rq.tolerances);
    if (rep.path_check->passed() || !rep.verification->passed()) return;
    if (rep.backoff.solves >= rq.max_backoff_solves) {
      rep.backoff.stopped_by = "the back-off limit (" + std::to_string(rq.max_backoff_solves) + " re-solves)";
      return;
    }
    const AscentPathLimits next = backed_off(imposed.limits, *rep.path_check);
    const auto spent = [](double requested, double tightened) { return requested > 0.0 && !(tightened > 0.0); };
    if (spent(rq.limits.max_dynamic_pressure_pa, next.max_dynamic_pressure_pa) ||
        spent(rq.limits.max_q_alpha_pa_rad, next.max_q_alpha_pa_rad) ||
        spent(rq.limits.max_angle_of_attack_deg, next.max_angle_of_attack_deg) ||
        spent(rq.limits.max_pitch_rate_dps, next.max_pitch_rate_dps)) {
      rep.backoff.stopped_by = "a bound tightened to zero";
      return;
    }
    before = rep;
    imposed.limits = next;
    ++rep.backoff.solves;
    rep.backoff.imposed.push_back(next);
    rep.mesh.reset();
    warm = warm_guess(rep.result, rep.burn_stage.size());
    m = solved;
  }
}

OptimiserModels models_for(const Mission& mission, const OptimizeRequest& rq) {
  if (rq.models) return *rq.models;
  if (rq.fits_dir.empty())
    throw InputError(mission.source, "fits", "no smooth models given and no fits directory to find them in");
  return load_optimiser_models(mission, rq.fits_dir);
}

}  // namespace

void OptimizeRequest::validate(const Mission& mission) const {
  const char* f = "optimize request";
  if (injection && !orbit.empty()) throw InputError(f, "target", "give an injection state or orbit elements, not both");
  if (!injection && orbit.empty()) throw InputError(f, "target", "no target: give an injection state or orbit elements");
  if (injection) injection->validate(mission.earth);
  if (!orbit.empty()) orbit.validate_for_site(mission.earth, mission.site.latitude_deg, program.allow_yaw);
  program.validate(mission);
  limits.validate();
  solver.validate();
  sim.validate(mission.source);
  tolerances.validate();
  if (!(std::isfinite(steering_regularisation) && steering_regularisation >= 0.0))
    throw InputError(f, "steering_regularisation", "must be finite and not negative");
  if (max_solves < 1) throw InputError(f, "max_solves", "at least one solve");
  if (max_backoff_solves < 0 || max_backoff_solves > 10)
    throw InputError(f, "max_backoff_solves", "must lie in [0, 10]");
  if (!(payload_tolerance_kg > 0.0)) throw InputError(f, "payload_tolerance_kg", "must be positive");
  if (!(guess_sample_step_s > 0.0)) throw InputError(f, "guess_sample_step_s", "must be positive");
  GuessSettings g;
  g.pitch = guess_pitch;
  g.validate();
  mesh.validate();
}

void MeshRefinement::validate() const {
  const char* f = "mesh refinement";
  if (!(std::isfinite(tolerance) && tolerance >= 0.0)) throw InputError(f, "tolerance", "must be finite and not negative");
  if (tolerance > 0.0 && tolerance < 1e-13)
    throw InputError(f, "tolerance", "below 1e-13 the segment errors are rounding errors of the state");
  if (max_passes < 0 || max_passes > 50) throw InputError(f, "max_passes", "must lie in [0, 50]");
  if (max_segments_per_phase < 2) throw InputError(f, "max_segments_per_phase", "at least 2");
  if (!(error.max_step_s > 0.0) || error.min_steps < 1)
    throw InputError(f, "error", "the Runge-Kutta step must be positive, at least one step per segment");
}

OptimizeSetup prepare(const Mission& mission, const OptimizeRequest& request) {
  request.validate(mission);
  OptimizeSetup s;
  s.models = models_for(mission, request);
  s.start = simulated_start(mission, request);
  s.burns = program_burns(mission, program_options(request), s.start.start.time_s, s.start.start.event_jettisons);
  return s;
}

OptimizeReport optimize(const Mission& mission, const OptimizeRequest& request) {
  const auto wall0 = Clock::now();
  request.validate(mission);
  const OptimiserModels models = models_for(mission, request);
  OptimizeReport rep;
  rep.atmosphere_model = models.atmosphere_file;
  rep.cd_model = models.cd_file;
  std::visit([&](const auto& atm) { run(mission, atm, models, request, rep); }, models.atmosphere);
  if (rep.status.empty())
    rep.status = rep.verification ? verified_status(rep.result, *rep.verification) : to_string(rep.result.status);
  if (rep.status == "solved" && rep.mesh && !rep.mesh->tolerance_met) rep.status = "mesh_tolerance_unmet";
  if (rep.status == "solved" && rep.path_check && !rep.path_check->passed()) rep.status = "path_limit_exceeded";
  if (rep.resimulated)
    rep.warnings = path_warnings(rep.resimulated->path, "CVODE re-flight");
  else if (rep.converged())
    rep.warnings = path_warnings(rep.solution.path, "collocation");
  rep.total_wall_s = seconds_since(wall0);
  return rep;
}

}  // namespace ascendo::opt
