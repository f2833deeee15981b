// `ascendo optimize`: the paper's minimum-steering ascent by direct collocation,
// started from the simulated gravity turn and re-flown with the CVODE simulator.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/io/trajectory_csv.hpp"
#include "ascendo/opt/from_simulation.hpp"
#include "ascendo/opt/orbit_target.hpp"
#include "ascendo/opt/verify.hpp"
#include "cli_input.hpp"
#include "commands.hpp"
#include "report.hpp"

namespace ascendo::cli {
namespace {

// Collocation segments per burn accepted: the NLP and its Hessian grow with them,
// and 20 already reproduce the paper's injection (docs/reproduction.md).
constexpr int kMaxSegments = 400;

struct OptimizeArgs {
  std::string case_path;
  int segments = 20;
  std::string hessian = "exact";
  bool json = false;
  std::string csv_dir;
  std::string fits_dir = "data/fits";
  int max_iterations = 500;
  std::string export_guess;
  std::vector<std::string> targets;  // --target KEY=VALUE orbit elements
  std::string maximize;              // --maximize payload | final-mass
  bool allow_yaw = false;
  double coast_max_s = 0.0;          // --coast-max: free coast before the last stage
  double max_q_kpa = 0.0, max_q_alpha_kpa_deg = 0.0, max_aoa_deg = 0.0;  // path limits (0: none)
  double cutoff_min_s = 0.0;         // --cutoff-min: the last stage may cut off early
  std::vector<std::string> cutoffs;  // --cutoff STAGE=MIN_S: that stage may cut off early
  std::vector<std::string> reflight_tols;  // --reflight-tol KEY=VALUE
};

// The KEY=VALUE items of a repeatable option (`option`, e.g. "--target"), in order:
// each split at its first '=', no key given twice, each value a strict decimal number
// (InputError naming "OPTION KEY").
std::vector<std::pair<std::string, double>> key_values(const std::vector<std::string>& items,
                                                       const std::string& option) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError("command line", option, "expected KEY=VALUE, got '" + item + "'");
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    const std::string named = option + " " + key;
    const double value = number_value(text, named);
    for (const auto& kv : out)
      if (kv.first == key) throw InputError("command line", named, "given twice");
    out.emplace_back(key, value);
  }
  return out;
}

// --reflight-tol KEY=VALUE options over the default tolerances; a key given twice is
// refused.
opt::ReflightTolerances parse_reflight_tolerances(const std::vector<std::string>& items) {
  opt::ReflightTolerances tol;
  for (const auto& [key, value] : key_values(items, "--reflight-tol")) {
    try {
      tol.set(key, value);
    } catch (const InputError& e) {
      throw InputError("command line", "--reflight-tol " + key, e.problem());
    }
  }
  return tol;
}

nlohmann::json verification_json(const opt::ReflightCheck& check) {
  nlohmann::json checks = nlohmann::json::array();
  for (const opt::ReflightCheckItem& c : check.checks)
    checks.push_back({{"name", c.name}, {"target", c.target}, {"reflown", c.reflown},
                      {"difference", c.difference}, {"tolerance", c.tolerance}, {"passed", c.passed}});
  return {{"what", "CVODE re-flight with the mission's own models against the target"},
          {"passed", check.passed()}, {"checks", checks}};
}

void print_verification(const opt::ReflightCheck& check) {
  std::printf("\n  verification (CVODE re-flight against the target): %s\n",
              check.passed() ? "passed" : "FAILED");
  std::printf("  %-26s %16s %16s %12s %10s\n", "check", "target", "re-flown", "difference", "tolerance");
  for (const opt::ReflightCheckItem& c : check.checks)
    std::printf("  %-26s %16.6f %16.6f %12.6f %10.4g  %s\n", c.name.c_str(), c.target, c.reflown,
                c.difference, c.tolerance, c.passed ? "ok" : "MISMATCH");
}

// A solved problem whose re-flight misses the target is not an answer: exit 4.
void require_verified(const opt::ReflightCheck& check) {
  if (!check.passed())
    throw VerificationError("the CVODE re-flight misses the target (status reflight_mismatch): " +
                            check.failures());
}

// Per-stage minimum burns from --cutoff STAGE=MIN_S options (stages 1-based): STAGE
// in digits, MIN_S a plain decimal number below that stage's burn time.
std::vector<double> parse_cutoffs(const std::vector<std::string>& items, const Vehicle& vehicle) {
  const std::size_t stages = vehicle.stages.size();
  std::vector<double> mins;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    const std::string ks = eq == std::string::npos ? "" : item.substr(0, eq);
    const std::string vs = eq == std::string::npos ? "" : item.substr(eq + 1);
    const bool digits = !ks.empty() && ks.find_first_not_of("0123456789") == std::string::npos;
    double value = 0.0;
    if (!digits || !parse_decimal(vs, value))
      throw InputError("command line", "--cutoff", "expected STAGE=MIN_S (numbers), got '" + item + "'");
    const unsigned long stage = ks.size() > 3 ? 0 : std::stoul(ks);
    if (stage < 1 || stage > stages)
      throw InputError("command line", "--cutoff", "no stage " + ks + " (the vehicle has " +
                                                      std::to_string(stages) + ")");
    const std::string key = "--cutoff " + std::to_string(stage);
    const double burn = vehicle.stages[stage - 1].burn_time_s;
    if (!(std::isfinite(value) && value > 0.0 && value < burn))
      throw InputError("command line", key, "the minimum burn must lie in (0, " + std::to_string(burn) +
                                                " s), the stage's burn time");
    mins.resize(stages, 0.0);
    if (mins[stage - 1] > 0.0) throw InputError("command line", key, "given twice");
    mins[stage - 1] = value;
  }
  return mins;
}

// Orbit elements from --target KEY=VALUE options (altitudes in km, angles in deg).
opt::OrbitTarget parse_targets(const std::vector<std::string>& items) {
  opt::OrbitTarget t;
  for (const auto& [key, value] : key_values(items, "--target")) {
    if (key == "circular_km") t.circular_altitude_m = value * 1e3;
    else if (key == "a_km") t.semi_major_axis_m = value * 1e3;
    else if (key == "e") t.eccentricity = value;
    else if (key == "perigee_km") t.perigee_altitude_m = value * 1e3;
    else if (key == "apogee_km") t.apogee_altitude_m = value * 1e3;
    else if (key == "inclination_deg") t.inclination_deg = value;
    else if (key == "raan_deg") t.raan_deg = value;
    else if (key == "arg_perigee_deg") t.arg_perigee_deg = value;
    else
      throw InputError("command line", "--target",
                       "unknown element '" + key +
                           "' (circular_km, a_km, e, perigee_km, apogee_km, inclination_deg, "
                           "raan_deg, arg_perigee_deg)");
  }
  return t;
}

// OrbitTarget::validate_for_site with its errors named by the --target keys
// ("apogee_altitude and eccentricity" -> "--target apogee_km and e"), and a note on
// stderr when the inclination needs a dog-leg.
void validate_target(const opt::OrbitTarget& t, const Mission& m, bool allow_yaw) {
  try {
    t.validate_for_site(m.earth, m.site.latitude_deg, allow_yaw);
  } catch (const InputError& e) {
    static const std::pair<const char*, const char*> names[] = {
        {"circular_altitude", "circular_km"}, {"semi_major_axis", "a_km"},   {"eccentricity", "e"},
        {"perigee_altitude", "perigee_km"},   {"apogee_altitude", "apogee_km"}, {"inclination", "inclination_deg"},
        {"raan", "raan_deg"},                 {"arg_perigee", "arg_perigee_deg"}};
    std::string key = e.key();
    for (const auto& [from, to] : names) {
      const std::size_t at = key.find(from);
      if (at != std::string::npos) key.replace(at, std::string(from).size(), to);
    }
    throw InputError("command line", "--target " + key, e.problem());
  }
  if (t.needs_dog_leg(m.site.latitude_deg))
    std::fprintf(stderr,
                 "ascendo optimize: note: inclination %.4g deg lies outside what a direct ascent from latitude "
                 "%.4g deg reaches; the ascent must yaw to turn the plane (a dog-leg), at a cost in payload\n",
                 *t.inclination_deg, m.site.latitude_deg);
}

nlohmann::json target_json(const opt::OrbitTarget& t) {
  nlohmann::json j = nlohmann::json::object();
  if (t.circular_altitude_m) j["circular_altitude_km"] = *t.circular_altitude_m / 1e3;
  if (t.semi_major_axis_m) j["a_km"] = *t.semi_major_axis_m / 1e3;
  if (t.eccentricity) j["e"] = *t.eccentricity;
  if (t.perigee_altitude_m) j["perigee_alt_km"] = *t.perigee_altitude_m / 1e3;
  if (t.apogee_altitude_m) j["apogee_alt_km"] = *t.apogee_altitude_m / 1e3;
  if (t.inclination_deg) j["inclination_deg"] = *t.inclination_deg;
  if (t.raan_deg) j["raan_deg"] = *t.raan_deg;
  if (t.arg_perigee_deg) j["arg_perigee_deg"] = *t.arg_perigee_deg;
  return j;
}

opt::HessianMode hessian_from_string(const std::string& s) {
  if (s == "exact") return opt::HessianMode::kExact;
  if (s == "lbfgs") return opt::HessianMode::kLimitedMemory;
  throw InputError("command line", "--hessian", "expected exact or lbfgs, got '" + s + "'");
}

// The largest angle between the thrust and the Earth-relative velocity over the
// collocation points.
double max_steering_angle_deg(const EarthModel& earth, const opt::SolveResult& r) {
  double m = 0.0;
  for (const auto& ph : r.phases)
    for (std::size_t j = 0; j < ph.time_s.size(); ++j)
      m = std::max(m, opt::steering_angles(earth, Vec7<double>(ph.state[j].head<7>()),
                                           Vec3<double>(ph.control[j].head<3>()))
                          .angle_of_attack_deg);
  return m;
}

std::vector<CsvFile> optimize_csv_files(const Mission& m, const opt::SolveResult& r,
                                        const opt::Resimulation& re) {
  std::ostringstream pitch, states;
  pitch << "# optimised thrust direction at the collocation points (nodes and midpoints)\n"
           "# pitch_deg: from the local vertical; yaw_deg: heading of the thrust's horizontal part"
           " from north, clockwise; angle_of_attack_deg: between the thrust and the Earth-relative"
           " velocity\n"
           "t_s,burn,pitch_deg,yaw_deg,angle_of_attack_deg\n";
  states << "# collocation state at the nodes and midpoints (ECI; speeds and angles as in"
            " `ascendo simulate`)\n"
            "t_s,burn,r_km,altitude_km,speed_mps,inertial_speed_mps,flight_angle_deg,"
            "inertial_flight_angle_deg,azimuth_deg,latitude_deg,longitude_deg,mass_kg,"
            "x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n";
  char buf[512];
  for (std::size_t k = 0; k < r.phases.size(); ++k) {
    const auto& ph = r.phases[k];
    for (std::size_t j = 0; j < ph.time_s.size(); ++j) {
      const Vec7<double> x = ph.state[j].head<7>();
      const opt::SteeringAngles a =
          opt::steering_angles(m.earth, x, Vec3<double>(ph.control[j].head<3>()));
      std::snprintf(buf, sizeof buf, "%.6f,%zu,%.9f,%.9f,%.9f\n", ph.time_s[j], k + 1, a.pitch_deg,
                    a.yaw_deg, a.angle_of_attack_deg);
      pitch << buf;
      const FlightPoint p = describe_state(m, ph.time_s[j], x);
      std::snprintf(buf, sizeof buf,
                    "%.6f,%zu,%.6f,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f,%.9f,%.6f,%.4f,%.4f,%.4f,%.6f,%.6f,%.6f\n",
                    p.t_s, k + 1, p.r_m / 1e3, p.altitude_m / 1e3, p.speed_mps, p.inertial_speed_mps,
                    p.flight_angle_deg, p.inertial_flight_angle_deg, p.azimuth_deg, p.latitude_deg,
                    p.longitude_deg, p.mass_kg, x(0), x(1), x(2), x(3), x(4), x(5));
      states << buf;
    }
  }
  std::vector<CsvFile> files{{"pitch_program.csv", pitch.str()}, {"states.csv", states.str()}};
  files.push_back({"resimulated_vehicle.csv", trajectory_csv(re.simulation.bodies.front())});
  files.push_back({"resimulated_events.csv", events_csv(re.simulation)});
  return files;
}

void print_comparison(const FlightPoint& col, const FlightPoint& sim) {
  std::printf("  %-28s %16s %16s %12s\n", "injection", "collocation", "CVODE re-flown", "difference");
  std::printf("  %-28s %16.4f %16.4f %12.4f\n", "radius [km]", col.r_m / 1e3, sim.r_m / 1e3,
              (sim.r_m - col.r_m) / 1e3);
  std::printf("  %-28s %16.4f %16.4f %12.4f\n", "inertial speed [m/s]", col.inertial_speed_mps,
              sim.inertial_speed_mps, sim.inertial_speed_mps - col.inertial_speed_mps);
  std::printf("  %-28s %16.5f %16.5f %12.5f\n", "inertial flight angle [deg]",
              col.inertial_flight_angle_deg, sim.inertial_flight_angle_deg,
              sim.inertial_flight_angle_deg - col.inertial_flight_angle_deg);
  std::printf("  %-28s %16.4f %16.4f %12.4f\n", "relative speed [m/s]", col.speed_mps, sim.speed_mps,
              sim.speed_mps - col.speed_mps);
  std::printf("  %-28s %16.4f %16.4f %12.4f\n", "mass [kg]", col.mass_kg, sim.mass_kg,
              sim.mass_kg - col.mass_kg);
}

// The problem definition and the initial guess as JSON, for an independent
// implementation of the same transcription (bench/peers/casadi_ascent.py): the spec
// in SI units and, per burn, the simulated samples that set_phase_guess
// interpolates onto the mesh.
void write_problem_json(const std::string& path, const opt::AscentSetup& setup,
                        const opt::OptimiserModels& models, const opt::SolverOptions& so) {
  const opt::AscentSpec& s = setup.spec;
  nlohmann::json j;
  j["format"] = "ascendo-ascent-problem/1";
  j["earth"] = {{"radius_m", s.earth.radius_m}, {"mu_m3ps2", s.earth.mu_m3ps2},
                {"j2", s.earth.j2}, {"omega_radps", s.earth.omega_radps}};
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& st : s.stages)
    stages.push_back({{"propellant_kg", st.propellant_kg}, {"structure_kg", st.structure_kg},
                      {"burn_time_s", st.burn_time_s},
                      {"exhaust_velocity_mps", st.exhaust_velocity_mps}});
  j["stages"] = stages;
  j["payload_kg"] = s.payload_kg;
  j["launch_azimuth_deg"] = s.launch_azimuth_deg;
  j["reference_area_m2"] = s.reference_area_m2;
  j["start_time_s"] = s.start_time_s;
  j["start_state"] = std::vector<double>(s.start_state.data(), s.start_state.data() + 7);
  j["target"] = {{"radius_m", s.target.radius_m}, {"speed_mps", s.target.speed_mps},
                 {"flight_angle_deg", s.target.flight_angle_deg},
                 {"frame", s.target.frame == opt::VelocityFrameKind::kInertial ? "inertial"
                                                                               : "earth_relative"}};
  std::vector<int> segs;
  for (std::size_t k = 0; k < s.stages.size(); ++k) segs.push_back(s.segments_of(k));
  j["segments"] = segs;
  j["models"] = {{"atmosphere", models.atmosphere_file}, {"cd", models.cd_file}};
  j["solver"] = {{"tol", so.tolerance}, {"constr_viol_tol", so.constraint_tolerance},
                 {"max_iter", so.max_iterations}, {"linear_solver", so.linear_solver},
                 {"mu_strategy", so.adaptive_barrier ? "adaptive" : "monotone"},
                 {"hessian", so.hessian == opt::HessianMode::kExact ? "exact" : "lbfgs"},
                 {"limited_memory_max_history", so.lbfgs_memory}};
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& pg : setup.guess.phases) {
    nlohmann::json st = nlohmann::json::array(), u = nlohmann::json::array();
    for (const auto& x : pg.state) st.push_back(std::vector<double>(x.data(), x.data() + x.size()));
    for (const auto& c : pg.control) u.push_back(std::vector<double>(c.data(), c.data() + c.size()));
    phases.push_back({{"time_s", pg.time_s}, {"state", st}, {"control", u}});
  }
  j["guess"] = phases;
  // nlohmann_json writes doubles round-trip exact; every write is checked.
  write_user_file(path, j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n",
                  "problem file (--export-guess)");
}

// The keys every optimize JSON starts with: the case, its models and how the solve ended.
nlohmann::json solve_json(const std::string& case_name, const opt::OptimiserModels& models,
                          const opt::SolveResult& r) {
  return {{"case", case_name},
          {"models", {{"atmosphere", models.atmosphere_file}, {"cd", models.cd_file}}},
          {"status", opt::to_string(r.status)},
          {"ipopt_status", r.ipopt_status},
          {"solver", r.solver},
          {"iterations", r.iterations},
          {"objective", r.objective},
          {"max_constraint_violation", r.max_constraint_violation}};
}

// --target / --maximize: the orbit-targeting solve (opt/orbit_target.hpp), with the
// payload's effect on the start state iterated and the answer re-flown with CVODE.
void run_orbit_targeting(const OptimizeArgs& a, const CaseFile& c, const opt::OptimiserModels& models,
                         const opt::SolverOptions& so, const opt::ReflightTolerances& tol) {
  opt::OrbitGoal goal;
  goal.target = parse_targets(a.targets);
  if (!goal.target.empty()) validate_target(goal.target, c.mission, a.allow_yaw);
  if (a.maximize.empty()) goal.objective = opt::AscentObjective::kMinimumSteering;
  else if (a.maximize == "payload") goal.objective = opt::AscentObjective::kMaximumPayload;
  else if (a.maximize == "final-mass") goal.objective = opt::AscentObjective::kMaximumFinalMass;
  else throw InputError("command line", "--maximize", "expected payload or final-mass, got '" + a.maximize + "'");
  goal.limits.max_dynamic_pressure_pa = a.max_q_kpa * 1e3;
  goal.limits.max_q_alpha_pa_rad = a.max_q_alpha_kpa_deg * 1e3 * kRadPerDeg;
  goal.limits.max_angle_of_attack_deg = a.max_aoa_deg;
  goal.limits.validate();
  goal.last_burn_min_s = a.cutoff_min_s;
  goal.stage_burn_min_s = parse_cutoffs(a.cutoffs, c.mission.vehicle);
  if (goal.last_burn_min_s > 0.0 && !goal.stage_burn_min_s.empty() && goal.stage_burn_min_s.back() > 0.0)
    throw InputError("command line", "--cutoff", "the last stage's cut-off is given twice (--cutoff-min too)");
  if (!(a.coast_max_s >= 0.0 && a.coast_max_s <= 1e6))
    throw InputError("command line", "--coast-max", "must lie in [0, 1e6] s");
  if (a.coast_max_s > 0.0) {
    if (c.mission.vehicle.stages.size() < 2)
      throw InputError("command line", "--coast-max", "needs at least two stages");
    goal.coast_max_s.assign(c.mission.vehicle.stages.size(), 0.0);
    goal.coast_max_s.back() = a.coast_max_s;
  }
  const auto wall0 = std::chrono::steady_clock::now();
  const opt::OrbitAscentRun run =
      opt::solve_orbit_from_simulation(c.mission, c.sim, models, goal, a.segments, so, a.allow_yaw);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const opt::SolveResult& r = run.solution.result;
  nlohmann::json j = solve_json(c.mission.name, models, r);
  j["objective_kind"] = opt::to_string(goal.objective);
  j["solves"] = run.solves;
  j["solve_time_s"] = run.solve_wall_s;
  j["total_wall_s"] = wall_s;
  j["segments_per_burn"] = a.segments;
  j["allow_yaw"] = a.allow_yaw;
  j["payload_kg"] = run.solution.payload_kg;
  j["final_mass_kg"] = run.solution.final_mass_kg;
  j["coast_before_stage_s"] = run.solution.coast_s;
  // The burn phases of the staging sequence (one per stage without boosters).
  nlohmann::json burn_phases = nlohmann::json::array();
  std::size_t burn = 0;
  for (const opt::PhaseTrajectory& ph : r.phases) {
    if (ph.is_coast()) continue;
    burn_phases.push_back({{"stage", run.setup.spec.stage_of_burn(burn++)}, {"t_begin_s", ph.start_time_s()},
                           {"t_end_s", ph.end_time_s()}, {"mass_begin_kg", ph.state.front()(6)},
                           {"mass_end_kg", ph.state.back()(6)}});
  }
  j["burn_phases"] = burn_phases;
  j["last_burn_s"] = run.solution.last_burn_s;
  j["stage_burn_s"] = run.solution.stage_burn_s;
  j["path"] = {{"max_q_kpa", run.solution.path.max_dynamic_pressure_pa / 1e3},
               {"max_q_alpha_kpa_deg", run.solution.path.max_q_alpha_pa_rad / 1e3 * kDegPerRad},
               {"max_angle_of_attack_deg", run.solution.path.max_angle_of_attack_deg}};
  j["target"] = target_json(goal.target);
  if (goal.target.empty()) {
    const opt::AscentTarget tg;
    j["target"] = {{"r_km", tg.radius_m / 1e3}, {"inertial_speed_mps", tg.speed_mps},
                   {"inertial_flight_angle_deg", tg.flight_angle_deg}};
  }
  j["achieved"] = orbit_json(c.mission.earth, run.solution.achieved);
  if (!r.solved()) {
    if (a.json) std::cout << json_text(j) << "\n";
    else std::printf("ascendo optimize: %s\n  status: %s\n", c.mission.name.c_str(), r.brief_report().c_str());
    throw SolveError("the orbit-targeting problem was not solved: " + std::string(opt::to_string(r.status)) +
                     " (" + r.ipopt_status + ")");
  }
  const opt::Resimulation& re = *run.resimulated;
  const opt::ReflightCheck check = opt::verify_reflight(goal, run, tol);
  j["status"] = opt::verified_status(r, check);
  j["verification"] = verification_json(check);
  const FlightPoint col = opt::collocation_injection(run.mission, r);
  opt::SolveResult burns = r;  // the steered phases (a coast has no control)
  burns.phases.erase(std::remove_if(burns.phases.begin(), burns.phases.end(),
                                    [](const opt::PhaseTrajectory& ph) { return ph.is_coast(); }),
                     burns.phases.end());
  // Files only for a verified answer: a failed re-flight must not replace an earlier output.
  if (!a.csv_dir.empty() && check.passed()) write_files_atomically(a.csv_dir, optimize_csv_files(run.mission, burns, re));
  if (a.json) {
    j["max_steering_angle_deg"] = max_steering_angle_deg(c.mission.earth, burns);
    j["injection"] = injection_json(col);
    j["resimulated"] = {{"injection", injection_json(re.injection)},
                        {"orbit", orbit_json(c.mission.earth, re.orbit)}};
    std::cout << json_text(j) << "\n";
    require_verified(check);
    return;
  }
  const auto& el = run.solution.achieved;
  const double Re = c.mission.earth.radius_m;
  std::printf("ascendo optimize: %s, %s, target %s\n", c.mission.name.c_str(), opt::to_string(goal.objective),
              j["target"].dump().c_str());
  std::printf("  status: %s (%s), %d iterations in the last of %d solves, %.3f s Ipopt wall\n",
              opt::verified_status(r, check), r.ipopt_status.c_str(), r.iterations, run.solves, run.solve_wall_s);
  std::printf("  payload: %.3f kg, final mass: %.3f kg, last burn %.3f s\n", run.solution.payload_kg,
              run.solution.final_mass_kg, run.solution.last_burn_s);
  for (std::size_t k = 0; k + 1 < goal.stage_burn_min_s.size(); ++k)
    if (goal.stage_burn_min_s[k] > 0.0)
      std::printf("  stage %zu burns %.3f s of %.3f s\n", k + 1, run.solution.stage_burn_s.at(k),
                  c.mission.vehicle.stages[k].burn_time_s);
  for (std::size_t k = 0; k < run.solution.coast_s.size(); ++k)
    if (run.solution.coast_s[k] > 0.0) std::printf("  coast before stage %zu: %.3f s\n", k + 1, run.solution.coast_s[k]);
  std::printf("  max q: %.3f kPa, max q-alpha: %.3f kPa deg, max angle of attack: %.3f deg\n",
              run.solution.path.max_dynamic_pressure_pa / 1e3, run.solution.path.max_q_alpha_pa_rad / 1e3 * kDegPerRad,
              run.solution.path.max_angle_of_attack_deg);
  std::printf("  %-26s %14s %14s\n", "orbit", "collocation", "CVODE re-flown");
  std::printf("  %-26s %14.4f %14.4f\n", "perigee altitude [km]", (el.perigee_radius_m() - Re) / 1e3,
              (re.orbit.perigee_radius_m() - Re) / 1e3);
  std::printf("  %-26s %14.4f %14.4f\n", "apogee altitude [km]", (el.apogee_radius_m() - Re) / 1e3,
              (re.orbit.apogee_radius_m() - Re) / 1e3);
  std::printf("  %-26s %14.3e %14.3e\n", "eccentricity", el.e, re.orbit.e);
  std::printf("  %-26s %14.5f %14.5f\n", "inclination [deg]", rad_to_deg(el.i_rad), rad_to_deg(re.orbit.i_rad));
  std::printf("  %-26s %14.5f %14.5f\n", "RAAN [deg]", rad_to_deg(el.raan_rad), rad_to_deg(re.orbit.raan_rad));
  std::printf("  %-26s %14.4f %14.4f\n", "argument of perigee [deg]", rad_to_deg(el.arg_perigee_rad),
              rad_to_deg(re.orbit.arg_perigee_rad));
  print_comparison(col, re.injection);
  print_verification(check);
  require_verified(check);
}

}  // namespace

void add_optimize_command(CLI::App& app) {
  auto a = std::make_shared<OptimizeArgs>();
  auto* cmd = app.add_subcommand(
      "optimize", "Minimum-steering ascent to the paper's injection state (direct collocation)");
  cmd->add_option("case", a->case_path, "Case file (TOML); default: the embedded paper case");
  cmd->add_option("--segments", a->segments,
                  "Collocation segments per burn (default 20, at least 2, at most " + std::to_string(kMaxSegments) + ")")
      ->check(integer_in(-1000000000, 1000000000));
  cmd->add_option("--hessian", a->hessian, "exact | lbfgs (default exact)");
  cmd->add_flag("--json", a->json, "Print one JSON document on stdout");
  cmd->add_option("--csv", a->csv_dir,
                  "Write the pitch program, the state history and the re-flown trajectory here");
  cmd->add_option("--fits", a->fits_dir,
                  "Directory of the smooth model fits (default data/fits, as `ascendo fit` writes)");
  cmd->add_option("--max-iterations", a->max_iterations, "Ipopt iteration limit (default 500, at most 100000)")
      ->check(integer_in(0, 100000));
  cmd->add_option("--export-guess", a->export_guess,
                  "Write the problem definition and the initial guess as JSON to this file and"
                  " stop (no solve)");
  cmd->add_option("--target", a->targets,
                  "Orbit element at the end of the last burn, KEY=VALUE, repeatable: circular_km, a_km, e, "
                  "perigee_km, apogee_km, inclination_deg, raan_deg, arg_perigee_deg (replaces the paper's "
                  "injection state)");
  cmd->add_option("--maximize", a->maximize, "payload | final-mass (default: minimum steering)");
  cmd->add_flag("--allow-yaw", a->allow_yaw, "Let the thrust leave the vertical plane (for plane targets)");
  cmd->add_option("--coast-max", a->coast_max_s,
                  "Allow a coast of free duration up to this many seconds before the last stage ignites")
      ->check(decimal_number());
  cmd->add_option("--max-q-kpa", a->max_q_kpa, "Dynamic pressure limit in every burn [kPa]")
      ->check(decimal_number());
  cmd->add_option("--max-q-alpha", a->max_q_alpha_kpa_deg, "q-alpha limit in every burn [kPa deg]")
      ->check(decimal_number());
  cmd->add_option("--max-aoa-deg", a->max_aoa_deg, "Angle-of-attack bound in every burn of stage 1, boosters included [deg]")
      ->check(decimal_number());
  cmd->add_option("--cutoff-min", a->cutoff_min_s,
                  "Let the last stage cut off early (liquid), after at least this many seconds of burn")
      ->check(decimal_number());
  cmd->add_option("--cutoff", a->cutoffs,
                  "STAGE=MIN_S, repeatable: let that stage (1-based) cut off early (liquid) after at least "
                  "MIN_S seconds of burn; its unburnt propellant separates with it");
  {
    const opt::ReflightTolerances d;
    char defaults[160];
    std::snprintf(defaults, sizeof defaults, "; defaults %g km, %g m/s, %g deg, %g km, %g, %g deg, %g deg",
                  d.radius_m / 1e3, d.speed_mps, d.flight_angle_deg, d.altitude_m / 1e3, d.eccentricity,
                  d.angle_deg, d.arg_perigee_deg);
    cmd->add_option("--reflight-tol", a->reflight_tols,
                    std::string("KEY=VALUE, repeatable: how far the CVODE re-flight may land from the target before "
                                "the answer counts as wrong (status reflight_mismatch, exit 4); keys ") +
                        opt::kReflightToleranceKeys + defaults + " (docs/optimizer.md)");
  }
  cmd->callback([a] {
    if (a->segments < 2)
      throw InputError("command line", "--segments", "must be at least 2, got " + std::to_string(a->segments));
    if (a->segments > kMaxSegments)
      throw InputError("command line", "--segments", "must be at most " + std::to_string(kMaxSegments) + " (the NLP grows"
                       " with the segments; 20 reproduce the paper), got " + std::to_string(a->segments));
    opt::SolverOptions so;
    so.hessian = hessian_from_string(a->hessian);
    if (a->max_iterations < 0)
      throw InputError("command line", "--max-iterations", "must not be negative");
    so.max_iterations = a->max_iterations;
    const opt::ReflightTolerances tol = parse_reflight_tolerances(a->reflight_tols);
    const CaseFile c = load_case_or_default(a->case_path);
    const opt::OptimiserModels models = opt::load_optimiser_models(c.mission, a->fits_dir);
    if (!a->targets.empty() || !a->maximize.empty() || a->allow_yaw || a->coast_max_s != 0.0 ||
        a->max_q_kpa != 0.0 || a->max_q_alpha_kpa_deg != 0.0 || a->max_aoa_deg != 0.0 ||
        a->cutoff_min_s != 0.0 || !a->cutoffs.empty()) {
      run_orbit_targeting(*a, c, models, so, tol);
      return;
    }
    const opt::AscentSetup setup =
        opt::ascent_setup_from_simulation(c.mission, c.sim, opt::AscentTarget{}, a->segments);
    if (!a->export_guess.empty()) {
      write_problem_json(a->export_guess, setup, models, so);
      return;
    }
    // Building the NLP (sparsity included) and solving it, in process CPU and wall time.
    const std::clock_t cpu0 = std::clock();
    const auto wall0 = std::chrono::steady_clock::now();
    const opt::AscentSolution sol = opt::solve_ascent_smooth(setup.spec, models, setup.guess, so);
    const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const opt::SolveResult& r = sol.result;

    nlohmann::json j = solve_json(c.mission.name, models, r);
    j["solve_time_s"] = r.wall_time_s;  // Ipopt's solve, wall time
    j["build_and_solve_wall_s"] = wall_s;
    j["build_and_solve_cpu_s"] = cpu_s;
    j["segments_per_burn"] = a->segments;
    j["hessian"] = a->hessian;
    j["payload_kg"] = setup.spec.payload_kg;
    if (!r.phases.empty()) j["final_mass_kg"] = r.phases.back().state.back()(6);
    const auto& tg = setup.spec.target;
    j["target"] = {{"r_km", tg.radius_m / 1e3},
                   {"inertial_speed_mps", tg.speed_mps},
                   {"inertial_flight_angle_deg", tg.flight_angle_deg}};
    if (!r.solved()) {
      if (a->json) {
        std::cout << json_text(j) << "\n";
      } else {
        std::printf("ascendo optimize: %s\n  status: %s\n", c.mission.name.c_str(), r.brief_report().c_str());
      }
      throw SolveError("the collocation problem was not solved: " + std::string(opt::to_string(r.status)) +
                       " (" + r.ipopt_status + ")");
    }
    const FlightPoint col = opt::collocation_injection(c.mission, r);
    const opt::Resimulation re = opt::resimulate(c.mission, c.sim, r);
    const opt::ReflightCheck check = opt::verify_reflight(tg, re.injection, tol);
    j["status"] = opt::verified_status(r, check);
    j["verification"] = verification_json(check);
    const double max_eps = max_steering_angle_deg(c.mission.earth, r);
    // Files only for a verified answer: a failed re-flight must not replace an earlier output.
    if (!a->csv_dir.empty() && check.passed()) write_files_atomically(a->csv_dir, optimize_csv_files(c.mission, r, re));
    if (a->json) {
      j["max_steering_angle_deg"] = max_eps;
      j["injection"] = injection_json(col);
      j["orbit"] = orbit_json(c.mission.earth, opt::final_elements(c.mission.earth, r));
      j["resimulated"] = {{"injection", injection_json(re.injection)},
                          {"orbit", orbit_json(c.mission.earth, re.orbit)}};
      std::cout << json_text(j) << "\n";
      require_verified(check);
      return;
    }
    std::printf("ascendo optimize: %s\n", c.mission.name.c_str());
    std::printf("  models: %s, %s\n", models.atmosphere_file.c_str(), models.cd_file.c_str());
    std::printf("  %d segments per burn, %s Hessian, start at t = %.3f s (end of the pitch kick)\n",
                a->segments, a->hessian.c_str(), setup.spec.start_time_s);
    std::printf("  status: %s (%s)\n  iterations: %d\n  objective: %.6e rad^2 s\n"
                "  max constraint violation: %.3e\n  solve time: %.3f s (build and solve: %.3f s wall, %.3f s CPU)\n"
                "  max steering angle: %.4f deg\n\n",
                opt::verified_status(r, check), r.ipopt_status.c_str(), r.iterations, r.objective,
                r.max_constraint_violation, r.wall_time_s, wall_s, cpu_s, max_eps);
    print_comparison(col, re.injection);
    std::printf("\n  target: r = %.4f km, inertial V = %.4f m/s, inertial flight angle = %.4f deg\n",
                tg.radius_m / 1e3, tg.speed_mps, tg.flight_angle_deg);
    if (!a->csv_dir.empty()) std::printf("  pitch program and trajectories written to %s/\n", a->csv_dir.c_str());
    print_verification(check);
    require_verified(check);
  });
}

}  // namespace ascendo::cli
