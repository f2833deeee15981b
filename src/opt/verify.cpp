// Judging the re-flight of an optimised ascent (opt/verify.hpp).
#include "ascendo/opt/verify.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <cstdio>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"

namespace ascendo::opt {
namespace {

constexpr const char* kWhere = "reflight tolerances";

ReflightCheckItem item(const char* name, double target, double reflown, double tolerance,
                       bool angle = false) {
  ReflightCheckItem c;
  c.name = name;
  c.target = target;
  c.reflown = reflown;
  double d = reflown - target;
  if (angle && std::isfinite(d)) {  // the short way round
    d = std::remainder(d, 360.0);
    if (d == -180.0) d = 180.0;
  }
  c.difference = d;
  c.tolerance = tolerance;
  c.passed = std::isfinite(d) && std::fabs(d) <= tolerance;
  return c;
}

}  // namespace

void ReflightTolerances::validate() const {
  const auto need = [](double v, const char* key) {
    if (!(std::isfinite(v) && v > 0.0)) throw InputError(kWhere, key, "must be finite and positive");
  };
  need(radius_m, "radius_m");
  need(speed_mps, "speed_mps");
  need(flight_angle_deg, "flight_angle_deg");
  need(altitude_m, "altitude_m");
  need(eccentricity, "eccentricity");
  need(angle_deg, "angle_deg");
  need(arg_perigee_deg, "arg_perigee_deg");
  need(angle_of_attack_deg, "angle_of_attack_deg");
  need(path_relative, "path_relative");
  need(turn_rate_dps, "turn_rate_dps");
}

void ReflightTolerances::set(const std::string& key, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    throw InputError(kWhere, key, "a tolerance must be finite and positive");
  if (key == "r_km") radius_m = value * 1e3;
  else if (key == "v_mps") speed_mps = value;
  else if (key == "gamma_deg") flight_angle_deg = value;
  else if (key == "alt_km") altitude_m = value * 1e3;
  else if (key == "e") eccentricity = value;
  else if (key == "angle_deg") angle_deg = value;
  else if (key == "argp_deg") arg_perigee_deg = value;
  else if (key == "aoa_deg") angle_of_attack_deg = value;
  else if (key == "q_rel") path_relative = value;
  else if (key == "rate_dps") turn_rate_dps = value;
  else throw InputError(kWhere, key, std::string("unknown tolerance (") + kReflightToleranceKeys + ")");
}

bool ReflightCheck::passed() const {
  if (checks.empty()) return false;
  for (const ReflightCheckItem& c : checks)
    if (!c.passed) return false;
  return true;
}

std::string ReflightCheck::failures() const {
  std::string s;
  char buf[256];
  for (const ReflightCheckItem& c : checks) {
    if (c.passed) continue;
    std::snprintf(buf, sizeof buf, "%s%s: re-flown %.6g, target %.6g, difference %.4g exceeds %.4g",
                  s.empty() ? "" : "; ", c.name.c_str(), c.reflown, c.target, c.difference, c.tolerance);
    s += buf;
  }
  if (checks.empty()) s = "nothing was checked";
  return s;
}

const char* verified_status(const SolveResult& result, const ReflightCheck& check) {
  if (result.solved() && !check.passed()) return "reflight_mismatch";
  return to_string(result.status);
}

bool PathLimitCheck::passed() const {
  for (const PathLimitCheckItem& c : checks)
    if (!c.passed) return false;
  return true;
}

std::string PathLimitCheck::failures() const {
  std::string s;
  char buf[320];
  for (const PathLimitCheckItem& c : checks) {
    if (c.passed) continue;
    std::snprintf(buf, sizeof buf, "%s%s: re-flown %.6g at t = %.2f s (%s %d, stage %d), limit %.6g, excess %.4g exceeds %.4g",
                  s.empty() ? "" : "; ", c.name.c_str(), c.reflown, c.t_s, c.coast ? "coast before burn" : "burn", c.burn,
                  c.stage, c.limit, c.excess, c.tolerance);
    s += buf;
  }
  return s;
}

double turn_rate_dps(const Vec3<double>& a, const Vec3<double>& b, double dt_s) {
  return dt_s > 0.0 ? std::atan2(a.cross(b).norm(), a.dot(b)) / dt_s * kDegPerRad : 0.0;
}

TurnRate reflown_turn_rate(const Resimulation& reflight) {
  TurnRate out;
  const ReflownAttitude* last = nullptr;  // the last sample measured from
  for (const ReflownAttitude& a : reflight.attitude) {
    if (!last || a.burn != last->burn) {
      last = &a;
      continue;
    }
    const double dt = a.t_s - last->t_s;
    if (!(dt >= 1e-3)) continue;
    const double rate = turn_rate_dps(last->thrust_dir_eci, a.thrust_dir_eci, dt);
    if (rate > out.max_dps) out = {rate, a.t_s, a.burn};
    last = &a;
  }
  return out;
}

PathLimitCheck verify_path_limits(const AscentPathLimits& lim, const Resimulation& reflight,
                                  const ReflightTolerances& tol) {
  tol.validate();
  lim.validate();
  PathLimitCheck out;
  const PathExtremes& e = reflight.path;
  const auto stage_of = [&e](int burn) {
    for (const PhaseExtremes& p : e.phases)
      if (!p.coast && p.burn == burn) return p.stage;
    return 0;
  };
  const auto at = [](PathLimitCheckItem& c, const PhaseExtremes* p, double t) {
    c.t_s = t;
    if (!p) return;
    c.burn = p->burn;
    c.stage = p->stage;
    c.coast = p->coast;
  };
  if (lim.max_dynamic_pressure_pa > 0.0) {
    PathLimitCheckItem c;
    c.name = "q_kpa";
    c.limit = lim.max_dynamic_pressure_pa / 1e3;
    c.reflown = e.max_dynamic_pressure_pa / 1e3;
    c.tolerance = tol.path_relative * c.limit;
    const PhaseExtremes* p = e.where_max_q();
    at(c, p, p ? p->max_q_t_s : 0.0);
    out.checks.push_back(c);
  }
  if (lim.max_q_alpha_pa_rad > 0.0) {
    PathLimitCheckItem c;
    c.name = "q_alpha_kpa_deg";
    c.limit = lim.max_q_alpha_pa_rad / 1e3 * kDegPerRad;
    c.reflown = e.max_q_alpha_pa_rad / 1e3 * kDegPerRad;
    c.tolerance = tol.path_relative * c.limit;
    const PhaseExtremes* p = e.where_max_q_alpha();
    at(c, p, p ? p->max_q_alpha_t_s : 0.0);
    out.checks.push_back(c);
  }
  if (lim.max_angle_of_attack_deg > 0.0) {
    // The bound as the program imposes it: cos α <= w cos α_max − (1 − w), w = 1 − exp(−q/q_fade).
    PathLimitCheckItem c;
    c.name = "angle_of_attack_deg";
    c.limit = lim.max_angle_of_attack_deg;
    c.excess = -HUGE_VAL;
    c.tolerance = tol.angle_of_attack_deg;
    const double cos_max = std::cos(lim.max_angle_of_attack_deg * kRadPerDeg);
    for (const ReflownAttitude& a : reflight.attitude) {
      const int stage = stage_of(a.burn);
      if (!lim.bounds_aoa_of_stage(stage)) continue;
      double bound = lim.max_angle_of_attack_deg;
      if (lim.aoa_fade_q_pa > 0.0) {
        const double w = 1.0 - std::exp(-a.dynamic_pressure_pa / lim.aoa_fade_q_pa);
        bound = std::acos(std::clamp(w * cos_max - (1.0 - w), -1.0, 1.0)) * kDegPerRad;
      }
      const double x = a.angle_of_attack_deg - bound;
      if (x > c.excess) {
        c.excess = x;
        c.limit = bound;
        c.reflown = a.angle_of_attack_deg;
        c.t_s = a.t_s;
        c.burn = a.burn;
        c.stage = stage;
      }
    }
    if (c.excess == -HUGE_VAL) c.excess = c.reflown - c.limit;  // no bounded sample
    out.checks.push_back(c);
  }
  if (lim.max_pitch_rate_dps > 0.0) {
    PathLimitCheckItem c;
    c.name = "turn_rate_dps";
    c.limit = lim.max_pitch_rate_dps;
    c.tolerance = tol.turn_rate_dps;
    const TurnRate r = reflown_turn_rate(reflight);
    c.reflown = r.max_dps;
    c.t_s = r.t_s;
    c.burn = r.burn;
    c.stage = stage_of(r.burn);
    out.checks.push_back(c);
  }
  for (PathLimitCheckItem& c : out.checks) {
    if (c.name != "angle_of_attack_deg") c.excess = c.reflown - c.limit;
    c.passed = std::isfinite(c.excess) && c.excess <= c.tolerance;
  }
  return out;
}

ReflightCheck verify_reflight(const InjectionTarget& target, const FlightPoint& reflown,
                              const ReflightTolerances& tol) {
  tol.validate();
  ReflightCheck out;
  out.checks.push_back(item("r_km", target.radius_m / 1e3, reflown.r_m / 1e3, tol.radius_m / 1e3));
  if (target.frame == VelocityFrameKind::kInertial) {
    out.checks.push_back(item("inertial_speed_mps", target.speed_mps, reflown.inertial_speed_mps, tol.speed_mps));
    out.checks.push_back(item("inertial_flight_angle_deg", target.flight_angle_deg,
                              reflown.inertial_flight_angle_deg, tol.flight_angle_deg));
  } else {
    out.checks.push_back(item("speed_mps", target.speed_mps, reflown.speed_mps, tol.speed_mps));
    out.checks.push_back(item("flight_angle_deg", target.flight_angle_deg, reflown.flight_angle_deg,
                              tol.flight_angle_deg));
  }
  return out;
}

ReflightCheckItem reached_orbit_check(const SimulationResult& reflight) {
  return item("reached_orbit", 1.0, reflight.reached_orbit() ? 1.0 : 0.0, 0.0);
}

ReflightCheck verify_reflight(const OrbitTarget& target, const EarthModel& earth,
                              const OrbitalElements& el, const ReflightTolerances& tol) {
  tol.validate();
  if (target.empty()) throw InputError("orbit target", "", "no element is requested");
  const double Re = earth.radius_m;
  const double hp_km = (el.perigee_radius_m() - Re) / 1e3;
  // A hyperbolic re-flight has no apogee.
  const double ha_km = el.e < 1.0 ? (el.apogee_radius_m() - Re) / 1e3 : HUGE_VAL;
  const double alt_km = tol.altitude_m / 1e3;
  ReflightCheck out;
  auto& c = out.checks;
  // Whatever the elements asked for, the re-flown orbit must be one: bound (e < 1) with
  // its perigee above the same floor the targets are validated against. A target that
  // leaves the perigee free (a alone, an apogee alone, plane elements) is otherwise met
  // by a trajectory that falls back into the atmosphere.
  {
    ReflightCheckItem floor;
    floor.name = "perigee_floor_alt_km";
    floor.target = OrbitTarget::kMinimumPerigeeAltitude_m / 1e3;
    floor.reflown = hp_km;
    floor.difference = hp_km - floor.target;
    floor.tolerance = 0.0;
    floor.passed = std::isfinite(hp_km) && el.e < 1.0 && floor.difference >= 0.0;
    c.push_back(floor);
  }
  if (target.circular_altitude_m) {
    c.push_back(item("perigee_alt_km", *target.circular_altitude_m / 1e3, hp_km, alt_km));
    c.push_back(item("apogee_alt_km", *target.circular_altitude_m / 1e3, ha_km, alt_km));
  }
  if (target.semi_major_axis_m) c.push_back(item("a_km", *target.semi_major_axis_m / 1e3, el.a_m / 1e3, alt_km));
  if (target.eccentricity) c.push_back(item("e", *target.eccentricity, el.e, tol.eccentricity));
  if (target.perigee_altitude_m) c.push_back(item("perigee_alt_km", *target.perigee_altitude_m / 1e3, hp_km, alt_km));
  if (target.apogee_altitude_m) c.push_back(item("apogee_alt_km", *target.apogee_altitude_m / 1e3, ha_km, alt_km));
  if (target.inclination_deg)
    c.push_back(item("inclination_deg", *target.inclination_deg, rad_to_deg(el.i_rad), tol.angle_deg));
  if (target.raan_deg) c.push_back(item("raan_deg", *target.raan_deg, rad_to_deg(el.raan_rad), tol.angle_deg, true));
  if (target.arg_perigee_deg)
    c.push_back(item("arg_perigee_deg", *target.arg_perigee_deg, rad_to_deg(el.arg_perigee_rad),
                     tol.arg_perigee_deg, true));
  return out;
}

}  // namespace ascendo::opt
