#include "report.hpp"

#include <algorithm>
#include <cmath>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"

namespace ascendo::cli {

using nlohmann::json;

// The documents themselves are built by the library (ascendo/io/simulation_json.hpp).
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
  if (r.injection) {
    const FlightPoint& p = *r.injection;
    std::fprintf(out, "\n  %s: r = %.2f km, V = %.2f m/s (inertial %.2f), flight angle %.3f deg"
                      " (inertial %.3f) from the vertical\n",
                 r.reached_orbit() ? "injection" : "last burnout", p.r_m / 1e3, p.speed_mps, p.inertial_speed_mps, p.flight_angle_deg, p.inertial_flight_angle_deg);
  }
  if (r.reached_orbit() && r.orbit) {
    const OrbitalElements& el = *r.orbit;
    std::fprintf(out, "  orbit: a = %.2f km, e = %.5f, perigee %.1f km, apogee %.1f km, period %.2f min,"
                      " i = %.3f deg (paper formula %.3f deg)\n",
                 el.a_m / 1e3, el.e, (el.perigee_radius_m() - m.earth.radius_m) / 1e3,
                 (el.apogee_radius_m() - m.earth.radius_m) / 1e3, el.period_s(m.earth.mu_m3ps2) / 60.0,
                 rad_to_deg(el.i_rad),
                 rad_to_deg(inclination_from_azimuth_rad(deg_to_rad(m.azimuth_deg), deg_to_rad(m.site.latitude_deg))));
  }
  if (r.outcome == FlightOutcome::kEscape && r.orbit) {
    const FlightPoint& p = *r.injection;
    const double c3 = p.inertial_speed_mps * p.inertial_speed_mps - 2.0 * m.earth.mu_m3ps2 / p.r_m;
    std::fprintf(out, "  escape: hyperbolic, e = %.5f, perigee %.1f km, v_infinity %.1f m/s\n", r.orbit->e,
                 (r.orbit->perigee_radius_m() - m.earth.radius_m) / 1e3, std::sqrt(std::max(c3, 0.0)));
  }
  if (const FlightPoint* p = r.impact()) {
    std::fprintf(out, "  impact of the vehicle: t = %.2f s at %.4f N %.4f E, %.1f km downrange\n", p->t_s,
                 p->latitude_deg, p->longitude_deg, p->downrange_km);
  } else if (r.outcome == FlightOutcome::kMaxSteps || r.outcome == FlightOutcome::kMaxCoast) {
    const FlightPoint& p = r.last_state();
    std::fprintf(out, "  last state: t = %.2f s, h = %.3f km, V = %.2f m/s, %.4f N %.4f E\n", p.t_s,
                 p.altitude_m / 1e3, p.speed_mps, p.latitude_deg, p.longitude_deg);
  }
  std::fprintf(out, "\n  outcome: %s: %s\n", to_string(r.outcome), r.termination.c_str());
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

}  // namespace ascendo::cli
