// The optimiser fed and checked by the forward simulator (opt/from_simulation.hpp).
#include "ascendo/opt/from_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"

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

SimulatedStart start_from_simulation(const Mission& mission, const SimOptions& sim, SteerFrom steer_from,
                                     double sample_step_s) {
  check_representable(mission);
  if (!(sample_step_s > 0.0)) throw InputError(mission.source, "sample_step_s", "must be positive");
  SimOptions o = sim;
  o.output_step_s = sample_step_s;
  o.propagate_stages = false;
  Mission turn = mission;  // the guess is the gravity turn, whatever table the case flies
  turn.steering_table.reset();
  const SimulationResult gt = simulate(turn, o);

  SimulatedStart out;
  const std::size_t n = mission.vehicle.stages.size();
  const std::vector<BurnPhase> phases = mission.vehicle.burn_phases();
  const std::size_t nb = phases.size();
  const FlightEvent* from = steer_from == SteerFrom::kLiftoff ? gt.find(EventKind::kLiftoff) : handover(mission, gt);
  if (!from || !gt.injection || gt.find(EventKind::kBurnout, 0, static_cast<int>(n)) == nullptr ||
      gt.burns.size() != nb)
    throw InputError(mission.source, "vehicle",
                     "the gravity turn does not reach the end of the last burn: " + gt.termination);
  if (!(from->at.t_s < gt.burns.front().end.t_s))
    throw InputError(mission.source, "pitch_program",
                     "the vertical rise and kick must end within the first burn phase (before " +
                         std::to_string(gt.burns.front().end.t_s) + " s, the first booster event)");
  // From the kick, the no-yaw constraint needs the vertical plane of the relative
  // velocity (the lift-off start measures it from the launch azimuth instead).
  if (steer_from == SteerFrom::kKick && !(from->at.speed_mps > 0.0 && from->at.flight_angle_deg > 1e-6))
    throw InputError(mission.source, "pitch_program",
                     "the vehicle climbs vertically where the optimisation starts (end of the "
                     "pitch kick): the steering plane is undefined; give a kick or an initial "
                     "flight angle, or steer from lift-off");
  out.guess_injection = *gt.injection;
  out.start.time_s = from->at.t_s;
  out.start.state = from->at.x_eci;

  const auto& samples = gt.bodies.front().samples;
  for (std::size_t k = 0; k < nb; ++k) {
    const BurnRecord& br = gt.burns[k];
    const FlightPoint& first = k == 0 ? from->at : br.begin;
    const FlightPoint& last = br.end;
    PhaseGuess pg;
    auto push = [&](const FlightPoint& p) {
      pg.time_s.push_back(p.t_s);
      pg.state.push_back(p.x_eci);
      pg.control.push_back(relative_direction(mission.earth, p.x_eci));
    };
    push(first);
    const double eps = 1e-9 * std::max(1.0, last.t_s);
    for (const FlightPoint& p : samples)
      if (p.t_s > first.t_s + eps && p.t_s < last.t_s - eps) push(p);
    push(last);
    out.guess.phases.push_back(std::move(pg));
    // A coast before this burn (StagingPlan::coast_before_s of its stage): from the
    // previous separation to this ignition, without control.
    const int sn = br.stage;
    const bool starts_stage = k > 0 && gt.burns[k - 1].stage != sn;
    if (starts_stage && mission.staging.coast_before(static_cast<std::size_t>(sn - 1)) > 0.0) {
      const FlightEvent* sep = gt.find(EventKind::kSeparation, 0, sn - 1);
      ASCENDO_CHECK(sep, "a simulated coast without the separation before it");
      PhaseGuess cg;
      auto push_coast = [&](const FlightPoint& p) {
        cg.time_s.push_back(p.t_s);
        cg.state.push_back(p.x_eci);
        cg.control.push_back(Eigen::VectorXd(0));
      };
      push_coast(sep->at);
      for (const FlightPoint& p : samples)
        if (p.t_s > sep->at.t_s + eps && p.t_s < first.t_s - eps) push_coast(p);
      push_coast(first);
      out.guess.coasts.resize(nb);
      out.guess.coasts[k] = std::move(cg);
    }
    // The coast of a restart (BurnPhase::coast_before_s): from the cut-off that ended
    // the previous burn phase to this re-ignition.
    if (k > 0 && phases[k].coast_before_s > 0.0) {
      PhaseGuess cg;
      const FlightPoint& cut = gt.burns[k - 1].end;
      auto push_coast = [&](const FlightPoint& p) {
        cg.time_s.push_back(p.t_s);
        cg.state.push_back(p.x_eci);
        cg.control.push_back(Eigen::VectorXd(0));
      };
      push_coast(cut);
      for (const FlightPoint& p : samples)
        if (p.t_s > cut.t_s + eps && p.t_s < first.t_s - eps) push_coast(p);
      push_coast(first);
      out.guess.coasts.resize(nb);
      out.guess.coasts[k] = std::move(cg);
    }
  }
  return out;
}

CollocationSteering::CollocationSteering(std::vector<PhaseTrajectory> phases)
    : phases_(std::move(phases)) {
  for (const PhaseTrajectory& p : phases_)
    ASCENDO_CHECK(!p.time_s.empty() && p.control.size() == p.time_s.size(),
                  "CollocationSteering: a phase without controls");
}

Vec3<double> CollocationSteering::direction(double t_s, const Vec7<double>&, int phase) const {
  ASCENDO_CHECK(phase >= 1 && phase <= static_cast<int>(phases_.size()),
                "CollocationSteering: no collocation phase for this burn phase");
  const Eigen::VectorXd u = phases_[static_cast<std::size_t>(phase - 1)].control_at(t_s);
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

Resimulation resimulate(const Mission& mission, const SimOptions& sim, const SolveResult& result) {
  check_representable(mission);  // the burn phases below assume the optimiser's staging
  // The burns steer; coast phases (no control) are flown by the mission's
  // StagingPlan::coast_before_s.
  std::vector<PhaseTrajectory> burns;
  for (const PhaseTrajectory& ph : result.phases)
    if (!ph.is_coast()) burns.push_back(ph);
  const std::size_t nb = mission.vehicle.burn_phases().size();
  if (burns.size() != nb)
    throw InputError(mission.source, "vehicle.stages",
                     "the solution has " + std::to_string(burns.size()) +
                         " burns, the mission " + std::to_string(nb) + " burn phases");
  const double steer_start_s = burns.front().start_time_s();
  const CollocationSteering law(std::move(burns));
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
