// The optimiser fed and checked by the forward simulator (opt/from_simulation.hpp).
#include "ascendo/opt/from_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/frames.hpp"

namespace ascendo::opt {
namespace {

Eigen::VectorXd relative_direction(const EarthModel& earth, const Vec7<double>& x) {
  const Vec3<double> r = x.head<3>();
  const Vec3<double> v_rel = relative_velocity(earth, r, Vec3<double>(x.segment<3>(3)));
  const double n = v_rel.norm();
  return n > 0.0 ? Eigen::VectorXd(v_rel / n) : Eigen::VectorXd(r.normalized());
}

void check_representable(const Mission& m) {
  if (m.staging.separation_offset_s != 0.0)
    throw InputError(m.source, "staging.separation_offset_s",
                     "the optimiser flies back-to-back burns; the offset must be 0");
}

// Where the simulator hands the thrust direction to a steering law: the end of the
// kick, of the vertical rise if there is no kick, or lift-off (the paper's start
// with a small initial speed and flight angle) if there is neither.
const FlightEvent* handover(const Mission& m, const SimulationResult& r) {
  if (m.pitch.kick_duration_s > 0.0) return r.find(EventKind::kEndOfKick);
  if (m.pitch.rise_duration_s > 0.0) return r.find(EventKind::kEndOfRise);
  return r.find(EventKind::kLiftoff);
}

}  // namespace

Mission steered_mission(const Mission& mission, SteerFrom steer_from) {
  Mission m = mission;
  if (steer_from == SteerFrom::kLiftoff) {
    m.pitch.rise_duration_s = 0.0;
    m.pitch.kick_duration_s = 0.0;
    m.pitch.initial_speed_mps = 0.0;
    m.pitch.initial_flight_angle_deg = 0.0;
  }
  return m;
}

namespace {

// The gravity turn of `mission` (whatever table the case flies), sampled every
// `step_s`, spent stages not propagated.
SimulationResult fly_gravity_turn(const Mission& mission, const SimOptions& sim, double step_s) {
  SimOptions o = sim;
  o.output_step_s = step_s;
  o.propagate_stages = false;
  Mission turn = mission;
  turn.steering_table.reset();
  return simulate(turn, o);
}

// Where the program starts on the mission's own gravity turn `gt`; throws InputError
// where the flight does not get there or the steering plane is undefined there.
ProgramStart program_start(const Mission& mission, const SimulationResult& gt, SteerFrom steer_from) {
  const FlightEvent* from = steer_from == SteerFrom::kLiftoff ? gt.find(EventKind::kLiftoff) : handover(mission, gt);
  if (!from)
    throw InputError(mission.source, "vehicle",
                     "the gravity turn does not reach the end of the last burn: " + gt.termination);
  const double first_end_s = mission.vehicle.burn_phases().front().end_s;
  if (!(from->at.t_s < first_end_s))
    throw InputError(mission.source, "pitch_program",
                     "the vertical rise and kick must end within the first burn phase (before " +
                         std::to_string(first_end_s) + " s, the first booster event)");
  // From the kick, the no-yaw constraint needs the vertical plane of the relative
  // velocity (the lift-off start measures it from the launch azimuth instead).
  if (steer_from == SteerFrom::kKick && !(from->at.speed_mps > 0.0 && from->at.flight_angle_deg > 1e-6))
    throw InputError(mission.source, "pitch_program",
                     "the vehicle climbs vertically where the optimisation starts (end of the "
                     "pitch kick): the steering plane is undefined; give a kick or an initial "
                     "flight angle, or steer from lift-off");
  ProgramStart start;
  start.time_s = from->at.t_s;
  start.state = from->at.x_eci;
  return start;
}

// The samples of every burn phase (and coast) of the gravity turn `gt` from `start`
// on as the guess; returns why not (empty when it made one).
std::string gravity_turn_guess(const Mission& mission, const SimulationResult& gt, const ProgramStart& start,
                               AscentGuess& guess, FlightPoint& injection) {
  const std::size_t n = mission.vehicle.stages.size();
  const std::vector<BurnPhase> phases = mission.vehicle.burn_phases();
  const std::size_t nb = phases.size();
  if (!gt.injection || gt.find(EventKind::kBurnout, 0, static_cast<int>(n)) == nullptr || gt.burns.size() != nb ||
      gt.bodies.empty())
    return gt.termination.empty() ? std::string("no injection") : gt.termination;
  injection = *gt.injection;
  guess = AscentGuess{};
  const auto& samples = gt.bodies.front().samples;
  for (std::size_t k = 0; k < nb; ++k) {
    const BurnRecord& br = gt.burns[k];
    const double first_t = k == 0 ? start.time_s : br.begin.t_s;
    const Vec7<double> first_x = k == 0 ? start.state : br.begin.x_eci;
    const FlightPoint& last = br.end;
    PhaseGuess pg;
    auto push = [&](double t, const Vec7<double>& x) {
      pg.time_s.push_back(t);
      pg.state.push_back(x);
      pg.control.push_back(relative_direction(mission.earth, x));
    };
    push(first_t, first_x);
    const double eps = 1e-9 * std::max(1.0, last.t_s);
    for (const FlightPoint& p : samples)
      if (p.t_s > first_t + eps && p.t_s < last.t_s - eps) push(p.t_s, p.x_eci);
    push(last.t_s, last.x_eci);
    guess.phases.push_back(std::move(pg));
    // An unpowered coast before this burn, without control: after a staging
    // (StagingPlan::coast_before_s of its stage) from the previous separation, before a
    // restart (BurnPhase::coast_before_s) from the cut-off that ended the previous phase.
    const FlightPoint* coast_from = nullptr;
    const int sn = br.stage;
    const bool starts_stage = k > 0 && gt.burns[k - 1].stage != sn;
    if (starts_stage && mission.staging.coast_before(static_cast<std::size_t>(sn - 1)) > 0.0) {
      const FlightEvent* sep = gt.find(EventKind::kSeparation, 0, sn - 1);
      ASCENDO_CHECK(sep, "a simulated coast without the separation before it");
      coast_from = &sep->at;
    }
    if (k > 0 && phases[k].coast_before_s > 0.0) coast_from = &gt.burns[k - 1].end;
    if (coast_from) {
      PhaseGuess cg;
      auto push_coast = [&](const FlightPoint& p) {
        cg.time_s.push_back(p.t_s);
        cg.state.push_back(p.x_eci);
        cg.control.push_back(Eigen::VectorXd(0));
      };
      push_coast(*coast_from);
      for (const FlightPoint& p : samples)
        if (p.t_s > coast_from->t_s + eps && p.t_s < br.begin.t_s - eps) push_coast(p);
      push_coast(br.begin);
      guess.coasts.resize(nb);
      guess.coasts[k] = std::move(cg);
    }
  }
  return {};
}

bool has_event_jettisons(const Vehicle& v) {
  return std::any_of(v.jettisons.begin(), v.jettisons.end(),
                     [](const Jettison& j) { return j.trigger != Jettison::Trigger::kTime; });
}

// A trigger the flight did not meet: its case key and why.
struct MissedTrigger {
  std::string key, problem;
};

// Where the flight `r` of `mission` met each altitude-, pressure- or heat-flux-triggered
// jettison (the simulator's own events); `missed` set when it did not meet one.
std::vector<JettisonTiming> event_jettison_timings(const Mission& mission, const SimulationResult& r,
                                                   std::optional<MissedTrigger>& missed) {
  std::vector<JettisonTiming> out;
  missed.reset();
  const Vehicle& veh = mission.vehicle;
  for (std::size_t e = 0; e < veh.jettisons.size(); ++e) {
    const Jettison& j = veh.jettisons[e];
    if (j.trigger == Jettison::Trigger::kTime) continue;
    const auto it = std::find_if(r.events.begin(), r.events.end(), [e](const FlightEvent& f) {
      return f.kind == EventKind::kJettison && f.body == 0 && f.jettison == static_cast<int>(e) + 1;
    });
    if (it == r.events.end()) {
      const char* what = j.trigger == Jettison::Trigger::kAltitude ? "climbs through this altitude"
                         : j.trigger == Jettison::Trigger::kHeatFluxBelow
                             ? "sees the free-molecular heat flux fall through this value"
                             : "sees the dynamic pressure fall through this value";
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "the gravity turn the optimiser starts from never %s (%s): the optimiser drops the mass where "
                    "that flight meets the trigger",
                    what, r.termination.empty() ? "it reaches injection without" : r.termination.c_str());
      missed = MissedTrigger{"vehicle.jettison[" + std::to_string(e) + "]." + Jettison::key_of(j.trigger), buf};
      return {};
    }
    double ignition_s = 0.0;  // stage 1: lift-off
    if (it->stage > 1) {
      const FlightEvent* ig = r.find(EventKind::kIgnition, 0, it->stage);
      ASCENDO_CHECK(ig, "a jettison in a stage without its ignition event");
      ignition_s = ig->at.t_s;
    }
    out.push_back({static_cast<int>(e), it->stage, it->at.t_s - ignition_s, it->at.t_s});
  }
  return out;
}

// event_jettison_timings, throwing InputError (file, key, what) when a trigger is missed.
std::vector<JettisonTiming> met_event_jettisons(const Mission& mission, const SimulationResult& r) {
  std::optional<MissedTrigger> missed;
  std::vector<JettisonTiming> t = event_jettison_timings(mission, r, missed);
  if (missed) throw InputError(mission.source, missed->key, missed->problem);
  return t;
}

// The samples of the gravity turn `gt` as the guess, its event jettisons dropped at
// the times it met them (ProgramStart::event_jettisons, set here): the program's phases.
std::string event_cut_guess(const Mission& mission, const SimOptions& sim, double step_s, const SimulationResult& gt,
                            SimulatedStart& out) {
  if (!has_event_jettisons(mission.vehicle))
    return gravity_turn_guess(mission, gt, out.start, out.guess, out.guess_injection);
  std::optional<MissedTrigger> missed;
  out.start.event_jettisons = event_jettison_timings(mission, gt, missed);
  if (missed) return missed->problem;
  Mission timed = mission;
  timed.vehicle = with_timed_jettisons(mission.vehicle, out.start.event_jettisons);
  return gravity_turn_guess(timed, fly_gravity_turn(timed, sim, step_s), out.start, out.guess, out.guess_injection);
}

}  // namespace

const char* to_string(GuessFrom g) {
  switch (g) {
    case GuessFrom::kGravityTurn: return "gravity-turn";
    case GuessFrom::kInterpolate: return "interpolate";
    case GuessFrom::kAuto: return "auto";
  }
  return "unknown";
}

GuessFrom guess_from_string(const std::string& s, const std::string& file, const std::string& key) {
  for (GuessFrom g : {GuessFrom::kGravityTurn, GuessFrom::kInterpolate, GuessFrom::kAuto})
    if (s == to_string(g)) return g;
  throw InputError(file, key, "expected gravity-turn, interpolate or auto, got '" + s + "'");
}

void GuessSettings::validate() const {
  const char* f = "guess settings";
  if (!(sample_step_s > 0.0 && std::isfinite(sample_step_s))) throw InputError(f, "sample_step_s", "must be positive");
  if (pitch) {
    if (!(std::isfinite(pitch->rise_duration_s) && pitch->rise_duration_s >= 0.0))
      throw InputError(f, "pitch.rise_duration_s", "must be finite and not negative");
    if (!(std::isfinite(pitch->kick_angle_deg) && std::fabs(pitch->kick_angle_deg) < 90.0))
      throw InputError(f, "pitch.kick_angle_deg", "must lie in (-90, 90) deg");
    if (!(std::isfinite(pitch->kick_duration_s) && pitch->kick_duration_s >= 0.0))
      throw InputError(f, "pitch.kick_duration_s", "must be finite and not negative");
  }
}

GuessTarget guess_target(const EarthModel& earth, const std::optional<InjectionTarget>& injection,
                         const OrbitTarget& orbit) {
  GuessTarget g;
  if (injection) {
    g.radius_m = injection->radius_m;
    g.speed_mps = injection->speed_mps;
    g.flight_angle_deg = injection->flight_angle_deg;
    g.earth_relative = injection->frame == VelocityFrameKind::kEarthRelative;
    return g;
  }
  const double Re = earth.radius_m, mu = earth.mu_m3ps2;
  const std::optional<double> rp = orbit.implied_perigee_radius_m(earth);
  std::optional<double> a = orbit.semi_major_axis_m;
  if (orbit.circular_altitude_m) a = Re + *orbit.circular_altitude_m;
  if (!a && orbit.perigee_altitude_m && orbit.apogee_altitude_m)
    a = Re + 0.5 * (*orbit.perigee_altitude_m + *orbit.apogee_altitude_m);
  if (!a && rp && orbit.eccentricity && *orbit.eccentricity < 1.0) a = *rp / (1.0 - *orbit.eccentricity);
  g.radius_m = rp ? *rp : a ? *a : orbit.apogee_altitude_m ? Re + *orbit.apogee_altitude_m : Re + 200e3;
  g.speed_mps = a && *a > 0.5 * g.radius_m ? std::sqrt(mu * (2.0 / g.radius_m - 1.0 / *a)) : std::sqrt(mu / g.radius_m);
  g.flight_angle_deg = 90.0;
  g.inclination_deg = orbit.inclination_deg;
  return g;
}

namespace {

// One sample of the interpolated flight: time, mass, ideal Δv spent since the start.
struct ProfileSample {
  double t_s, mass_kg, dv_mps;
  std::size_t span;
  double thrust_accel_mps2;  ///< thrust / mass (0 in a coast)
};

// The radius, downrange angle, relative speed and angle from the vertical of the
// kinematic profile at every sample.
struct Profile {
  std::vector<double> r, theta, speed, angle;
};

// A start slower than this relative to the Earth is on the pad.
constexpr double kPadSpeedMps = 1e-6;

// The flight angle's share of its change a0 -> a1 after the fraction f of the Δv. From
// the pad, f^q (q < 1 turns early, q > 1 late). After the kick, 1 − (1 − f)^q: its slope
// at f = 0 is finite, so the angle leaves the kick's value as slowly as a zero-lift
// turn does (q > 1 turns early); on the paper case's optimum the angle against the Δv
// spent follows it with q ≈ 2.3 (6.1° against 6.5° at 30 s, 54.5° against 52.4° at
// the end of stage 1), where f^q, fitted to the same radius, is at 25° 5 s after the kick.
double angle_share(double f, double q, bool after_kick) {
  return after_kick ? 1.0 - std::pow(1.0 - f, q) : std::pow(f, q);
}

// The speed follows the thrust less gravity along the profile's angle (the losses
// of the climb), and the difference to the target speed is spread over the Δv.
Profile integrate_profile(const std::vector<ProfileSample>& s, double dv_total, double mu, double r0, double v0,
                          double a0, double v1, double a1, double q, bool after_kick) {
  Profile p;
  const std::size_t n = s.size();
  p.r.resize(n);
  p.theta.resize(n);
  p.speed.resize(n);
  p.angle.resize(n);
  std::vector<double> frac(n);
  for (std::size_t i = 0; i < n; ++i) {
    frac[i] = dv_total > 0.0 ? std::clamp(s[i].dv_mps / dv_total, 0.0, 1.0) : 1.0;
    p.angle[i] = a0 + (a1 - a0) * angle_share(frac[i], q, after_kick);
  }
  // The climb's speed with the radius of the previous pass (a first pass on r0).
  const auto speeds = [&](const std::vector<double>& r) {
    p.speed[0] = v0;
    for (std::size_t i = 1; i < n; ++i) {
      const double dt = s[i].t_s - s[i - 1].t_s;
      const double g0 = mu / (r[i - 1] * r[i - 1]) * std::cos(p.angle[i - 1]);
      const double g1 = mu / (r[i] * r[i]) * std::cos(p.angle[i]);
      p.speed[i] = p.speed[i - 1] + 0.5 * dt * (s[i - 1].thrust_accel_mps2 + s[i].thrust_accel_mps2 - g0 - g1);
    }
    const double miss = v1 - p.speed[n - 1];
    for (std::size_t i = 0; i < n; ++i) p.speed[i] = std::max(0.0, p.speed[i] + miss * frac[i]);
  };
  p.r.assign(n, r0);
  for (int pass = 0; pass < 2; ++pass) {
    speeds(p.r);
    p.r[0] = r0;
    p.theta[0] = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
      const double dt = s[i].t_s - s[i - 1].t_s;
      const double vr0 = p.speed[i - 1] * std::cos(p.angle[i - 1]), vr1 = p.speed[i] * std::cos(p.angle[i]);
      p.r[i] = std::max(0.5 * r0, p.r[i - 1] + 0.5 * dt * (vr0 + vr1));
      const double w0 = p.speed[i - 1] * std::sin(p.angle[i - 1]) / p.r[i - 1];
      const double w1 = p.speed[i] * std::sin(p.angle[i]) / p.r[i];
      p.theta[i] = p.theta[i - 1] + 0.5 * dt * (w0 + w1);
    }
  }
  return p;
}

}  // namespace

AscentGuess interpolated_guess(const Mission& mission, const ProgramOptions& program, const ProgramStart& start,
                               const GuessTarget& target, double sample_step_s) {
  const std::string& f = mission.source;
  if (!(sample_step_s > 0.0 && std::isfinite(sample_step_s))) throw InputError(f, "sample_step_s", "must be positive");
  const EarthModel& E = mission.earth;
  if (!(std::isfinite(target.radius_m) && target.radius_m > 0.0 && std::isfinite(target.speed_mps) &&
        target.speed_mps > 0.0 && std::isfinite(target.flight_angle_deg)))
    throw InputError(f, "target", "the guess needs a finite target radius, speed and flight angle");
  const std::vector<ProgramBurn> burns = program_burns(mission, program, start.time_s, start.event_jettisons);
  // The nominal timeline: coasts (a free coast at the mission's value, else a quarter
  // of its bound, at most 60 s), then the burn.
  struct Span {
    double t0, t1;
    bool coast;
  };
  std::vector<Span> spans;
  double t = start.time_s;
  for (const ProgramBurn& b : burns) {
    if (b.coast_max_s > 0.0) {
      const double given = mission.staging.coast_before(static_cast<std::size_t>(b.stage - 1));
      const double c = given > 0.0 ? std::min(given, b.coast_max_s) : std::min(0.25 * b.coast_max_s, 60.0);
      spans.push_back({t, t + c, true});
      t += c;
    }
    if (!(b.nominal_duration_s > 0.0))
      throw InputError(f, "pitch_program", "the start lies after the end of the first burn phase");
    spans.push_back({t, t + b.nominal_duration_s, false});
    t += b.nominal_duration_s;
  }
  // Mass and ideal Δv at the samples of every span.
  std::vector<ProfileSample> samples;
  double m = start.state(6), dv = 0.0;
  std::size_t burn = 0;
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const Span& sp = spans[k];
    const int n = std::max(2, static_cast<int>(std::ceil((sp.t1 - sp.t0) / sample_step_s - 1e-9)) + 1);
    const ProgramBurn* b = sp.coast ? nullptr : &burns[burn];
    // Thrust and mass flow as the engine gives them: constant, or a throttle schedule's,
    // linear in time within a phase, so the trapezoid integrates its mass exactly.
    const bool scheduled = b && !b->engine.throttle.empty();
    double t_prev = sp.t0, thrust_prev = b ? b->thrust_N : 0.0, mdot_prev = b ? b->mass_flow_kgps : 0.0;
    if (scheduled) b->engine.vacuum_thrust_at(t_prev - b->ignition_time_s, thrust_prev, mdot_prev);
    const double m0 = m;
    double m_prev = m, dv_prev = dv;
    for (int j = 0; j < n; ++j) {
      const double tj = j + 1 == n ? sp.t1 : sp.t0 + (sp.t1 - sp.t0) * j / (n - 1);
      double mj = m0, dvj = dv, thrust = 0.0, mdot = 0.0;
      if (scheduled) {
        b->engine.vacuum_thrust_at(tj - b->ignition_time_s, thrust, mdot);
        mj = m_prev - 0.5 * (mdot_prev + mdot) * (tj - t_prev);
        if (!(mj > 0.0)) throw InputError(f, "vehicle", "a burn phase burns more than the vehicle's mass");
        dvj = dv_prev + (thrust_prev + thrust) / (mdot_prev + mdot) * std::log(m_prev / mj);
      } else if (b) {
        thrust = b->thrust_N;
        mj = m0 - b->mass_flow_kgps * (tj - sp.t0);
        if (!(mj > 0.0)) throw InputError(f, "vehicle", "a burn phase burns more than the vehicle's mass");
        dvj = dv + b->thrust_N / b->mass_flow_kgps * std::log(m0 / mj);
      }
      samples.push_back({tj, mj, dvj, k, b ? thrust / mj : 0.0});
      t_prev = tj;
      thrust_prev = thrust;
      mdot_prev = mdot;
      m_prev = mj;
      dv_prev = dvj;
    }
    m = samples.back().mass_kg;
    dv = samples.back().dv_mps;
    if (b) {
      m -= b->dropped_kg;
      ++burn;
    }
  }
  const double dv_total = dv;

  // The launch frame (ECEF at the start): up, and the ground track's direction.
  const Vec3<double> p0 = rotate_eci_to_ecef(E, start.time_s, Vec3<double>(start.state.head<3>()));
  const PosVel<double> pv0 = eci_to_ecef(E, start.time_s, PosVel<double>{start.state.head<3>(), start.state.segment<3>(3)});
  const double r0 = p0.norm();
  const Vec3<double> up0 = p0 / r0;
  Vec3<double> east0 = Vec3<double>::UnitZ().cross(up0);
  if (east0.norm() < 1e-9) east0 = Vec3<double>::UnitY();
  east0.normalize();
  const Vec3<double> north0 = up0.cross(east0);
  const double lat0 = std::asin(std::clamp(up0.z(), -1.0, 1.0));
  double az = mission.azimuth_deg * kRadPerDeg;
  if (target.inclination_deg && program.allow_yaw) {
    // The inertial azimuth of the plane of that inclination through the site, the
    // branch nearest the launch azimuth, turned into the ground track's heading at
    // the injection speed.
    const double c = std::cos(*target.inclination_deg * kRadPerDeg) / std::cos(lat0);
    if (std::fabs(c) <= 1.0) {
      const double b1 = std::asin(c), b2 = kPi - b1;
      const auto gap = [&](double b) { return std::fabs(std::remainder(b - az, kTwoPi)); };
      const double beta = gap(b1) <= gap(b2) ? b1 : b2;
      const double V = target.speed_mps;
      az = std::atan2(V * std::sin(beta) - E.omega_radps * r0 * std::cos(lat0), V * std::cos(beta));
    }
  }
  const Vec3<double> track0 = std::cos(az) * north0 + std::sin(az) * east0;
  const double v0 = pv0.v_mps.norm();
  // On the pad the ECEF velocity is the rounding of the ECI round trip (1e-13 m/s in
  // any direction): no angle to leave.
  const double a0 = v0 > kPadSpeedMps ? std::atan2(pv0.v_mps.cross(up0).norm(), pv0.v_mps.dot(up0)) : 0.0;

  // The target's speed and angle relative to the Earth where the profile ends.
  const auto relative_target = [&](double theta_end, double& v1, double& a1) {
    const double ang = target.flight_angle_deg * kRadPerDeg;
    if (target.earth_relative) {
      v1 = target.speed_mps;
      a1 = ang;
      return;
    }
    const Vec3<double> up = std::cos(theta_end) * up0 + std::sin(theta_end) * track0;
    const Vec3<double> along = -std::sin(theta_end) * up0 + std::cos(theta_end) * track0;
    const Vec3<double> w = E.omega_radps * Vec3<double>::UnitZ().cross(target.radius_m * up);  // ECEF, horizontal
    const double vh = target.speed_mps * std::sin(ang), vr = target.speed_mps * std::cos(ang);
    const double ew = along.dot(w);
    const double lam = -ew + std::sqrt(std::max(0.0, ew * ew - w.squaredNorm() + vh * vh));
    v1 = std::hypot(lam, vr);
    a1 = std::atan2(lam, vr);
  };
  const bool after_kick = program.steer_from == SteerFrom::kKick;
  // The shape exponent that ends the profile on the target radius (bisection on log q).
  Profile prof;
  double v1 = 0.0, a1 = 0.0;
  double theta_end = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    relative_target(theta_end, v1, a1);
    const auto end_gap = [&](double q) {
      return integrate_profile(samples, dv_total, E.mu_m3ps2, r0, v0, a0, v1, a1, q, after_kick).r.back() - target.radius_m;
    };
    double lo = std::log(1e-2), hi = std::log(1e2);
    const bool rising = a1 > a0;  // a larger q keeps f^q steeper for longer, 1 − (1 − f)^q shallower
    double q = 1.0;
    if (after_kick) std::swap(lo, hi);  // lo the shallowest shape (q = 100 for 1 − (1 − f)^q), hi the steepest
    if (!rising) {
      q = 1.0;
    } else if (end_gap(std::exp(lo)) >= 0.0) {
      q = std::exp(lo);
    } else if (end_gap(std::exp(hi)) <= 0.0) {
      q = std::exp(hi);
    } else {
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (end_gap(std::exp(mid)) < 0.0 ? lo : hi) = mid;
      }
      q = std::exp(0.5 * (lo + hi));
    }
    prof = integrate_profile(samples, dv_total, E.mu_m3ps2, r0, v0, a0, v1, a1, q, after_kick);
    theta_end = prof.theta.back();
  }
  // Onto the target radius where no exponent reaches it exactly.
  const double climb = prof.r.back() - r0;
  const double scale = std::fabs(climb) > 1.0 ? (target.radius_m - r0) / climb : 1.0;

  // The states, the start's difference faded over the first burn.
  std::vector<Vec7<double>> x(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double th = prof.theta[i];
    const Vec3<double> up = std::cos(th) * up0 + std::sin(th) * track0;
    const Vec3<double> along = -std::sin(th) * up0 + std::cos(th) * track0;
    const double r = r0 + (prof.r[i] - r0) * scale;
    const Vec3<double> v = scale * prof.speed[i] * std::cos(prof.angle[i]) * up + prof.speed[i] * std::sin(prof.angle[i]) * along;
    const PosVel<double> eci = ecef_to_eci(E, samples[i].t_s, PosVel<double>{Vec3<double>(r * up), v});
    x[i] << eci.r_m, eci.v_mps, samples[i].mass_kg;
  }
  const Vec7<double> delta = start.state - x.front();
  std::size_t first_burn = 0;
  while (spans[first_burn].coast) ++first_burn;
  const double fade_end = spans[first_burn].t1;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double w = std::clamp((fade_end - samples[i].t_s) / (fade_end - start.time_s), 0.0, 1.0);
    x[i].head<6>() += w * delta.head<6>();
  }
  x.front() = start.state;

  // The thrust along the acceleration the samples need beyond gravity (central
  // differences within a span), where that is defined; else along the relative velocity.
  // After the kick the first burn flies along the relative velocity, at zero angle of
  // attack like the flight it continues (the profile's slow departure from the kick).
  const auto thrust_direction = [&](std::size_t i) -> Eigen::VectorXd {
    const std::size_t k = samples[i].span;
    const std::size_t lo = i > 0 && samples[i - 1].span == k ? i - 1 : i;
    const std::size_t hi = i + 1 < samples.size() && samples[i + 1].span == k ? i + 1 : i;
    const double dt = samples[hi].t_s - samples[lo].t_s;
    if (hi == lo || !(dt > 0.0) || (after_kick && k == first_burn)) return relative_direction(E, x[i]);
    const Vec3<double> r = x[i].head<3>();
    const Vec3<double> a = (x[hi].segment<3>(3) - x[lo].segment<3>(3)) / dt + E.mu_m3ps2 / std::pow(r.norm(), 3) * r;
    return a.norm() > 0.0 ? Eigen::VectorXd(a.normalized()) : relative_direction(E, x[i]);
  };
  AscentGuess g;
  g.coasts.assign(burns.size(), PhaseGuess{});
  for (std::size_t i = 0, b = 0; i < samples.size(); ++i) {
    const std::size_t k = samples[i].span;
    const bool coast = spans[k].coast;
    if (i == 0 || samples[i - 1].span != k) {
      if (!coast) g.phases.emplace_back();
    }
    PhaseGuess& pg = coast ? g.coasts[b] : g.phases.back();
    pg.time_s.push_back(samples[i].t_s);
    pg.state.push_back(x[i]);
    pg.control.push_back(coast ? Eigen::VectorXd(0) : thrust_direction(i));
    if (!coast && (i + 1 == samples.size() || samples[i + 1].span != k)) ++b;
  }
  return g;
}

SimulatedStart start_with_guess(const Mission& mission, const SimOptions& sim, const ProgramOptions& program,
                                const GuessTarget& target, const GuessSettings& settings) {
  check_representable(mission);
  settings.validate();
  const SimulationResult gt = fly_gravity_turn(mission, sim, settings.sample_step_s);
  SimulatedStart out;
  out.start = program_start(mission, gt, program.steer_from);
  std::string why;
  if (settings.from != GuessFrom::kInterpolate) {
    if (settings.pitch) {
      Mission gm = mission;
      gm.pitch = *settings.pitch;
      why = event_cut_guess(gm, sim, settings.sample_step_s, fly_gravity_turn(gm, sim, settings.sample_step_s), out);
    } else {
      why = event_cut_guess(mission, sim, settings.sample_step_s, gt, out);
    }
    // auto: a gravity turn that ends far from the target (a lofted or flattened
    // turn) starts Ipopt far from the answer, so the interpolation is taken there too.
    if (why.empty() && settings.from == GuessFrom::kAuto && target.radius_m > 0.0) {
      const FlightPoint& e = out.guess_injection;
      const double h_target = target.radius_m - mission.earth.radius_m;
      const double v = target.earth_relative ? e.speed_mps : e.inertial_speed_mps;
      if (std::fabs(e.r_m - target.radius_m) > kAutoRadiusMiss * h_target ||
          std::fabs(v - target.speed_mps) > kAutoSpeedMiss * target.speed_mps) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "it ends at %.1f km, %.0f m/s, far from the target's %.1f km, %.0f m/s",
                      (e.r_m - mission.earth.radius_m) / 1e3, v, h_target / 1e3, target.speed_mps);
        why = buf;
      }
    }
    if (why.empty()) {
      out.generator = GuessFrom::kGravityTurn;
      return out;
    }
    if (settings.from == GuessFrom::kGravityTurn)
      throw InputError(mission.source, "vehicle", "the gravity turn does not reach the end of the last burn: " + why);
  }
  out.gravity_turn_failure = why;
  out.generator = GuessFrom::kInterpolate;
  // The interpolation drops the event jettisons where the mission's own gravity turn met them.
  out.start.event_jettisons = met_event_jettisons(mission, gt);
  out.guess = interpolated_guess(mission, program, out.start, target, settings.sample_step_s);
  const PhaseGuess& last = out.guess.phases.back();
  out.guess_injection = describe_state(mission, last.time_s.back(), Vec7<double>(last.state.back()));
  return out;
}

SimulatedStart start_from_simulation(const Mission& mission, const SimOptions& sim, SteerFrom steer_from,
                                     double sample_step_s) {
  check_representable(mission);
  if (!(sample_step_s > 0.0)) throw InputError(mission.source, "sample_step_s", "must be positive");
  ProgramOptions program;
  program.steer_from = steer_from;
  GuessSettings settings;
  settings.from = GuessFrom::kGravityTurn;
  settings.sample_step_s = sample_step_s;
  return start_with_guess(mission, sim, program, GuessTarget{}, settings);
}

CollocationSteering::CollocationSteering(std::vector<PhaseTrajectory> phases) {
  for (PhaseTrajectory& p : phases) phases_.push_back({std::move(p)});
  check();
}

CollocationSteering::CollocationSteering(std::vector<std::vector<PhaseTrajectory>> pieces)
    : phases_(std::move(pieces)) {
  check();
}

void CollocationSteering::check() const {
  for (const std::vector<PhaseTrajectory>& g : phases_) {
    ASCENDO_CHECK(!g.empty(), "CollocationSteering: a burn phase without collocation phases");
    for (const PhaseTrajectory& p : g)
      ASCENDO_CHECK(!p.time_s.empty() && p.control.size() == p.time_s.size(),
                    "CollocationSteering: a phase without controls");
  }
}

Vec3<double> CollocationSteering::direction(double t_s, const Vec7<double>&, int phase) const {
  ASCENDO_CHECK(phase >= 1 && phase <= static_cast<int>(phases_.size()),
                "CollocationSteering: no collocation phase for this burn phase");
  const std::vector<PhaseTrajectory>& g = phases_[static_cast<std::size_t>(phase - 1)];
  // The piece whose span holds t (the last after its end).
  std::size_t i = 0;
  while (i + 1 < g.size() && t_s > g[i].end_time_s()) ++i;
  const Eigen::VectorXd u = g[i].control_at(t_s);
  const Vec3<double> d = u.head<3>();
  const double n = d.norm();
  ASCENDO_CHECK(n > 0.0, "CollocationSteering: zero control");
  return d / n;
}

namespace {

// The path extremes of the re-flown vehicle's samples, phase by phase (the burns of
// SimulationResult::burns and the coasts between them).
void measure_reflight_path(const Mission& mission, const CollocationSteering& law, double steer_start_s,
                           Resimulation& out) {
  const std::vector<BurnRecord>& burns = out.simulation.burns;
  if (burns.empty() || out.simulation.bodies.empty()) return;
  struct Span {
    double t0, t1;
    std::size_t extremes;
  };
  std::vector<Span> spans;
  PathExtremes& e = out.path;
  for (std::size_t i = 0; i < burns.size(); ++i) {
    const BurnRecord& b = burns[i];
    if (i > 0 && b.begin.t_s > burns[i - 1].end.t_s) {
      PhaseExtremes c;
      c.coast = true;
      c.burn = b.phase;
      c.stage = b.stage;
      spans.push_back({burns[i - 1].end.t_s, b.begin.t_s, e.phases.size()});
      e.phases.push_back(c);
    }
    PhaseExtremes p;
    p.burn = b.phase;
    p.stage = b.stage;
    spans.push_back({b.begin.t_s, b.end.t_s, e.phases.size()});
    e.phases.push_back(p);
  }
  const WindProfile* wind = mission.wind_model();
  for (const FlightPoint& s : out.simulation.bodies.front().samples) {
    if (s.t_s > burns.back().end.t_s) break;
    const AeroState<double> aero = aero_state(mission.earth, mission.flown_atmosphere(), s.x_eci, wind);
    const double q = aero.dynamic_pressure_pa;
    for (const Span& sp : spans) {
      if (s.t_s < sp.t0 || s.t_s > sp.t1) continue;
      PhaseExtremes& p = e.phases[sp.extremes];
      double alpha = 0.0;
      if (!p.coast && s.t_s >= steer_start_s) {
        const Vec3<double> u = law.direction(s.t_s, s.x_eci, p.burn);
        const Vec3<double>& w = aero.v_rel_eci;
        alpha = std::atan2(u.cross(w).norm(), u.dot(w));
        out.attitude.push_back({s.t_s, p.burn, u, q, alpha * kDegPerRad});
      }
      p.add(s.t_s, q, alpha, UsualPathValues::kLoadedQ_pa);
    }
  }
  e.finish();
}

}  // namespace

Resimulation resimulate(const Mission& mission, const SimOptions& sim, const SolveResult& result,
                        const std::vector<JettisonTiming>& event_jettisons) {
  check_representable(mission);  // the burn phases below assume the optimiser's staging
  // The burns steer; coast phases (no control) are flown by the mission's
  // StagingPlan::coast_before_s.
  std::vector<PhaseTrajectory> burns;
  for (const PhaseTrajectory& ph : result.phases)
    if (!ph.is_coast()) burns.push_back(ph);
  // The program's phases: cut at the event jettisons, which the simulator drops by
  // their triggers within a phase of its own; the two collocation phases around such a
  // boundary steer that one phase.
  const std::vector<BurnPhase> program = with_timed_jettisons(mission.vehicle, event_jettisons).burn_phases();
  const std::size_t nb = program.size();
  if (burns.size() != nb)
    throw InputError(mission.source, "vehicle.stages",
                     "the solution has " + std::to_string(burns.size()) +
                         " burns, the mission " + std::to_string(nb) + " burn phases");
  const double steer_start_s = burns.front().start_time_s();
  std::vector<std::vector<PhaseTrajectory>> pieces;
  for (std::size_t j = 0; j < nb; ++j) {
    const bool joins = j > 0 && std::any_of(program[j - 1].jettisons.begin(), program[j - 1].jettisons.end(), [&](int e) {
      return mission.vehicle.jettisons[static_cast<std::size_t>(e)].trigger != Jettison::Trigger::kTime;
    });
    if (!joins) pieces.emplace_back();
    pieces.back().push_back(std::move(burns[j]));
  }
  ASCENDO_CHECK(pieces.size() == mission.vehicle.burn_phases().size(),
                "resimulate: the program's phases do not join into the mission's");
  const CollocationSteering law(std::move(pieces));
  Resimulation out;
  out.simulation = simulate(mission, sim, law);
  if (!out.simulation.injection || !out.simulation.orbit)
    throw VerificationError("the CVODE re-flight of the solution has no injection (status reflight_mismatch): " +
                            out.simulation.termination);
  out.injection = *out.simulation.injection;
  out.orbit = *out.simulation.orbit;
  measure_reflight_path(mission, law, steer_start_s, out);
  return out;
}

FlightPoint collocation_injection(const Mission& mission, const SolveResult& result) {
  ASCENDO_CHECK(!result.phases.empty(), "collocation_injection: a result without phases");
  const PhaseTrajectory& last = result.phases.back();
  return describe_state(mission, last.end_time_s(), Vec7<double>(last.state.back().head<7>()));
}

SteeringAngles steering_angles(const EarthModel& earth, const Vec7<double>& x_eci,
                               const Vec3<double>& u) {
  const Vec3<double> r = x_eci.head<3>();
  Vec3<double> up, east, north;
  local_axes_eci(earth, r, up, east, north);  // the geodetic vertical on the ellipsoid
  const Vec3<double> d = u.normalized();
  SteeringAngles a;
  a.pitch_deg = rad_to_deg(std::atan2(d.cross(up).norm(), d.dot(up)));
  a.yaw_deg = rad_to_deg(wrap_two_pi(std::atan2(d.dot(east), d.dot(north))));
  const Vec3<double> v_rel = relative_velocity(earth, r, Vec3<double>(x_eci.segment<3>(3)));
  a.angle_of_attack_deg = rad_to_deg(std::atan2(d.cross(v_rel).norm(), d.dot(v_rel)));
  return a;
}

}  // namespace ascendo::opt
