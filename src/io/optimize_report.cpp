// The documents of an optimisation (io/optimize_report.hpp).
#include "ascendo/io/optimize_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/dynamics/ascent.hpp"
#include "ascendo/io/simulation_json.hpp"
#include "ascendo/io/table_csv.hpp"

namespace ascendo {
namespace {

using nlohmann::json;

// The steered phases of a result (a coast has no control).
std::vector<const opt::PhaseTrajectory*> burns_of(const opt::SolveResult& r) {
  std::vector<const opt::PhaseTrajectory*> out;
  for (const opt::PhaseTrajectory& ph : r.phases)
    if (!ph.is_coast()) out.push_back(&ph);
  return out;
}

// The largest angle between the thrust and the Earth-relative velocity over the
// collocation points of the burns.
double max_steering_angle_deg(const EarthModel& earth, const opt::SolveResult& r) {
  double m = 0.0;
  for (const opt::PhaseTrajectory* ph : burns_of(r))
    for (std::size_t j = 0; j < ph->time_s.size(); ++j)
      m = std::max(m, opt::steering_angles(earth, Vec7<double>(ph->state[j].head<7>()),
                                           Vec3<double>(ph->control[j].head<3>()))
                          .angle_of_attack_deg);
  return m;
}

json phase_extremes_json(const opt::PhaseExtremes& p) {
  json j = {{"phase", p.coast ? "coast" : "burn"}, {"burn", p.burn}, {"stage", p.stage},
            {"max_q_kpa", p.max_dynamic_pressure_pa / 1e3}, {"max_q_t_s", p.max_q_t_s}};
  if (!p.coast) {
    j["max_q_alpha_kpa_deg"] = p.max_q_alpha_pa_rad / 1e3 * kDegPerRad;
    j["max_q_alpha_t_s"] = p.max_q_alpha_t_s;
    j["max_angle_of_attack_deg"] = p.max_angle_of_attack_deg;
    j["max_angle_of_attack_t_s"] = p.max_aoa_t_s;
    j["max_loaded_angle_of_attack_deg"] = p.max_loaded_aoa_deg;
    j["max_loaded_angle_of_attack_t_s"] = p.max_loaded_aoa_t_s;
  }
  return j;
}

// The maxima, the phase of each and every phase's own.
json path_json(const opt::PathExtremes& e, const std::string& what) {
  const auto where = [](const opt::PhaseExtremes* p) -> json {
    if (!p) return nullptr;
    return {{"phase", p->coast ? "coast" : "burn"}, {"burn", p->burn}, {"stage", p->stage}};
  };
  json phases = json::array();
  for (const opt::PhaseExtremes& p : e.phases) phases.push_back(phase_extremes_json(p));
  return {{"measured_on", what},
          {"max_q_kpa", e.max_dynamic_pressure_pa / 1e3},
          {"max_q_alpha_kpa_deg", e.max_q_alpha_pa_rad / 1e3 * kDegPerRad},
          {"max_angle_of_attack_deg", e.max_angle_of_attack_deg},
          {"max_loaded_angle_of_attack_deg", e.max_loaded_aoa_deg},
          {"loaded_q_kpa", opt::UsualPathValues::kLoadedQ_pa / 1e3},
          {"max_q_in", where(e.where_max_q())},
          {"max_q_alpha_in", where(e.where_max_q_alpha())},
          {"max_angle_of_attack_in", where(e.where_max_aoa())},
          {"phases", phases}};
}

// The largest turn rate of the thrust direction between consecutive collocation points
// of the burns (and across the shared instant of consecutive burns), deg/s.
double max_turn_rate_dps(const opt::SolveResult& r) {
  double m = 0.0;
  const opt::PhaseTrajectory* prev = nullptr;
  const auto rate = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double dt) {
    return opt::turn_rate_dps(Vec3<double>(a.head<3>()), Vec3<double>(b.head<3>()), dt);
  };
  for (const opt::PhaseTrajectory& ph : r.phases) {
    if (ph.is_coast()) {
      prev = nullptr;
      continue;
    }
    const std::size_t n = ph.time_s.size();
    for (std::size_t j = 0; j + 1 < n; ++j)
      m = std::max(m, rate(ph.control[j], ph.control[j + 1], ph.time_s[j + 1] - ph.time_s[j]));
    if (prev && n > 1 && prev->time_s.size() > 1) {
      const std::size_t l = prev->time_s.size() - 1;
      m = std::max(m, rate(prev->control[l - 1], ph.control[0], prev->time_s[l] - prev->time_s[l - 1]));
      m = std::max(m, rate(prev->control[l], ph.control[1], ph.time_s[1] - ph.time_s[0]));
    }
    prev = &ph;
  }
  return m;
}

json verification_json(const opt::ReflightCheck& check) {
  json checks = json::array();
  for (const opt::ReflightCheckItem& c : check.checks)
    checks.push_back({{"name", c.name}, {"target", c.target}, {"reflown", c.reflown},
                      {"difference", c.difference}, {"tolerance", c.tolerance}, {"passed", c.passed}});
  return {{"what", "CVODE re-flight with the mission's own models against the target"},
          {"passed", check.passed()}, {"checks", checks}};
}

json path_check_json(const opt::OptimizeReport& rep) {
  json checks = json::array();
  if (rep.path_check)
    for (const opt::PathLimitCheckItem& c : rep.path_check->checks)
      checks.push_back({{"name", c.name}, {"limit", c.limit}, {"reflown", c.reflown}, {"excess", c.excess},
                        {"tolerance", c.tolerance}, {"t_s", c.t_s}, {"burn", c.burn}, {"stage", c.stage},
                        {"coast", c.coast}, {"passed", c.passed}});
  json imposed = json::array();
  for (const opt::AscentPathLimits& l : rep.backoff.imposed)
    imposed.push_back({{"max_q_kpa", l.max_dynamic_pressure_pa / 1e3},
                       {"max_q_alpha_kpa_deg", l.max_q_alpha_pa_rad / 1e3 * kDegPerRad},
                       {"max_angle_of_attack_deg", l.max_angle_of_attack_deg},
                       {"max_pitch_rate_dps", l.max_pitch_rate_dps}});
  return {{"what", "CVODE re-flight samples against the requested limits"},
          {"passed", rep.path_check ? rep.path_check->passed() : false},
          {"checks", checks},
          {"backoff", {{"solves", rep.backoff.solves}, {"imposed", imposed}, {"iterations", rep.backoff.iterations},
                       {"stopped_by", rep.backoff.stopped_by}}}};
}

std::string line(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* format, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, format);
  std::vsnprintf(buf, sizeof buf, format, ap);
  va_end(ap);
  return buf;
}

// The maxima of the collocation and of the re-flight, with the phase and time of the
// re-flight's (the collocation's without one).
std::string path_summary(const opt::PathExtremes& col, const opt::PathExtremes* reflown) {
  const opt::PathExtremes& at = reflown ? *reflown : col;
  const auto where = [](const opt::PhaseExtremes* p, double t) {
    if (!p) return std::string();
    return line("%s %d (stage %d), t = %.1f s", p->coast ? "coast before burn" : "burn", p->burn, p->stage, t);
  };
  const opt::PhaseExtremes* pq = at.where_max_q();
  const opt::PhaseExtremes* pqa = at.where_max_q_alpha();
  const opt::PhaseExtremes* pa = at.where_max_aoa();
  const opt::PhaseExtremes* pl = at.where_max_loaded_aoa();
  std::string out = line("  %-34s %12s %14s  %s\n", "path maxima", "collocation", "CVODE re-flown",
                         reflown ? "where (re-flight)" : "where (collocation)");
  const auto row = [&](const char* name, double c, double r, const std::string& w) {
    out += reflown ? line("  %-34s %12.3f %14.3f  %s\n", name, c, r, w.c_str())
                   : line("  %-34s %12.3f %14s  %s\n", name, c, "-", w.c_str());
  };
  const double kpa_deg = kDegPerRad / 1e3;
  const double rq = reflown ? reflown->max_dynamic_pressure_pa / 1e3 : 0.0;
  const double rqa = reflown ? reflown->max_q_alpha_pa_rad * kpa_deg : 0.0;
  const double ra = reflown ? reflown->max_angle_of_attack_deg : 0.0;
  const double rl = reflown ? reflown->max_loaded_aoa_deg : 0.0;
  row("max q [kPa]", col.max_dynamic_pressure_pa / 1e3, rq, where(pq, pq ? pq->max_q_t_s : 0.0));
  row("max q-alpha [kPa deg]", col.max_q_alpha_pa_rad * kpa_deg, rqa, where(pqa, pqa ? pqa->max_q_alpha_t_s : 0.0));
  row("max angle of attack [deg]", col.max_angle_of_attack_deg, ra, where(pa, pa ? pa->max_aoa_t_s : 0.0));
  const std::string loaded = line("max angle of attack, q > %.0f kPa", opt::UsualPathValues::kLoadedQ_pa / 1e3);
  row(loaded.c_str(), col.max_loaded_aoa_deg, rl, where(pl, pl ? pl->max_loaded_aoa_t_s : 0.0));
  return out;
}

// The segment counts as "[20, 31, 24]".
std::string segment_list(const std::vector<int>& v) {
  std::string out = "[";
  for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + std::to_string(v[k]);
  return out + "]";
}

// The re-flown injection against the collocation's: ECI position [m] and velocity [m/s] apart.
std::pair<double, double> injection_gap(const opt::OptimizeReport& rep) {
  const Vec7<double>& a = rep.collocation_injection->x_eci;
  const Vec7<double>& b = rep.resimulated->injection.x_eci;
  return {(b.head<3>() - a.head<3>()).norm(), (b.segment<3>(3) - a.segment<3>(3)).norm()};
}

json mesh_json(const opt::OptimizeReport& rep) {
  const opt::MeshReport& m = *rep.mesh;
  json j = {{"segments", m.segments},
            {"max_error", m.max_error},
            {"passes", m.passes},
            {"tolerance", m.tolerance},
            {"tolerance_met", m.tolerance_met},
            {"pass_iterations", m.pass_iterations},
            {"pass_max_error", m.pass_max_error},
            {"pass_warm", m.pass_warm},
            {"pass_wall_s", m.pass_wall_s},
            {"cold_retries", m.cold_retries}};
  if (!m.stopped_by.empty()) j["stopped_by"] = m.stopped_by;
  if (rep.collocation_injection && rep.resimulated) {
    const auto [dr, dv] = injection_gap(rep);
    j["reflight_injection_difference"] = {{"position_m", dr}, {"velocity_mps", dv}};
  }
  return j;
}

}  // namespace

json target_json(const opt::OptimizeRequest& rq) {
  if (rq.injection)
    return {{"r_km", rq.injection->radius_m / 1e3}, {"inertial_speed_mps", rq.injection->speed_mps},
            {"inertial_flight_angle_deg", rq.injection->flight_angle_deg}};
  const opt::OrbitTarget& t = rq.orbit;
  json j = json::object();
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

namespace {
// The re-flight's drop of Vehicle::jettisons entry `e` (0-based) by its trigger, or null.
const FlightEvent* reflown_jettison(const opt::OptimizeReport& rep, int e) {
  if (!rep.resimulated) return nullptr;
  for (const FlightEvent& ev : rep.resimulated->simulation.events)
    if (ev.kind == EventKind::kJettison && ev.body == 0 && ev.jettison == e + 1) return &ev;
  return nullptr;
}
}  // namespace

json optimize_json(const std::string& case_name, const opt::OptimizeRequest& rq, const opt::OptimizeReport& rep) {
  const opt::SolveResult& r = rep.result;
  const EarthModel& earth = rep.mission.earth;
  json j = {{"case", case_name},
            {"models", {{"atmosphere", rep.atmosphere_model}, {"cd", rep.cd_model}}},
            {"status", rep.status},
            {"ipopt_status", r.ipopt_status},
            {"solver", r.solver},
            {"transcription", r.transcription},
            {"iterations", r.iterations},
            {"objective", r.objective},
            {"max_constraint_violation", r.max_constraint_violation}};
  j["objective_kind"] = opt::to_string(rq.objective);
  j["steer_from"] = opt::to_string(rq.program.steer_from);
  j["start_time_s"] = rep.start.time_s;
  j["solves"] = rep.solves;
  j["iterations_total"] = rep.iterations_total;
  j["guess"] = {{"generator", rep.guess_generator}, {"requested", opt::to_string(rq.guess_from)}};
  if (!rep.guess_note.empty()) j["guess"]["gravity_turn_failure"] = rep.guess_note;
  j["solve_time_s"] = rep.solve_wall_s;
  j["build_and_solve_wall_s"] = rep.build_and_solve_wall_s;
  j["build_and_solve_cpu_s"] = rep.build_and_solve_cpu_s;
  j["total_wall_s"] = rep.total_wall_s;
  j["segments_per_burn"] = rq.program.segments_per_burn;
  j["collocation"] = opt::to_string(rq.program.collocation);
  if (rq.program.collocation == opt::Collocation::kRadau) j["radau_points"] = rq.program.radau_points;
  j["hessian"] = rq.solver.hessian == opt::HessianMode::kExact ? "exact" : "lbfgs";
  j["allow_yaw"] = rq.program.allow_yaw;
  j["payload_kg"] = rep.solution.payload_kg;
  j["final_mass_kg"] = rep.solution.final_mass_kg;
  j["coast_before_stage_s"] = rep.solution.coast_s;
  json burn_phases = json::array();
  std::size_t burn = 0;
  for (const opt::PhaseTrajectory* ph : burns_of(r))
    burn_phases.push_back({{"stage", rep.burn_stage.at(burn++)}, {"t_begin_s", ph->start_time_s()},
                           {"t_end_s", ph->end_time_s()}, {"mass_begin_kg", ph->state.front()(6)},
                           {"mass_end_kg", ph->state.back()(6)}});
  j["burn_phases"] = burn_phases;
  if (!rep.solution.event_jettisons.empty()) {  // the free boundaries of altitude- or q-triggered drops
    json drops = json::array();
    for (const opt::JettisonTiming& e : rep.solution.event_jettisons) {
      const FlightEvent* flown = reflown_jettison(rep, e.jettison);
      drops.push_back({{"name", rep.mission.vehicle.jettisons.at(static_cast<std::size_t>(e.jettison)).name},
                       {"stage", e.stage}, {"t_s", e.t_s}, {"after_ignition_s", e.after_ignition_s},
                       {"reflown_t_s", flown ? json(flown->at.t_s) : json(nullptr)}});
    }
    j["event_jettisons"] = drops;
  }
  j["last_burn_s"] = rep.solution.last_burn_s;
  j["stage_burn_s"] = rep.solution.stage_burn_s;
  j["path"] = path_json(rep.solution.path, "collocation points");
  const opt::AscentPathLimits& lim = rq.limits;
  j["limits"] = {{"max_q_kpa", lim.max_dynamic_pressure_pa / 1e3},
                 {"max_q_alpha_kpa_deg", lim.max_q_alpha_pa_rad / 1e3 * kDegPerRad},
                 {"max_angle_of_attack_deg", lim.max_angle_of_attack_deg},
                 {"aoa_stages", lim.aoa_stages},
                 {"max_pitch_rate_dps", lim.max_pitch_rate_dps}};
  j["warnings"] = rep.warnings;
  j["target"] = target_json(rq);
  if (rep.mesh) j["mesh"] = mesh_json(rep);
  if (r.phases.empty()) return j;
  j["orbit"] = orbital_elements_json(earth, rep.solution.orbit);
  if (!rep.converged()) return j;
  j["max_steering_angle_deg"] = max_steering_angle_deg(earth, r);
  j["max_turn_rate_dps"] = max_turn_rate_dps(r);
  if (rep.collocation_injection) j["injection"] = flight_point_json(*rep.collocation_injection);
  if (rep.verification) j["verification"] = verification_json(*rep.verification);
  if (rep.path_check) j["path_limits"] = path_check_json(rep);
  if (!rep.reflight_error.empty()) j["reflight_error"] = rep.reflight_error;
  if (rep.resimulated)
    j["resimulated"] = {{"outcome", to_string(rep.resimulated->simulation.outcome)},
                        {"injection", flight_point_json(rep.resimulated->injection)},
                        {"orbit", orbital_elements_json(earth, rep.resimulated->orbit)},
                        {"max_turn_rate_dps", opt::reflown_turn_rate(*rep.resimulated).max_dps},
                        {"path", path_json(rep.resimulated->path, "CVODE re-flight samples")}};
  return j;
}

std::vector<CsvFile> optimize_csv_files(const opt::OptimizeReport& rep) {
  ASCENDO_CHECK(rep.resimulated, "optimize_csv_files: a report without a re-flight");
  const Mission& m = rep.mission;
  std::ostringstream pitch, states;
  char buf[512];
  std::snprintf(buf, sizeof buf, "# payload_kg = %.6f\n", m.vehicle.payload_kg);
  const std::vector<const opt::PhaseTrajectory*> burns = burns_of(rep.result);
  // The stages whose throttle the optimiser chose: a throttle column, flown by them.
  std::vector<int> throttled;
  for (std::size_t k = 0; k < burns.size(); ++k)
    if (burns[k]->control.front().size() >= 4 &&
        std::find(throttled.begin(), throttled.end(), rep.burn_stage.at(k)) == throttled.end())
      throttled.push_back(rep.burn_stage.at(k));
  pitch << "# optimised thrust direction at the collocation points (nodes and midpoints)\n"
           "# flown through each segment by the quadratic through its three rows, as the re-flight flies it:\n"
           "# interpolation = collocation\n"
           "# the payload it was optimised for, flown by `ascendo simulate --pitch-table`:\n"
        << buf;
  for (int sn : throttled) {
    const Stage& st = m.vehicle.stages.at(static_cast<std::size_t>(sn - 1));
    pitch << "# throttled_stage = " << sn << "\n";
    std::snprintf(buf, sizeof buf, "# throttle_bounds = %d, %.9g, %.9g\n", sn, st.throttle_min, st.throttle_max);
    pitch << buf;
  }
  pitch << "# pitch_deg: from the local vertical; yaw_deg: heading of the thrust's horizontal part"
           " from north, clockwise; angle_of_attack_deg: between the thrust and the Earth-relative"
           " velocity"
        << (throttled.empty() ? "" : "; throttle: fraction of full thrust and mass flow (the throttled stages' is"
                                     " the optimiser's, the others' their schedule)")
        << "\nt_s,burn,pitch_deg,yaw_deg,angle_of_attack_deg" << (throttled.empty() ? "" : ",throttle") << "\n";
  states << "# collocation state at the nodes and midpoints (ECI; speeds and angles as in"
            " `ascendo simulate`)\n"
            "t_s,burn,r_km,altitude_km,speed_mps,inertial_speed_mps,flight_angle_deg,"
            "inertial_flight_angle_deg,azimuth_deg,latitude_deg,longitude_deg,mass_kg,"
            "x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n";
  // The table numbers the vehicle's burn phases, as the simulator flies them: the two
  // program phases around an altitude-, pressure- or heat-flux-triggered drop are one
  // phase there, and the second's first row (the joint, where the thrust direction is
  // continuous) is not repeated. states.csv keeps the program's phases (--guess).
  const auto starts_at_event_cut = [&](std::size_t k) {
    if (k == 0) return false;
    for (const opt::JettisonTiming& e : rep.solution.event_jettisons)
      if (std::fabs(burns[k]->time_s.front() - e.t_s) < 1e-9 && std::fabs(burns[k - 1]->time_s.back() - e.t_s) < 1e-9)
        return true;
    return false;
  };
  std::size_t table_burn = 0;
  for (std::size_t k = 0; k < burns.size(); ++k) {
    const opt::PhaseTrajectory& ph = *burns[k];
    const bool joined = starts_at_event_cut(k);
    if (!joined) ++table_burn;
    for (std::size_t j = 0; j < ph.time_s.size(); ++j) {
      const Vec7<double> x = ph.state[j].head<7>();
      const opt::SteeringAngles a = opt::steering_angles(m.earth, x, Vec3<double>(ph.control[j].head<3>()));
      std::ostringstream row;
      std::snprintf(buf, sizeof buf, "%.6f,%zu,%.9f,%.9f,%.9f", ph.time_s[j], table_burn, a.pitch_deg, a.yaw_deg,
                    a.angle_of_attack_deg);
      row << buf;
      if (!throttled.empty()) {
        const Stage& st = m.vehicle.stages.at(static_cast<std::size_t>(rep.burn_stage.at(k) - 1));
        // A scheduled stage's τ: its schedule at the time since its ignition (the row's
        // burn started it, or lift-off for stage 1); what the simulator flies there.
        double tau = ph.control[j].size() >= 4 ? ph.control[j](3) : 1.0;
        if (ph.control[j].size() < 4 && !st.throttle.empty()) {
          double ignition_s = 0.0;
          for (std::size_t b = 0; b <= k; ++b)
            if (rep.burn_stage.at(b) == rep.burn_stage.at(k)) {
              ignition_s = rep.burn_stage.at(k) == 1 ? 0.0 : burns[b]->time_s.front();
              break;
            }
          tau = st.throttle.at(ph.time_s[j] - ignition_s);
        }
        std::snprintf(buf, sizeof buf, ",%.9f", tau);
        row << buf;
      }
      if (!(joined && j == 0)) pitch << row.str() << "\n";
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
  files.push_back({"resimulated_vehicle.csv", trajectory_csv(rep.resimulated->simulation.bodies.front())});
  files.push_back({"resimulated_events.csv", events_csv(rep.resimulated->simulation)});
  std::ostringstream att;
  att << "# thrust direction (body axis) of the CVODE re-flight at its recorded samples of the steered burns"
         " (a sample at a phase boundary in both phases); q and the angle of attack against the"
         " air-relative velocity\n"
         "t_s,burn,ux,uy,uz,dynamic_pressure_pa,angle_of_attack_deg\n";
  for (const opt::ReflownAttitude& a : rep.resimulated->attitude) {
    std::snprintf(buf, sizeof buf, "%.6f,%d,%.12f,%.12f,%.12f,%.6f,%.9f\n", a.t_s, a.burn, a.thrust_dir_eci(0),
                  a.thrust_dir_eci(1), a.thrust_dir_eci(2), a.dynamic_pressure_pa, a.angle_of_attack_deg);
    att << buf;
  }
  files.push_back({"resimulated_attitude.csv", att.str()});
  return files;
}

std::string optimize_summary(const std::string& case_name, const opt::OptimizeRequest& rq,
                             const opt::OptimizeReport& rep) {
  const opt::SolveResult& r = rep.result;
  const opt::ProgramSolution& s = rep.solution;
  std::string out = line("ascendo optimize: %s, %s, target %s\n", case_name.c_str(), opt::to_string(rq.objective),
                         target_json(rq).dump().c_str());
  out += line("  models: %s, %s\n", rep.atmosphere_model.c_str(), rep.cd_model.c_str());
  const std::string form = rq.program.collocation == opt::Collocation::kRadau
                               ? "Radau (" + std::to_string(rq.program.radau_points) + " points per segment)"
                               : "Hermite–Simpson, " + r.transcription;
  out += line("  %d segments per burn, %s transcription, %s Hessian, steering from t = %.3f s (%s)\n",
              rq.program.segments_per_burn, form.c_str(),
              rq.solver.hessian == opt::HessianMode::kExact ? "exact" : "lbfgs", rep.start.time_s,
              rq.program.steer_from == opt::SteerFrom::kLiftoff ? "lift-off" : "end of the pitch kick");
  out += line("  status: %s (%s), %d iterations in the last of %d solves, %.3f s Ipopt wall\n", rep.status.c_str(),
              r.ipopt_status.c_str(), r.iterations, rep.solves, rep.solve_wall_s);
  out += line("  guess: %s%s%s\n", rep.guess_generator.c_str(), rep.guess_note.empty() ? "" : " (the gravity turn: ",
              rep.guess_note.empty() ? "" : (rep.guess_note + ")").c_str());
  if (rep.mesh) {
    const opt::MeshReport& m = *rep.mesh;
    out += line("  mesh: segments per phase %s, max segment error %.3g (tolerance %.3g, %s) after %d refinement passes\n",
                segment_list(m.segments).c_str(), m.max_error, m.tolerance,
                m.tolerance_met ? "met" : ("NOT met: stopped by " + m.stopped_by).c_str(), m.passes);
  }
  if (!rep.converged()) return out;
  out += line("  objective: %.6e, max constraint violation: %.3e\n", r.objective, r.max_constraint_violation);
  out += line("  payload: %.3f kg, final mass: %.3f kg, last burn %.3f s\n", s.payload_kg, s.final_mass_kg,
              s.last_burn_s);
  for (std::size_t k = 0; k + 1 < s.stage_burn_s.size(); ++k)
    if (rq.program.cutoff_min_of(k) > 0.0)
      out += line("  stage %zu burns %.3f s\n", k + 1, s.stage_burn_s[k]);
  for (std::size_t k = 0; k < s.coast_s.size(); ++k)
    if (s.coast_s[k] > 0.0) out += line("  coast before stage %zu: %.3f s\n", k + 1, s.coast_s[k]);
  for (const opt::JettisonTiming& e : s.event_jettisons) {
    const FlightEvent* flown = reflown_jettison(rep, e.jettison);
    out += line("  jettison %s at its trigger: t = %.3f s (stage %d + %.3f s); re-flight drops it at %s\n",
                rep.mission.vehicle.jettisons.at(static_cast<std::size_t>(e.jettison)).name.c_str(), e.t_s, e.stage,
                e.after_ignition_s, flown ? line("t = %.3f s", flown->at.t_s).c_str() : "no time (never met)");
  }
  out += path_summary(s.path, rep.resimulated ? &rep.resimulated->path : nullptr);
  if (!rep.resimulated) {
    out += "  re-flight: " + rep.reflight_error + "\n";
    return out;
  }
  const EarthModel& earth = rep.mission.earth;
  const double Re = earth.radius_m;
  const OrbitalElements& el = s.orbit;
  const OrbitalElements& ro = rep.resimulated->orbit;
  out += line("  %-28s %16s %16s\n", "orbit", "collocation", "CVODE re-flown");
  out += line("  %-28s %16.4f %16.4f\n", "perigee altitude [km]", (el.perigee_radius_m() - Re) / 1e3,
              (ro.perigee_radius_m() - Re) / 1e3);
  out += line("  %-28s %16.4f %16.4f\n", "apogee altitude [km]", (el.apogee_radius_m() - Re) / 1e3,
              (ro.apogee_radius_m() - Re) / 1e3);
  out += line("  %-28s %16.3e %16.3e\n", "eccentricity", el.e, ro.e);
  out += line("  %-28s %16.5f %16.5f\n", "inclination [deg]", rad_to_deg(el.i_rad), rad_to_deg(ro.i_rad));
  out += line("  %-28s %16.5f %16.5f\n", "RAAN [deg]", rad_to_deg(el.raan_rad), rad_to_deg(ro.raan_rad));
  const FlightPoint& col = *rep.collocation_injection;
  const FlightPoint& sim = rep.resimulated->injection;
  out += line("  %-28s %16s %16s %12s\n", "injection", "collocation", "CVODE re-flown", "difference");
  out += line("  %-28s %16.4f %16.4f %12.4f\n", "radius [km]", col.r_m / 1e3, sim.r_m / 1e3, (sim.r_m - col.r_m) / 1e3);
  out += line("  %-28s %16.4f %16.4f %12.4f\n", "inertial speed [m/s]", col.inertial_speed_mps,
              sim.inertial_speed_mps, sim.inertial_speed_mps - col.inertial_speed_mps);
  out += line("  %-28s %16.5f %16.5f %12.5f\n", "inertial flight angle [deg]", col.inertial_flight_angle_deg,
              sim.inertial_flight_angle_deg, sim.inertial_flight_angle_deg - col.inertial_flight_angle_deg);
  out += line("  %-28s %16.4f %16.4f %12.4f\n", "mass [kg]", col.mass_kg, sim.mass_kg, sim.mass_kg - col.mass_kg);
  const double col_rate = max_turn_rate_dps(r), sim_rate = opt::reflown_turn_rate(*rep.resimulated).max_dps;
  out += line("  %-28s %16.4f %16.4f %12.4f\n", "max turn rate [deg/s]", col_rate, sim_rate, sim_rate - col_rate);
  if (rep.mesh) {
    const auto [dr, dv] = injection_gap(rep);
    out += line("  re-flown injection apart from the collocation's by %.4g m, %.4g mm/s\n", dr, dv * 1e3);
  }
  if (rep.verification) {
    const opt::ReflightCheck& check = *rep.verification;
    out += line("\n  verification (CVODE re-flight against the target): %s\n", check.passed() ? "passed" : "FAILED");
    out += line("  %-26s %16s %16s %12s %10s\n", "check", "target", "re-flown", "difference", "tolerance");
    for (const opt::ReflightCheckItem& c : check.checks)
      out += line("  %-26s %16.6f %16.6f %12.6f %10.4g  %s\n", c.name.c_str(), c.target, c.reflown, c.difference,
                  c.tolerance, c.passed ? "ok" : "MISMATCH");
  }
  if (rep.path_check) {
    const opt::PathLimitBackoff& b = rep.backoff;
    out += line("\n  path limits (CVODE re-flight against the requested limits): %s, %d back-off re-solve%s%s\n",
                rep.path_check->passed() ? "passed" : "EXCEEDED", b.solves, b.solves == 1 ? "" : "s",
                b.stopped_by.empty() ? "" : (", stopped by " + b.stopped_by).c_str());
    out += line("  %-26s %12s %12s %10s %10s %9s  %s\n", "limit", "limit", "re-flown", "excess", "tolerance", "t [s]", "phase");
    for (const opt::PathLimitCheckItem& c : rep.path_check->checks)
      out += line("  %-26s %12.4f %12.4f %10.4f %10.4g %9.2f  %s %d (stage %d)  %s\n", c.name.c_str(), c.limit,
                  c.reflown, c.excess, c.tolerance, c.t_s, c.coast ? "coast before burn" : "burn", c.burn, c.stage,
                  c.passed ? "ok" : "EXCEEDED");
    if (b.solves > 0) {
      const opt::AscentPathLimits& l = b.imposed.back();
      out += line("  bounds imposed in the last solve: q %.4g kPa, q-alpha %.4g kPa deg, angle of attack %.4f deg, "
                  "turn rate %.4f deg/s\n",
                  l.max_dynamic_pressure_pa / 1e3, l.max_q_alpha_pa_rad / 1e3 * kDegPerRad, l.max_angle_of_attack_deg,
                  l.max_pitch_rate_dps);
    }
  }
  return out;
}

json ascent_problem_json(const Mission& mission, const opt::OptimizeRequest& rq, const opt::OptimizeSetup& setup) {
  const auto refuse = [](const std::string& what) {
    throw InputError("command line", "--export-guess",
                     "the export format ascendo-ascent-problem/2 describes one solve of a minimum-steering or "
                     "maximum-payload ascent with fixed burns, to an injection state or orbital elements, on uniform Hermite-Simpson "
                     "meshes in the separated form; it cannot describe " + what);
  };
  if (rq.objective == opt::AscentObjective::kMaximumFinalMass) refuse("a maximum final mass");
  if (rq.objective == opt::AscentObjective::kMaximumPayload && rq.program.steer_from != opt::SteerFrom::kLiftoff)
    refuse("a maximum payload after the kick (its start depends on the payload: several solves)");
  if (rq.limits.any()) refuse("path limits");
  if (rq.mesh.tolerance > 0.0) refuse("mesh refinement (--mesh-tol)");
  if (rq.program.collocation != opt::Collocation::kHermiteSimpson) refuse("Radau collocation");
  if (rq.solver.transcription != opt::Transcription::kSeparated) refuse("the compressed transcription");
  for (const auto& m : rq.program.phase_mesh)
    if (!m.empty()) refuse("a non-uniform mesh");
  for (const opt::ProgramBurn& b : setup.burns) {
    if (b.coast_max_s > 0.0 || b.min_duration_s > 0.0 || b.cutoff_begin >= 0 || b.cutoff_end >= 0)
      refuse("coasts or cut-offs");
    if (b.throttled() || !b.engine.throttle.empty()) refuse("a throttle");
    if (b.event_begin >= 0 || b.event_end >= 0) refuse("an altitude- or pressure-triggered jettison");
    if (b.engine.exit_area_m2 != 0.0) refuse("a nozzle exit area (thrust losing p_a A_e)");
  }
  if (mission.wind_model()) refuse("a wind profile");
  if (mission.vehicle.aero.cl != 0.0) refuse("lift (CL != 0)");
  if (!mission.earth.is_sphere() || mission.earth.j3 != 0.0 || mission.earth.j4 != 0.0)
    refuse("an ellipsoidal Earth or J3/J4 gravity (earth.shape = \"wgs84\")");
  if (!std::holds_alternative<SmoothAtmosphere>(setup.models.atmosphere)) refuse("an exponential atmosphere");
  if (setup.models.cd_file.rfind("constant Cd ", 0) == 0) refuse("a constant Cd (the format names fit files)");
  if (rq.injection && rq.injection->frame != opt::VelocityFrameKind::kInertial)
    refuse("an Earth-relative injection state");
  if (rq.extend) refuse("a user's pieces (OptimizeRequest::extend)");
  if (rq.warm_start) refuse("a warm start's multipliers");
  const EarthModel& e = mission.earth;
  const opt::ProgramStart& st = setup.start.start;
  json j;
  j["format"] = "ascendo-ascent-problem/2";
  j["earth"] = {{"radius_m", e.radius_m}, {"mu_m3ps2", e.mu_m3ps2}, {"j2", e.j2}, {"omega_radps", e.omega_radps}};
  // One entry per burn phase of the program (a stage's, or its part between booster
  // drops): constant thrust and mass flow, fixed duration, the mass dropped after it.
  json burns = json::array();
  for (std::size_t k = 0; k < setup.burns.size(); ++k) {
    const opt::ProgramBurn& b = setup.burns[k];
    burns.push_back({{"stage", b.stage}, {"thrust_N", b.thrust_N}, {"mass_flow_kgps", b.mass_flow_kgps},
                     {"duration_s", b.nominal_duration_s}, {"dropped_kg", k + 1 == setup.burns.size() ? 0.0 : b.dropped_kg},
                     {"segments", b.segments}});
  }
  j["burns"] = burns;
  j["payload_kg"] = mission.vehicle.payload_kg;
  // The cost: steering_weight ∫ ε² dt, minus mass_cost_per_kg × the payload when it is
  // free (in [payload_lower_kg, payload_upper_kg], its guess payload_kg).
  const bool free_payload = rq.objective == opt::AscentObjective::kMaximumPayload;
  j["objective"] = {{"kind", opt::to_string(rq.objective)},
                    {"steering_weight", free_payload ? rq.steering_regularisation : 1.0},
                    {"mass_cost_per_kg", free_payload ? opt::detail::kMassCostPerKg : 0.0},
                    {"payload_lower_kg", free_payload ? rq.program.payload_lower_kg : mission.vehicle.payload_kg},
                    {"payload_upper_kg", free_payload ? rq.program.payload_upper_kg : mission.vehicle.payload_kg}};
  j["launch_azimuth_deg"] = mission.azimuth_deg;
  j["reference_area_m2"] = mission.vehicle.aero.reference_area_m2;
  j["steer_from"] = opt::to_string(rq.program.steer_from);
  j["liftoff_reference_speed_mps"] =
      rq.program.steer_from == opt::SteerFrom::kLiftoff ? rq.program.liftoff_reference_speed_mps : 0.0;
  j["allow_yaw"] = rq.program.allow_yaw;
  j["start_time_s"] = st.time_s;
  j["start_state"] = std::vector<double>(st.state.data(), st.state.data() + 7);
  if (rq.injection) {
    j["target"] = {{"kind", "injection"}, {"radius_m", rq.injection->radius_m}, {"speed_mps", rq.injection->speed_mps},
                   {"flight_angle_deg", rq.injection->flight_angle_deg}, {"frame", "inertial"}};
  } else {
    // The elements in SI (altitudes above the spherical radius), in the order of
    // OrbitTargetFunctions' rows.
    json el = json::object();
    const opt::OrbitTarget& o = rq.orbit;
    const std::pair<const char*, const std::optional<double>*> fields[] = {
        {"circular_altitude_m", &o.circular_altitude_m}, {"semi_major_axis_m", &o.semi_major_axis_m},
        {"eccentricity", &o.eccentricity},               {"perigee_altitude_m", &o.perigee_altitude_m},
        {"apogee_altitude_m", &o.apogee_altitude_m},     {"inclination_deg", &o.inclination_deg},
        {"raan_deg", &o.raan_deg},                       {"arg_perigee_deg", &o.arg_perigee_deg}};
    for (const auto& [key, value] : fields)
      if (*value) el[key] = **value;
    j["target"] = {{"kind", "orbit"}, {"elements", el}};
  }
  j["models"] = {{"atmosphere", setup.models.atmosphere_file}, {"cd", setup.models.cd_file}};
  const opt::SolverOptions& so = rq.solver;
  j["solver"] = {{"tol", so.tolerance}, {"constr_viol_tol", so.constraint_tolerance},
                 {"max_iter", so.max_iterations}, {"max_cpu_time", so.max_cpu_time_s}, {"linear_solver", so.linear_solver},
                 {"mu_strategy", so.adaptive_barrier ? "adaptive" : "monotone"},
                 {"hessian", so.hessian == opt::HessianMode::kExact ? "exact" : "lbfgs"},
                 {"limited_memory_max_history", so.lbfgs_memory}};
  // The guess the solve starts from: the request's (--guess DIR), else the simulated one.
  const opt::AscentGuess& guess = rq.guess ? *rq.guess : setup.start.guess;
  json phases = json::array();
  for (const auto& pg : guess.phases) {
    json sx = json::array(), u = json::array();
    for (const auto& x : pg.state) sx.push_back(std::vector<double>(x.data(), x.data() + x.size()));
    for (const auto& c : pg.control) u.push_back(std::vector<double>(c.data(), c.data() + c.size()));
    phases.push_back({{"time_s", pg.time_s}, {"state", sx}, {"control", u}});
  }
  j["guess"] = phases;
  j["guess_generator"] = rq.guess ? "file" : opt::to_string(setup.start.generator);
  return j;
}

}  // namespace ascendo

namespace ascendo {

opt::AscentGuess read_optimize_guess(const std::string& dir, const EarthModel& earth, std::size_t burn_phases) {
  const std::string states_path = dir + "/states.csv", pitch_path = dir + "/pitch_program.csv";
  const CsvColumns st = parse_csv_columns(read_user_file(states_path, "guess state file (--guess)"), states_path,
                                          {"t_s", "burn", "mass_kg", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps"}, {});
  const CsvColumns pc = parse_csv_columns(read_user_file(pitch_path, "guess steering file (--guess)"), pitch_path,
                                          {"t_s", "burn", "pitch_deg", "yaw_deg"}, {});
  const std::vector<double>& t = st.values.at("t_s");
  const std::vector<double>& burn = st.values.at("burn");
  const std::size_t n = t.size();
  const auto row = [](const CsvColumns& c, std::size_t i) {
    return "row " + std::to_string(i + 1) + " (line " + std::to_string(c.lines[i]) + ")";
  };
  const std::vector<double>& pt = pc.values.at("t_s");
  const std::vector<double>& pb = pc.values.at("burn");
  const std::size_t np = pt.size();
  opt::AscentGuess g;
  g.phases.resize(burn_phases);
  // Both files print the time with 6 decimals at the same points, with one exception:
  // where the program cuts a burn at an event-triggered drop, states.csv starts the next
  // program phase at the joint and pitch_program.csv (numbered by the vehicle's phases,
  // as the simulator flies it) does not repeat that row; the joint's direction is the
  // row before it (the thrust direction is continuous there).
  std::size_t ip = 0, joints = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double b = burn[i];
    if (!(b >= 1.0 && b <= static_cast<double>(burn_phases) && b == std::floor(b)))
      throw InputError(states_path, row(st, i) + ", column burn",
                       "must be a burn phase number 1.." + std::to_string(burn_phases) + " of this vehicle, got " +
                           number_text(b));
    const bool joint = i > 0 && ip > 0 && b == burn[i - 1] + 1 && std::fabs(t[i] - t[i - 1]) <= 1e-6 &&
                       (ip == np || !(std::fabs(pt[ip] - t[i]) <= 1e-6 && pb[ip] == pb[ip - 1] + 1));
    if (joint) ++joints;
    const std::size_t k = joint ? ip - 1 : ip;
    if (k >= np)
      throw InputError(pitch_path, "rows", "ends before " + states_path + " " + row(st, i) +
                                               ": the two files must list the same points");
    if (pb[k] + static_cast<double>(joints) != b || std::fabs(pt[k] - t[i]) > 1e-6)
      throw InputError(pitch_path, row(pc, k) + ", columns t_s and burn",
                       "differ from " + states_path + " " + row(st, i) + ": the two files must list the same points");
    if (!joint) ++ip;
    opt::PhaseGuess& ph = g.phases[static_cast<std::size_t>(b) - 1];
    if (!ph.time_s.empty() && !(t[i] >= ph.time_s.back()))
      throw InputError(states_path, row(st, i) + ", column t_s", "times must not decrease within a burn");
    if (i > 0 && b < burn[i - 1])
      throw InputError(states_path, row(st, i) + ", column burn", "the burns must come in order");
    Eigen::VectorXd x(7);
    const char* names[7] = {"x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "mass_kg"};
    for (int a = 0; a < 7; ++a) x(a) = st.values.at(names[a])[i];
    if (!(x(6) > 0.0)) throw InputError(states_path, row(st, i) + ", column mass_kg", "must be positive");
    const Vec3<double> r = x.head<3>();
    if (!(r.norm() > 0.5 * earth.radius_m))
      throw InputError(states_path, row(st, i) + ", columns x_m, y_m, z_m", "the position lies far below the surface");
    Vec3<double> up, east, north;
    local_axes_eci(earth, r, up, east, north);
    const double p = deg_to_rad(pc.values.at("pitch_deg")[k]), y = deg_to_rad(pc.values.at("yaw_deg")[k]);
    const Vec3<double> d = std::cos(p) * up + std::sin(p) * (std::cos(y) * north + std::sin(y) * east);
    ph.time_s.push_back(t[i]);
    ph.state.push_back(x);
    ph.control.push_back(Eigen::VectorXd(d));
  }
  if (ip != np)
    throw InputError(pitch_path, "rows", "expected one row per row of " + states_path + " (" + std::to_string(n) +
                                             ", less " + std::to_string(joints) + " joints at event drops), got " +
                                             std::to_string(np));
  for (std::size_t k = 0; k < burn_phases; ++k)
    if (g.phases[k].time_s.size() < 2)
      throw InputError(states_path, "column burn",
                       "burn " + std::to_string(k + 1) + " needs at least two rows (the vehicle has " +
                           std::to_string(burn_phases) + " burn phases), got " + std::to_string(g.phases[k].time_s.size()));
  return g;
}

}  // namespace ascendo
