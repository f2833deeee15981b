// Orbit targets, mass objectives and the simulator-fed orbit-targeting solve
// (opt/orbit_target.hpp).
#include "ascendo/opt/orbit_target.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ascendo::opt {
namespace {

// Cost per kilogram of the mass objectives: a few hundred kilograms of payload make
// an objective of order one in the solver's units (the builder's objective scale is
// Tu × 1e-3).
constexpr double kMassCostPerKg = 1e-2;

// K rows of the target as one function constraint on the final state. K is the row
// count of the target, known only at run time, so the piece is instantiated for
// every K up to kMaxRows and the matching one is chosen.
template <int K>
void add_rows(AscentProblem& ap, const OrbitTargetFunctions& fn) {
  Problem& p = ap.problem;
  const PhaseLayout& last = p.phase(ap.burns.back());
  // The bounds and scales do not depend on the state; a circular equatorial state
  // gives finite values to evaluate them with.
  std::array<double, K> lo{}, hi{}, sc{};
  const double Re = fn.earth.radius_m;
  const double x[6] = {Re, 0.0, 0.0, 0.0, std::sqrt(fn.earth.mu_m3ps2 / Re), 0.0};
  double g[OrbitTargetFunctions::kMaxRows];
  fn.evaluate<double>(x, g, lo.data(), hi.data(), sc.data());
  p.add_function_constraint<6, K>(
      "orbit target", gather_inputs<6>({{last.final_state().offset, 6}}),
      [fn](const auto* in, auto* out) {
        using T = std::decay_t<decltype(in[0])>;
        T buf[OrbitTargetFunctions::kMaxRows];
        fn.evaluate<T>(in, buf);
        for (int k = 0; k < K; ++k) out[k] = buf[k];
      },
      lo, hi, sc);
}

template <int K>
void add_rows_dispatch(AscentProblem& ap, const OrbitTargetFunctions& fn, int n) {
  if constexpr (K > OrbitTargetFunctions::kMaxRows) {
    ASCENDO_CHECK(false, "orbit target: too many rows");
  } else {
    if (n == K) return add_rows<K>(ap, fn);
    add_rows_dispatch<K + 1>(ap, fn, n);
  }
}

PhaseGuess guess_from(const PhaseTrajectory& ph) { return {ph.time_s, ph.state, ph.control}; }

}  // namespace

const char* to_string(AscentObjective o) {
  switch (o) {
    case AscentObjective::kMinimumSteering: return "minimum-steering";
    case AscentObjective::kMaximumPayload: return "maximum-payload";
    case AscentObjective::kMaximumFinalMass: return "maximum-final-mass";
  }
  return "unknown";
}

void add_orbit_target(AscentProblem& ap, const OrbitTarget& target) {
  target.validate(ap.spec.earth);
  if (!ap.spec.allow_yaw && (target.inclination_deg || target.raan_deg))
    throw InputError("orbit target", target.inclination_deg ? "inclination" : "raan",
                     "without yaw steering the orbit plane follows from the launch azimuth; "
                     "allow yaw to target the plane");
  const OrbitTargetFunctions fn{target, ap.spec.earth};
  add_rows_dispatch<1>(ap, fn, fn.count());
}

void add_objective(AscentProblem& ap, AscentObjective objective) {
  Problem& p = ap.problem;
  switch (objective) {
    case AscentObjective::kMinimumSteering:
      return;
    case AscentObjective::kMaximumPayload:
      if (!ap.spec.free_payload)
        throw InputError("ascent", "free_payload", "maximising the payload needs a free payload");
      p.add_function_cost<1>("payload (maximised)", {ap.payload[0]},
                             [](const auto* in) { return -kMassCostPerKg * in[0]; });
      return;
    case AscentObjective::kMaximumFinalMass: {
      const PhaseLayout& last = p.phase(ap.burns.back());
      p.add_function_cost<1>("final mass (maximised)", {last.final_state()[6]},
                             [](const auto* in) { return -kMassCostPerKg * in[0]; });
      return;
    }
  }
}

namespace {
/// A per-stage goal field spread over the spec's burns: burn k gets the value of its
/// stage where `at(k)` holds (a stage's first or last burn), 0 elsewhere.
template <class At>
std::vector<double> per_burn(const AscentSpec& spec, const std::vector<double>& per_stage,
                             const char* key, At at) {
  const std::size_t stages = static_cast<std::size_t>(spec.stage_of_burn(spec.stages.size() - 1));
  if (per_stage.size() != stages)
    throw InputError("orbit goal", key, "one value per stage (" + std::to_string(stages) + ")");
  std::vector<double> out(spec.stages.size(), 0.0);
  for (std::size_t k = 0; k < spec.stages.size(); ++k)
    if (at(k)) out[k] = per_stage[static_cast<std::size_t>(spec.stage_of_burn(k) - 1)];
  return out;
}
}  // namespace

AscentSpec orbit_spec(const AscentSpec& spec, const OrbitGoal& goal) {
  AscentSpec s = spec;
  if (!goal.target.empty()) s.injection_target = false;
  if (goal.objective == AscentObjective::kMaximumPayload) s.free_payload = true;
  // A coast precedes a stage's first burn; a cut-off ends its last.
  if (!goal.coast_max_s.empty())
    s.coast_max_s = per_burn(spec, goal.coast_max_s, "coast_max_s", [&](std::size_t k) { return spec.starts_stage(k); });
  s.last_burn_min_s = goal.last_burn_min_s;
  if (!goal.stage_burn_min_s.empty()) {
    s.burn_min_s = per_burn(spec, goal.stage_burn_min_s, "stage_burn_min_s",
                            [&](std::size_t k) { return spec.ends_stage(k); });
    for (std::size_t k = 0; k < s.burn_min_s.size(); ++k)
      if (s.burn_min_s[k] > 0.0 && !spec.starts_stage(k))
        throw InputError("orbit goal", "stage_burn_min_s[" + std::to_string(spec.stage_of_burn(k) - 1) + "]",
                         "stage " + std::to_string(spec.stage_of_burn(k)) +
                             " burns in several phases (boosters) and cannot cut off");
  }
  if (goal.objective != AscentObjective::kMinimumSteering) {
    if (!(goal.steering_regularisation >= 0.0))
      throw InputError("orbit goal", "steering_regularisation", "must not be negative");
    s.steering_cost_weight = goal.steering_regularisation;
  }
  return s;
}

OrbitalElements final_elements(const EarthModel& earth, const SolveResult& result) {
  ASCENDO_CHECK(!result.phases.empty(), "final_elements: a result without phases");
  const Eigen::VectorXd& x = result.phases.back().state.back();
  return elements_from_state(earth.mu_m3ps2, Vec3<double>(x.head<3>()), Vec3<double>(x.segment<3>(3)));
}

OrbitSolution solve_orbit_ascent_smooth(const AscentSpec& spec, const OptimiserModels& models,
                                        const AscentGuess& guess, const OrbitGoal& goal,
                                        const SolverOptions& options) {
  const AscentSpec s = orbit_spec(spec, goal);
  AscentProblem ap = build_ascent_problem(s, models.atmosphere, models.cd, guess);
  if (!goal.target.empty()) add_orbit_target(ap, goal.target);
  add_objective(ap, goal.objective);
  if (goal.limits.any()) add_path_limits(ap, models.atmosphere, goal.limits);
  OrbitSolution out;
  out.result = solve(ap.problem, options);
  out.payload_kg = out.result.z.empty() ? s.payload_kg : out.result.z[ap.payload[0]];
  out.coast_s.assign(static_cast<std::size_t>(s.stage_of_burn(s.stages.size() - 1)), 0.0);
  std::size_t c = 0;
  for (std::size_t k = 1; k < s.stages.size() && !out.result.z.empty(); ++k)
    if (s.coast_max_of(k) > 0.0)
      out.coast_s[static_cast<std::size_t>(s.stage_of_burn(k) - 1)] =
          out.result.z[ap.problem.phase(ap.coasts[c++]).duration];
  if (!out.result.phases.empty()) {
    // The burn of each stage: its phases (more than one with boosters), from its
    // ignition (lift-off for stage 1, whose first phase starts at start_time_s).
    const int last_stage = s.stage_of_burn(s.stages.size() - 1);
    out.stage_burn_s.assign(static_cast<std::size_t>(last_stage), 0.0);
    out.stage_burn_s[0] = s.start_time_s;
    std::size_t burn = 0;
    for (const PhaseTrajectory& ph : out.result.phases) {
      if (ph.is_coast()) continue;
      out.stage_burn_s[static_cast<std::size_t>(s.stage_of_burn(burn++) - 1)] += ph.end_time_s() - ph.start_time_s();
    }
    out.last_burn_s = out.stage_burn_s.back();
    out.final_mass_kg = out.result.phases.back().state.back()(6);
    out.achieved = final_elements(s.earth, out.result);
    out.path = path_extremes(s.earth, models.atmosphere, out.result);
  }
  return out;
}

OrbitAscentRun solve_orbit_from_simulation(const Mission& mission, const SimOptions& sim,
                                           const OptimiserModels& models, const OrbitGoal& goal,
                                           int segments_per_burn, const SolverOptions& options,
                                           bool allow_yaw, int max_solves,
                                           double payload_tolerance_kg) {
  if (max_solves < 1) throw InputError("orbit goal", "max_solves", "at least one solve");
  // A target the vehicle cannot reach is refused before any simulation or solve.
  if (!goal.target.empty()) goal.target.validate_for_site(mission.earth, mission.site.latitude_deg, allow_yaw);
  OrbitAscentRun run;
  run.mission = mission;
  const std::size_t n_stages = mission.vehicle.stages.size();
  if (!goal.stage_burn_min_s.empty() && goal.stage_burn_min_s.size() != n_stages)
    throw InputError("orbit goal", "stage_burn_min_s", "one value per stage (" + std::to_string(n_stages) + ")");
  const auto cuts_off = [&](std::size_t stage) {  // 0-based
    return (stage + 1 == n_stages && goal.last_burn_min_s > 0.0) ||
           (stage < goal.stage_burn_min_s.size() && goal.stage_burn_min_s[stage] > 0.0);
  };
  for (const BoosterGroup& b : mission.vehicle.boosters)
    if (b.stage >= 1 && cuts_off(static_cast<std::size_t>(b.stage - 1)))
      throw InputError(mission.source, "vehicle.boosters",
                       "an early cut-off needs a stage without boosters (stage " + std::to_string(b.stage) + ")");
  if (!goal.coast_max_s.empty()) {
    if (goal.coast_max_s.size() != mission.vehicle.stages.size())
      throw InputError("orbit goal", "coast_max_s", "one value per stage");
    run.mission.staging.coast_before_s.assign(goal.coast_max_s.size(), 0.0);
    for (std::size_t k = 1; k < goal.coast_max_s.size(); ++k)
      run.mission.staging.coast_before_s[k] = std::min(0.25 * goal.coast_max_s[k], 60.0);
  }
  const AscentGuess* warm = nullptr;
  AscentGuess previous;
  for (int k = 0; k < max_solves; ++k) {
    run.setup = ascent_setup_from_simulation(run.mission, sim, AscentTarget{}, segments_per_burn);
    run.setup.spec.allow_yaw = allow_yaw;
    run.solution = solve_orbit_ascent_smooth(run.setup.spec, models, warm ? *warm : run.setup.guess,
                                             goal, options);
    ++run.solves;
    run.solve_wall_s += run.solution.result.wall_time_s;
    if (!run.solution.result.solved()) return run;
    const double change = run.solution.payload_kg - run.mission.vehicle.payload_kg;
    run.mission.vehicle.payload_kg = run.solution.payload_kg;
    if (!goal.coast_max_s.empty()) run.mission.staging.coast_before_s = run.solution.coast_s;
    if (std::fabs(change) < payload_tolerance_kg) break;
    previous.phases.clear();
    previous.coasts.assign(run.setup.spec.stages.size(), PhaseGuess{});
    for (const PhaseTrajectory& ph : run.solution.result.phases) {
      if (ph.is_coast())  // before the next burn
        previous.coasts[previous.phases.size()] = guess_from(ph);
      else
        previous.phases.push_back(guess_from(ph));
    }
    warm = &previous;
  }
  // A stage that cut off is re-flown with the burn it made; its unburnt propellant
  // counts as structure (it separates with the stage, or stays in the final mass).
  // Only a stage burning alone can cut off (checked before the solve).
  for (std::size_t k = 0; k < n_stages && run.solution.result.solved(); ++k) {
    if (!cuts_off(k)) continue;
    Stage& st = run.mission.vehicle.stages[k];
    const double burn = run.solution.stage_burn_s.at(k);
    const double unburnt = st.mdot_kgps() * (st.burn_time_s - burn);
    st.propellant_kg -= unburnt;
    st.structure_kg += unburnt;
    st.burn_time_s = burn;
  }
  run.resimulated = resimulate(run.mission, sim, run.solution.result);
  return run;
}

}  // namespace ascendo::opt
