#include "report.hpp"

#include <cmath>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"

namespace ascendo::cli {

using nlohmann::json;

namespace {
// Rounds for JSON readability without losing the precision the tolerances give.
double r6(double v) { return std::isfinite(v) ? v : 0.0; }
}  // namespace

json injection_json(const FlightPoint& p) {
  return {{"t_s", r6(p.t_s)},
          {"r_km", p.r_m / 1e3},
          {"altitude_km", p.altitude_m / 1e3},
          {"speed_mps", p.speed_mps},
          {"inertial_speed_mps", p.inertial_speed_mps},
          {"flight_angle_deg", p.flight_angle_deg},
          {"inertial_flight_angle_deg", p.inertial_flight_angle_deg},
          {"latitude_deg", p.latitude_deg},
          {"longitude_deg", p.longitude_deg},
          {"mass_kg", p.mass_kg}};
}

json orbit_json(const EarthModel& earth, const OrbitalElements& el) {
  return {{"a_km", el.a_m / 1e3},
          {"e", el.e},
          {"perigee_alt_km", (el.perigee_radius_m() - earth.radius_m) / 1e3},
          {"apogee_alt_km", (el.apogee_radius_m() - earth.radius_m) / 1e3},
          {"period_min", el.a_m > 0 ? el.period_s(earth.mu_m3ps2) / 60.0 : 0.0},
          {"inclination_deg", rad_to_deg(el.i_rad)},
          {"raan_deg", rad_to_deg(el.raan_rad)},
          {"arg_perigee_deg", rad_to_deg(el.arg_perigee_rad)},
          {"true_anomaly_deg", rad_to_deg(el.true_anomaly_rad)}};
}

json simulation_json(const Mission& m, const SimulationResult& r) {
  json j;
  j["case"] = m.name;
  j["azimuth_deg"] = m.azimuth_deg;
  j["reached_orbit"] = r.reached_orbit;
  j["termination"] = r.termination;
  if (const FlightEvent* q = r.max_q()) {
    j["max_q"] = {{"t_s", q->at.t_s}, {"q_pa", q->at.dynamic_pressure_pa},
                  {"altitude_km", q->at.altitude_m / 1e3}, {"speed_mps", q->at.speed_mps},
                  {"mach", q->at.mach}};
  } else {
    j["max_q"] = nullptr;
  }
  j["injection"] = r.injection ? injection_json(*r.injection) : json(nullptr);
  if (r.orbit) {
    j["orbit"] = orbit_json(m.earth, *r.orbit);
    j["orbit"]["paper_inclination_deg"] = rad_to_deg(inclination_from_azimuth_rad(
        deg_to_rad(m.azimuth_deg), deg_to_rad(m.site.latitude_deg)));
  } else {
    j["orbit"] = nullptr;
  }
  const auto burnout_json = [](const FlightEvent* e) {
    return e ? json{{"t_s", e->at.t_s}, {"altitude_km", e->at.altitude_m / 1e3}, {"speed_mps", e->at.speed_mps},
                    {"inertial_speed_mps", e->at.inertial_speed_mps}}
             : json(nullptr);
  };
  const auto apogee_json = [](const FlightEvent* e) {
    return e ? json{{"t_s", e->at.t_s}, {"altitude_km", e->at.altitude_m / 1e3}} : json(nullptr);
  };
  const auto impact_json = [](const FlightEvent* e) {
    return e ? json{{"t_s", e->at.t_s}, {"latitude_deg", e->at.latitude_deg},
                    {"longitude_deg", e->at.longitude_deg}, {"downrange_km", e->at.downrange_km}}
             : json(nullptr);
  };
  json stages = json::array();
  const int n = static_cast<int>(m.vehicle.stages.size());
  for (int k = 1; k <= n; ++k) {
    json s;
    s["stage"] = k;
    const FlightEvent* bo = r.find(EventKind::kBurnout, 0, k);
    if (!bo) bo = r.find(EventKind::kSeparation, 0, k);
    s["burnout"] = burnout_json(bo);
    const int body = r.stage_body(k);
    const FlightEvent* ap = body >= 0 ? r.find(EventKind::kApogee, body) : r.find(EventKind::kApogee, 0, k);
    s["apogee"] = apogee_json(ap);
    s["impact"] = impact_json(body >= 0 ? r.find(EventKind::kImpact, body) : nullptr);
    stages.push_back(s);
  }
  j["stages"] = stages;
  // Strap-on booster groups: when they burn, and where the dropped motors fall.
  json boosters = json::array();
  for (std::size_t g = 0; g < m.vehicle.boosters.size(); ++g) {
    const BoosterGroup& bg = m.vehicle.boosters[g];
    const int id = static_cast<int>(g) + 1;
    json s{{"booster", id}, {"name", bg.name}, {"count", bg.count}, {"stage", bg.stage}};
    // Air-lit groups have their own ignition event; the others light with their stage.
    const FlightEvent* ig = r.find(EventKind::kIgnition, 0, 0, id);
    if (!ig && bg.ignition_delay_s <= Vehicle::kMergeS)
      ig = r.find(bg.stage == 1 ? EventKind::kLiftoff : EventKind::kIgnition, 0, bg.stage);
    s["ignition_t_s"] = ig ? json(ig->at.t_s) : json(nullptr);
    const FlightEvent* bo = r.find(EventKind::kBurnout, 0, 0, id);
    s["burnout"] = burnout_json(bo);
    const int body = r.booster_body(id);
    s["apogee"] = apogee_json(body >= 0 ? r.find(EventKind::kApogee, body) : nullptr);
    s["impact"] = impact_json(body >= 0 ? r.find(EventKind::kImpact, body) : nullptr);
    boosters.push_back(s);
  }
  j["boosters"] = boosters;
  j["integrator"] = {{"steps", r.stats.steps}, {"rhs_evaluations", r.stats.rhs_evaluations},
                     {"segments", r.stats.segments}};
  return j;
}

void print_summary(std::FILE* out, const Mission& m, const SimulationResult& r) {
  std::fprintf(out, "ascendo simulate: %s  (source %s)\n", m.name.c_str(), m.source.c_str());
  std::fprintf(out, "  site %.5f N %.5f E, azimuth %.2f deg, lift-off mass %.2f kg, payload %.1f kg\n",
               m.site.latitude_deg, m.site.longitude_deg, m.azimuth_deg, m.vehicle.liftoff_mass_kg(),
               m.vehicle.payload_kg);
  std::fprintf(out, "  pitch program: vertical %.2f s, kick %.4f deg for %.2f s; separation offset %.2f s\n\n",
               m.pitch.rise_duration_s, m.pitch.kick_angle_deg, m.pitch.kick_duration_s,
               m.staging.separation_offset_s);
  if (const FlightEvent* q = r.max_q()) {
    std::fprintf(out, "  max q          %9.0f Pa at t = %6.1f s, h = %6.2f km, V = %7.1f m/s, Mach %.2f\n",
                 q->at.dynamic_pressure_pa, q->at.t_s, q->at.altitude_m / 1e3, q->at.speed_mps, q->at.mach);
  }
  std::fprintf(out, "\n  %-8s %-26s %9s %10s %10s %11s %9s %9s %9s\n", "body", "event", "t [s]", "h [km]",
               "V [m/s]", "V_I [m/s]", "lat", "lon", "dr [km]");
  for (const FlightEvent& e : r.events) {
    if (e.kind == EventKind::kMaxDynamicPressure) continue;
    const FlightPoint& p = e.at;
    std::string ev = to_string(e.kind);
    if (e.booster > 0) ev += " (" + m.vehicle.boosters[static_cast<std::size_t>(e.booster - 1)].name + ")";
    else if (e.stage > 0) ev += " (" + std::to_string(e.stage) + ")";
    std::fprintf(out, "  %-8s %-26s %9.2f %10.3f %10.2f %11.2f %9.4f %9.4f %9.1f\n",
                 r.bodies[e.body].name.c_str(), ev.c_str(), p.t_s, p.altitude_m / 1e3, p.speed_mps,
                 p.inertial_speed_mps, p.latitude_deg, p.longitude_deg, p.downrange_km);
  }
  if (r.injection && r.orbit) {
    const FlightPoint& p = *r.injection;
    const OrbitalElements& el = *r.orbit;
    std::fprintf(out, "\n  injection: r = %.2f km, V = %.2f m/s (inertial %.2f), flight angle %.3f deg"
                      " (inertial %.3f) from the vertical\n",
                 p.r_m / 1e3, p.speed_mps, p.inertial_speed_mps, p.flight_angle_deg, p.inertial_flight_angle_deg);
    std::fprintf(out, "  orbit: a = %.2f km, e = %.5f, perigee %.1f km, apogee %.1f km, period %.2f min,"
                      " i = %.3f deg (paper formula %.3f deg)\n",
                 el.a_m / 1e3, el.e, (el.perigee_radius_m() - m.earth.radius_m) / 1e3,
                 (el.apogee_radius_m() - m.earth.radius_m) / 1e3, el.period_s(m.earth.mu_m3ps2) / 60.0,
                 rad_to_deg(el.i_rad),
                 rad_to_deg(inclination_from_azimuth_rad(deg_to_rad(m.azimuth_deg), deg_to_rad(m.site.latitude_deg))));
  }
  std::fprintf(out, "  %s\n", r.termination.c_str());
}

std::string json_text(const nlohmann::json& j) {
  return j.dump(2, ' ', false, json::error_handler_t::replace);
}

std::string json_text(const nlohmann::ordered_json& j) {
  return j.dump(2, ' ', false, json::error_handler_t::replace);
}

CaseFile load_case_or_default(const std::string& path) {
  return path.empty() ? load_default_case() : load_case_file(path);
}

void require_orbit(const Mission& m, const SimulationResult& r) {
  if (!r.reached_orbit) throw InputError(m.source, "vehicle", "does not reach orbit: " + r.termination);
}

}  // namespace ascendo::cli
