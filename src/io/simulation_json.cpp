#include "ascendo/io/simulation_json.hpp"

#include <algorithm>
#include <cmath>

#include "ascendo/core/angles.hpp"

namespace ascendo {

using nlohmann::json;

namespace {

double finite_or_zero(double v) { return std::isfinite(v) ? v : 0.0; }

json burnout_json(const FlightEvent* e) {
  return e ? json{{"t_s", e->at.t_s}, {"altitude_km", e->at.altitude_m / 1e3}, {"speed_mps", e->at.speed_mps},
                  {"inertial_speed_mps", e->at.inertial_speed_mps}}
           : json(nullptr);
}

json apogee_json(const FlightEvent* e) {
  return e ? json{{"t_s", e->at.t_s}, {"altitude_km", e->at.altitude_m / 1e3}} : json(nullptr);
}

json impact_json(const FlightPoint* p) {
  return p ? json{{"t_s", p->t_s}, {"latitude_deg", p->latitude_deg},
                  {"longitude_deg", p->longitude_deg}, {"downrange_km", p->downrange_km}}
           : json(nullptr);
}

json impact_json(const FlightEvent* e) { return impact_json(e ? &e->at : nullptr); }

// The unbound path of an escape: its elements and the speed left at infinity,
// v_inf^2 = C3 = v^2 - 2 mu / r = -mu / a.
json escape_json(const EarthModel& earth, const FlightPoint& inj, const OrbitalElements& el) {
  const double r = inj.x_eci.head<3>().norm(), v = inj.x_eci.segment<3>(3).norm();
  const double c3 = v * v - 2.0 * earth.mu_m3ps2 / r;
  return {{"e", el.e},
          {"a_km", el.a_m / 1e3},
          {"perigee_alt_km", (el.perigee_radius_m() - earth.radius_m) / 1e3},
          {"c3_km2ps2", c3 / 1e6},
          {"v_infinity_mps", std::sqrt(std::max(c3, 0.0))},
          {"inclination_deg", rad_to_deg(el.i_rad)}};
}

}  // namespace

json flight_point_json(const FlightPoint& p) {
  return {{"t_s", finite_or_zero(p.t_s)},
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

json orbital_elements_json(const EarthModel& earth, const OrbitalElements& el) {
  const bool bound = el.e < 1.0 && el.a_m > 0.0;
  return {{"a_km", el.a_m / 1e3},
          {"e", el.e},
          {"perigee_alt_km", (el.perigee_radius_m() - earth.radius_m) / 1e3},
          {"apogee_alt_km", bound ? json((el.apogee_radius_m() - earth.radius_m) / 1e3) : json(nullptr)},
          {"period_min", bound ? json(el.period_s(earth.mu_m3ps2) / 60.0) : json(nullptr)},
          {"inclination_deg", rad_to_deg(el.i_rad)},
          {"raan_deg", rad_to_deg(el.raan_rad)},
          {"arg_perigee_deg", rad_to_deg(el.arg_perigee_rad)},
          {"true_anomaly_deg", rad_to_deg(el.true_anomaly_rad)}};
}

json simulation_json(const Mission& m, const SimulationResult& r) {
  json j;
  j["case"] = m.name;
  j["azimuth_deg"] = m.azimuth_deg;
  j["outcome"] = to_string(r.outcome);
  j["reached_orbit"] = r.reached_orbit();
  j["termination"] = r.termination;
  if (const FlightEvent* q = r.max_q()) {
    j["max_q"] = {{"t_s", q->at.t_s}, {"q_pa", q->at.dynamic_pressure_pa},
                  {"altitude_km", q->at.altitude_m / 1e3}, {"speed_mps", q->at.speed_mps},
                  {"mach", q->at.mach}};
  } else {
    j["max_q"] = nullptr;
  }
  j["injection"] = r.injection ? flight_point_json(*r.injection) : json(nullptr);
  j["impact"] = impact_json(r.impact());
  j["end"] = r.bodies.empty() || r.bodies.front().samples.empty() ? json(nullptr)
                                                                    : flight_point_json(r.last_state());
  j["escape"] = r.outcome == FlightOutcome::kEscape && r.injection && r.orbit
                    ? escape_json(m.earth, *r.injection, *r.orbit)
                    : json(nullptr);
  // A case with a launch epoch: the inertial frame of the states and the RAAN is the
  // CIRS of lift-off, the Earth then turned by this angle (io/oem.hpp).
  if (m.earth.liftoff_rotation_angle_rad != 0.0)
    j["earth_rotation_angle_deg"] = rad_to_deg(m.earth.liftoff_rotation_angle_rad);
  if (r.reached_orbit() && r.orbit) {
    j["orbit"] = orbital_elements_json(m.earth, *r.orbit);
    j["orbit"]["paper_inclination_deg"] = rad_to_deg(inclination_from_azimuth_rad(
        deg_to_rad(m.azimuth_deg), deg_to_rad(m.site.latitude_deg)));
  } else {
    j["orbit"] = nullptr;
  }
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
    // A stage that never separated falls (or stays up) with the vehicle.
    s["impact"] = impact_json(body >= 0 ? r.find(EventKind::kImpact, body) : r.find(EventKind::kImpact, 0, k));
    // A stage with restarts: each cut-off and the re-ignition after its coast.
    if (!m.vehicle.stages[static_cast<std::size_t>(k - 1)].restart_cutoff_s.empty()) {
      json restarts = json::array();
      const FlightEvent* cut = nullptr;
      for (const FlightEvent& f : r.events) {
        if (f.body != 0 || f.stage != k) continue;
        if (f.kind == EventKind::kCutoff) cut = &f;
        if (f.kind == EventKind::kRestart && cut)
          restarts.push_back({{"cutoff", flight_point_json(cut->at)}, {"restart", flight_point_json(f.at)},
                              {"coast_s", f.at.t_s - cut->at.t_s}});
      }
      s["restarts"] = restarts;
    }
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
    s["burnout"] = burnout_json(r.find(EventKind::kBurnout, 0, 0, id));
    const int body = r.booster_body(id);
    s["apogee"] = apogee_json(body >= 0 ? r.find(EventKind::kApogee, body) : nullptr);
    s["impact"] = impact_json(body >= 0 ? r.find(EventKind::kImpact, body) : nullptr);
    boosters.push_back(s);
  }
  j["boosters"] = boosters;
  // Jettisoned masses: when and where each was dropped (only for vehicles with any).
  if (!m.vehicle.jettisons.empty()) {
    json drops = json::array();
    for (std::size_t e = 0; e < m.vehicle.jettisons.size(); ++e) {
      const Jettison& jt = m.vehicle.jettisons[e];
      json d{{"jettison", static_cast<int>(e) + 1}, {"name", jt.name}, {"mass_kg", jt.mass_kg}};
      const FlightEvent* ev = nullptr;
      for (const FlightEvent& f : r.events)
        if (f.kind == EventKind::kJettison && f.jettison == static_cast<int>(e) + 1) ev = &f;
      d["at"] = ev ? flight_point_json(ev->at) : json(nullptr);
      // A body with its own drag data is followed to the ground like a spent stage.
      d["followed"] = jt.followed();
      if (jt.followed()) {
        const int body = r.jettison_body(static_cast<int>(e) + 1);
        d["apogee"] = apogee_json(body >= 0 ? r.find(EventKind::kApogee, body) : nullptr);
        d["impact"] = impact_json(body >= 0 ? r.find(EventKind::kImpact, body) : nullptr);
      }
      drops.push_back(d);
    }
    j["jettisons"] = drops;
  }
  j["integrator"] = {{"steps", r.stats.steps}, {"rhs_evaluations", r.stats.rhs_evaluations},
                     {"segments", r.stats.segments}};
  return j;
}

json calibration_json(const KickCalibration& cal) {
  return {{"kick_angle_deg", cal.kick_angle_deg},
          {"target", {{"kind", to_string(cal.target.kind)}, {"value_km", cal.target.value_m / 1e3}}},
          {"achieved_km", cal.achieved_m / 1e3},
          {"error_m", cal.error_m},
          {"simulations", cal.simulations},
          {"converged", cal.converged},
          {"failure", cal.failure},
          {"injection", flight_point_json(cal.injection)}};
}

}  // namespace ascendo
