// Forward simulation: segment scheduling, steering, events, spent-stage bodies.
#include "ascendo/sim/simulator.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/core/frames.hpp"
#include "ascendo/dynamics/ascent.hpp"
#include "ascendo/sim/geodesy.hpp"
#include "sim/ode_integrator.hpp"

namespace ascendo {

const char* to_string(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::kCvodeAdams: return "adams";
    case IntegratorKind::kCvodeBdf: return "bdf";
    case IntegratorKind::kIda: return "ida";
  }
  return "?";
}

IntegratorKind integrator_from_string(const std::string& s, const std::string& file,
                                      const std::string& key) {
  if (s == "adams") return IntegratorKind::kCvodeAdams;
  if (s == "bdf") return IntegratorKind::kCvodeBdf;
  if (s == "ida") return IntegratorKind::kIda;
  throw InputError(file, key, "unknown integrator '" + s + "' (expected adams, bdf or ida)");
}

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::kLiftoff: return "liftoff";
    case EventKind::kEndOfRise: return "end_of_vertical_rise";
    case EventKind::kEndOfKick: return "end_of_pitch_kick";
    case EventKind::kBurnout: return "burnout";
    case EventKind::kSeparation: return "separation";
    case EventKind::kIgnition: return "ignition";
    case EventKind::kMaxDynamicPressure: return "max_q";
    case EventKind::kApogee: return "apogee";
    case EventKind::kImpact: return "impact";
    case EventKind::kInjection: return "injection";
    case EventKind::kEndOfCoast: return "end_of_coast";
    case EventKind::kStepLimit: return "step_limit";
    case EventKind::kJettison: return "jettison";
    case EventKind::kCutoff: return "cutoff";
    case EventKind::kRestart: return "restart";
  }
  return "?";
}

const char* to_string(FlightOutcome o) {
  switch (o) {
    case FlightOutcome::kOrbit: return "orbit";
    case FlightOutcome::kSuborbital: return "suborbital";
    case FlightOutcome::kEscape: return "escape";
    case FlightOutcome::kMaxSteps: return "max_steps";
    case FlightOutcome::kMaxCoast: return "max_coast";
  }
  return "?";
}

void SimOptions::validate(const std::string& file) const {
  auto pos = [&](double v, const char* key) {
    if (!(std::isfinite(v) && v > 0.0)) throw InputError(file, key, "must be positive and finite, got " + number_text(v));
  };
  pos(rtol, "tolerances.rtol");
  if (rtol < 1e-14 || rtol > 1e-2) throw InputError(file, "tolerances.rtol", "must lie in [1e-14, 1e-2], got " + number_text(rtol));
  pos(atol_position_m, "tolerances.atol_position_m");
  pos(atol_velocity_mps, "tolerances.atol_velocity_mps");
  pos(atol_mass_kg, "tolerances.atol_mass_kg");
  const auto atol = [&](double v, const char* key) {
    if (!(v >= 1e-12 && v <= 1e6)) throw InputError(file, key, "must lie in [1e-12, 1e6], got " + number_text(v));
  };
  atol(atol_position_m, "tolerances.atol_position_m");
  atol(atol_velocity_mps, "tolerances.atol_velocity_mps");
  atol(atol_mass_kg, "tolerances.atol_mass_kg");
  if (!(std::isfinite(output_step_s) && (output_step_s == 0.0 || (output_step_s >= kMinOutputStepS &&
                                                                   output_step_s <= kMaxOutputStepS)))) {
    throw InputError(file, "output.step_s", "must be 0 (events only) or lie in [" + number_text(kMinOutputStepS) + ", " +
                                                number_text(kMaxOutputStepS) + "] s, got " + number_text(output_step_s));
  }
  if (!(max_coast_s >= 1.0 && max_coast_s <= kMaxCoastS))
    throw InputError(file, "simulation.max_coast_s", "must lie in [1, " + number_text(kMaxCoastS) + "] s, got " + number_text(max_coast_s));
  if (max_steps < 10) throw InputError(file, "simulation.max_steps", "must be at least 10");
  if (max_steps > kMaxSteps) throw InputError(file, "simulation.max_steps", "must not exceed " + number_text(double(kMaxSteps)));
}

const FlightEvent* SimulationResult::find(EventKind kind, int body, int stage, int booster) const {
  for (const FlightEvent& e : events) {
    if (e.kind == kind && e.body == body && (stage == 0 || e.stage == stage) && e.booster == booster) return &e;
  }
  return nullptr;
}

const FlightPoint* SimulationResult::impact() const {
  const FlightEvent* e = find(EventKind::kImpact, 0);
  return e ? &e->at : nullptr;
}

const FlightPoint& SimulationResult::last_state() const {
  ASCENDO_CHECK(!bodies.empty() && !bodies.front().samples.empty(), "a simulation result without the vehicle's flight");
  return bodies.front().samples.back();
}

int SimulationResult::stage_body(int stage) const {
  for (std::size_t b = 1; b < bodies.size(); ++b)
    if (bodies[b].stage == stage && bodies[b].booster == 0) return static_cast<int>(b);
  return -1;
}

int SimulationResult::booster_body(int group) const {
  for (std::size_t b = 1; b < bodies.size(); ++b)
    if (bodies[b].booster == group) return static_cast<int>(b);
  return -1;
}

int SimulationResult::jettison_body(int entry) const {
  for (std::size_t b = 1; b < bodies.size(); ++b)
    if (bodies[b].jettison == entry) return static_cast<int>(b);
  return -1;
}

std::string BodyTrajectory::key() const {
  return jettison > 0 ? "jettison_" + std::to_string(jettison)
         : booster > 0 ? "booster_" + std::to_string(booster)
         : stage == 0  ? "vehicle"
                       : "stage_" + std::to_string(stage);
}

const FlightEvent* SimulationResult::max_q() const {
  const FlightEvent* best = nullptr;
  for (const FlightEvent& e : events) {
    if (e.kind == EventKind::kMaxDynamicPressure && e.body == 0 &&
        (!best || e.at.dynamic_pressure_pa > best->at.dynamic_pressure_pa)) {
      best = &e;
    }
  }
  return best;
}

namespace {

// The parts of a flight point that do not depend on the Earth's shape: inertial
// speed and flight angle, dynamic pressure, Mach number, mass.
void describe_inertial(const Mission& mission, const Vec7<double>& x, FlightPoint& p) {
  const Vec3<double> r = x.head<3>(), v = x.segment<3>(3);
  p.inertial_speed_mps = v.norm();
  p.inertial_flight_angle_deg =
      p.inertial_speed_mps > 0.0
          ? rad_to_deg(std::acos(std::clamp(r.dot(v) / (r.norm() * p.inertial_speed_mps), -1.0, 1.0)))
          : 0.0;
  const AeroState<double> a = aero_state(mission.earth, mission.flown_atmosphere(), x, mission.wind_model());
  p.dynamic_pressure_pa = a.dynamic_pressure_pa;
  p.mach = a.mach;
  p.mass_kg = x(cart::kMass);
}

// Position, speed and direction of the Earth-relative velocity on the ellipsoid, all
// geodetic (GeographicLib): latitude, longitude, height, and the flight angle and
// heading against the ellipsoid's normal.
void describe_geodetic(const Mission& mission, double t_s, const Vec7<double>& x, FlightPoint& p) {
  const EarthModel& earth = mission.earth;
  const PosVel<double> e = eci_to_ecef(earth, t_s, PosVel<double>{x.head<3>(), x.segment<3>(3)});
  EnuBasis<double> b;
  const GeodeticPoint g = ecef_to_geodetic(earth, e.r_m, b);
  p.r_m = e.r_m.norm();
  p.altitude_m = g.height_m;
  p.latitude_deg = g.latitude_deg;
  p.longitude_deg = g.longitude_deg;
  const double ve = e.v_mps.dot(b.east), vn = e.v_mps.dot(b.north), vu = e.v_mps.dot(b.up);
  const double vh = std::hypot(ve, vn);
  p.speed_mps = e.v_mps.norm();
  p.flight_angle_deg = p.speed_mps > 0.0 ? rad_to_deg(std::atan2(vh, vu)) : 0.0;
  p.azimuth_deg = vh > 0.0 ? rad_to_deg(wrap_two_pi(std::atan2(ve, vn))) : 0.0;
  p.downrange_km = surface_distance_m(earth, mission.site.latitude_deg, mission.site.longitude_deg, g.latitude_deg,
                                      g.longitude_deg) / 1e3;
}

}  // namespace

FlightPoint describe_state(const Mission& mission, double t_s, const Vec7<double>& x) {
  const EarthModel& earth = mission.earth;
  if (!earth.is_sphere()) {
    FlightPoint p;
    p.t_s = t_s;
    p.x_eci = x;
    describe_geodetic(mission, t_s, x, p);
    describe_inertial(mission, x, p);
    return p;
  }
  FlightPoint p;
  p.t_s = t_s;
  p.x_eci = x;
  const Vec7<double> s = cartesian_eci_to_spherical(earth, t_s, x);
  p.r_m = s(sph::kR);
  p.altitude_m = p.r_m - earth.radius_m;
  p.latitude_deg = rad_to_deg(s(sph::kLat));
  p.longitude_deg = rad_to_deg(s(sph::kLon));
  p.speed_mps = s(sph::kSpeed);
  p.flight_angle_deg = rad_to_deg(s(sph::kTheta));
  p.azimuth_deg = rad_to_deg(wrap_two_pi(s(sph::kAzimuth)));
  describe_inertial(mission, x, p);
  p.downrange_km = earth.radius_m / 1e3 *
                   central_angle_rad(deg_to_rad(mission.site.latitude_deg),
                                     deg_to_rad(mission.site.longitude_deg), s(sph::kLat), s(sph::kLon));
  return p;
}

Vec7<double> flight_rate(const Mission& mission, const Vec7<double>& x, const Vec3<double>& thrust_dir_eci,
                         double thrust_N, double mdot_kgps, double exit_area_m2) {
  return ascent_derivative(mission.earth, mission.flown_atmosphere(), mission.vehicle.aero, x, thrust_dir_eci, thrust_N,
                           mdot_kgps, mission.wind_model(), exit_area_m2);
}

Vec7<double> liftoff_state(const Mission& mission) {
  const EarthModel& earth = mission.earth;
  if (!earth.is_sphere()) {
    // The pad on the ellipsoid (GeographicLib), the initial velocity against its
    // normal, towards the azimuth.
    EnuBasis<double> b;
    const Vec3<double> r = geodetic_to_ecef(
        earth, {mission.site.latitude_deg, mission.site.longitude_deg, mission.site.height_m}, b);
    const double V = mission.pitch.initial_speed_mps, th = deg_to_rad(mission.pitch.initial_flight_angle_deg);
    const double az = deg_to_rad(mission.azimuth_deg);
    const Vec3<double> v = V * std::cos(th) * b.up + V * std::sin(th) * (std::sin(az) * b.east + std::cos(az) * b.north);
    const PosVel<double> i = ecef_to_eci(earth, 0.0, PosVel<double>{r, v});
    Vec7<double> x;
    x << i.r_m, i.v_mps, mission.vehicle.liftoff_mass_kg();
    return x;
  }
  Vec7<double> s;
  s << earth.radius_m + mission.site.height_m, deg_to_rad(mission.site.latitude_deg),
      deg_to_rad(mission.site.longitude_deg), mission.pitch.initial_speed_mps,
      deg_to_rad(mission.pitch.initial_flight_angle_deg), deg_to_rad(mission.azimuth_deg),
      mission.vehicle.liftoff_mass_kg();
  return spherical_to_cartesian_eci(mission.earth, 0.0, s);
}

namespace {

using detail::AdvanceStatus;
using detail::OdeIntegrator;
using detail::OdeSystem;

enum class Steering { kNone, kVertical, kKick, kGravityTurn, kExternal };

// Root indices of FlightSystem.
constexpr int kRootMaxQ = 0, kRootApogee = 1, kRootImpact = 2, kNumRoots = 3;
constexpr double kImpactDepth_m = 0.01;

// One segment of flight of one body: constant thrust, mass flow and steering law.
class FlightSystem final : public OdeSystem {
 public:
  FlightSystem(const Mission& m, Steering steering, double thrust_N, double mdot_kgps,
               bool watch_max_q, const SteeringLaw* law = nullptr, int phase = 0)
      : m_(m), steering_(steering), thrust_(thrust_N), mdot_(mdot_kgps), law_(law), phase_(phase),
        watch_max_q_(watch_max_q) {
    const double d = deg_to_rad(m.pitch.kick_angle_deg);
    const double az = deg_to_rad(m.azimuth_deg);
    cd_ = std::cos(d);
    sd_ = std::sin(d);
    ca_ = std::cos(az);
    sa_ = std::sin(az);
    const double b = deg_to_rad(m.pitch.gravity_turn_bias_deg);
    cb_ = std::cos(b);
    sb_ = std::sin(b);
  }

  // A burn phase: its throttle schedule (the clock starts at the stage's ignition
  // `t_ignition_s`) and its nozzle exit area replace the constant thrust.
  void set_burn(const BurnPhase* burn, double t_ignition_s) {
    burn_ = burn;
    t_ig_ = t_ignition_s;
  }
  // Watch the altitude- and pressure-triggered jettisons not yet `dropped` (one flag
  // per Vehicle::jettisons entry): each is a root from kNumRoots on.
  void watch_jettisons(const std::vector<char>* dropped) {
    dropped_ = dropped;
    untimed_.clear();
    for (std::size_t e = 0; e < m_.vehicle.jettisons.size(); ++e)
      if (m_.vehicle.jettisons[e].trigger != Jettison::Trigger::kTime) untimed_.push_back(static_cast<int>(e));
  }
  // The Vehicle::jettisons entry of root i (>= kNumRoots).
  int jettison_of_root(int i) const { return untimed_[static_cast<std::size_t>(i - kNumRoots)]; }

  bool rhs(double t, const Vec7<double>& x, Vec7<double>& dx) const override {
    // A trial state from a diverging step: let the integrator retry with a smaller one.
    if (!x.allFinite() || !(x(cart::kMass) > 0.0)) return false;
    const Vec3<double> u = steering_ == Steering::kExternal ? law_->direction(t, x, phase_) : thrust_direction(x);
    if (!u.allFinite()) return false;
    double thrust = thrust_, mdot = mdot_;
    if (burn_) burn_->vacuum_thrust_at(t - t_ig_, thrust, mdot);
    dx = flight_rate(m_, x, u, thrust, mdot, burn_ ? burn_->exit_area_m2 : 0.0);
    return true;
  }
  int num_roots() const override { return kNumRoots + static_cast<int>(untimed_.size()); }
  void root_directions(int* dirs) const override {
    dirs[kRootMaxQ] = -1;    // dq/dt falls through zero at a maximum of q
    dirs[kRootApogee] = -1;  // r-dot falls through zero at apogee
    dirs[kRootImpact] = -1;  // altitude falls through zero
    for (std::size_t i = 0; i < untimed_.size(); ++i)  // climbing through an altitude, q or the heat flux falling
      dirs[kNumRoots + i] = m_.vehicle.jettisons[static_cast<std::size_t>(untimed_[i])].trigger ==
                                    Jettison::Trigger::kAltitude ? 1 : -1;
  }
  void roots(double t, const Vec7<double>& x, double* g) const override {
    for (std::size_t i = 0; i < untimed_.size(); ++i) g[kNumRoots + i] = 1.0;
    if (!x.allFinite()) {  // not a crossing; the step will be rejected by rhs()
      g[kRootMaxQ] = g[kRootApogee] = g[kRootImpact] = 1.0;
      return;
    }
    for (std::size_t i = 0; i < untimed_.size(); ++i) {
      const std::size_t e = static_cast<std::size_t>(untimed_[i]);
      if ((*dropped_)[e]) continue;  // already dropped: a constant, no crossing
      const Jettison& j = m_.vehicle.jettisons[e];
      if (j.trigger == Jettison::Trigger::kAltitude) {
        // The altitude as everywhere else: geodetic on the ellipsoid.
        const double h = m_.earth.is_sphere() ? x.head<3>().norm() - m_.earth.radius_m
                                              : surface_height_m(m_.earth, Vec3<double>(x.head<3>()));
        g[kNumRoots + i] = h - j.value;
      } else {
        // q or ½ρv³ of the force model: the flown (dispersed) density, the air-relative velocity in the wind.
        const AeroState<double> a = aero_state(m_.earth, m_.flown_atmosphere(), x, m_.wind_model());
        g[kNumRoots + i] = (j.trigger == Jettison::Trigger::kHeatFluxBelow ? free_molecular_heat_flux(a)
                                                                            : a.dynamic_pressure_pa) - j.value;
      }
    }
    const Vec3<double> r = x.head<3>(), v = x.segment<3>(3);
    const double rn = r.norm();
    const double rdot = r.dot(v) / rn;
    g[kRootApogee] = rdot;
    // Impact is declared 1 cm below the surface: on the pad the altitude is 0 only
    // up to rounding, which must not read as an impact at lift-off.
    const bool sphere = m_.earth.is_sphere();
    g[kRootImpact] = (sphere ? rn - m_.earth.radius_m : surface_height_m(m_.earth, r)) + kImpactDepth_m;
    // q = rho(h) |v_rel|^2 / 2, dq/dt = rho'(h) h' |v_rel|^2 / 2 + rho v_rel . a_rel.
    // Bodies that do not watch max q, and any body above the atmosphere (where q is
    // identically 0), get a constant negative value: no crossing, no extra work.
    g[kRootMaxQ] = -1.0;
    if (!watch_max_q_) return;
    using AD1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
    // h and dh/dt: radial on the sphere; on the ellipsoid the geodetic height, whose
    // gradient is the ellipsoid's normal.
    Vec3<double> up = r / rn, east, north;
    if (!sphere) local_axes_eci(m_.earth, r, up, east, north);
    const double hdot = sphere ? rdot : up.dot(v);
    const AD1 h(sphere ? rn - m_.earth.radius_m : surface_height_m(m_.earth, r), 1, 0);
    const AtmosphereState<AD1> atm = atmosphere_at(m_.flown_atmosphere(), h);
    if (atm.density_kgpm3.value() <= 0.0) return;
    Vec7<double> dx;
    if (!rhs(t, x, dx)) return;
    if (m_.wind_model()) {
      // In a wind q depends on the position through the wind too: dq/dt = ∇q · ẋ,
      // one forward-mode derivative of the force model's q along ẋ.
      Vec7<AD1> xa;
      for (int i = 0; i < 7; ++i) xa(i) = AD1(x(i), Eigen::Matrix<double, 1, 1>(dx(i)));
      g[kRootMaxQ] = aero_state(m_.earth, m_.flown_atmosphere(), xa, m_.wind_model()).dynamic_pressure_pa.derivatives()(0);
      return;
    }
    const Vec3<double> vrel = relative_velocity(m_.earth, r, v);
    const Vec3<double> w_cross_v(-m_.earth.omega_radps * v(1), m_.earth.omega_radps * v(0), 0.0);
    const Vec3<double> arel = dx.segment<3>(3) - w_cross_v;
    g[kRootMaxQ] = 0.5 * atm.density_kgpm3.derivatives()(0) * hdot * vrel.squaredNorm() +
                   atm.density_kgpm3.value() * vrel.dot(arel);
  }

 private:
  Vec3<double> thrust_direction(const Vec7<double>& x) const {
    const Vec3<double> r = x.head<3>();
    Vec3<double> up, east, north;
    switch (steering_) {
      case Steering::kNone:
      case Steering::kExternal: return Vec3<double>::Zero();
      case Steering::kVertical:
        if (m_.earth.is_sphere()) return r.normalized();
        local_axes_eci(m_.earth, r, up, east, north);
        return up;
      case Steering::kKick:
        local_axes_eci(m_.earth, r, up, east, north);
        return cd_ * up + sd_ * (sa_ * east + ca_ * north);
      case Steering::kGravityTurn: {
        const Vec3<double> vrel = relative_velocity(m_.earth, r, Vec3<double>(x.segment<3>(3)));
        const double n = vrel.norm();
        if (n > 0.0) return sb_ == 0.0 ? Vec3<double>(vrel / n) : biased(r, vrel / n);
        if (m_.earth.is_sphere()) return r.normalized();
        local_axes_eci(m_.earth, r, up, east, north);
        return up;
      }
    }
    return Vec3<double>::Zero();
  }

  // The unit vector `along` turned by PitchProgram::gravity_turn_bias_deg away from
  // the local vertical, in the vertical plane that holds it (the launch azimuth's
  // plane when `along` is vertical).
  Vec3<double> biased(const Vec3<double>& r, const Vec3<double>& along) const {
    Vec3<double> up, east, north;
    local_axes_eci(m_.earth, r, up, east, north);
    const double c = along.dot(up);
    Vec3<double> horizontal = along - c * up;
    const double s = horizontal.norm();
    horizontal = s > 1e-12 ? Vec3<double>(horizontal / s) : Vec3<double>(sa_ * east + ca_ * north);
    // along = c up + s horizontal; the direction of growing angle from the vertical
    // is c horizontal - s up.
    return cb_ * along + sb_ * (c * horizontal - s * up);
  }

  const Mission& m_;
  Steering steering_;
  double thrust_, mdot_;
  const BurnPhase* burn_ = nullptr;
  double t_ig_ = 0.0;
  const std::vector<char>* dropped_ = nullptr;
  std::vector<int> untimed_;
  const SteeringLaw* law_;
  int phase_;
  bool watch_max_q_;
  double cd_, sd_, ca_, sa_;
  double cb_ = 1.0, sb_ = 0.0;  // cos and sin of the gravity-turn bias
};

// The mission's steering table (sim/steering_table.hpp) as a SteeringLaw.
class TableSteering final : public SteeringLaw {
 public:
  TableSteering(const SteeringTable& table, const EarthModel& earth) : table_(table), earth_(earth) {}
  Vec3<double> direction(double t_s, const Vec7<double>& x_eci, int phase) const override {
    return table_.direction(earth_, t_s, x_eci, phase);
  }

 private:
  const SteeringTable& table_;
  const EarthModel& earth_;
};

class Runner {
 public:
  Runner(const Mission& m, const SimOptions& o, const SteeringLaw* law)
      : m_(m), o_(o), law_(law), integ_(detail::make_integrator(o)) {}

  // One unpowered body from (t, x): the fall of a spent stage.
  SimulationResult run_coast(double t, const Vec7<double>& x) {
    fly_spent_stage({0, 0, t, x});
    res_.bodies.front().name = "body";
    res_.stats = integ_->stats();
    return std::move(res_);
  }

  SimulationResult run() {
    fly_vehicle();
    if (o_.propagate_stages) {
      for (const Pending& p : pending_) fly_spent_stage(p);
    }
    res_.stats = integ_->stats();
    return std::move(res_);
  }

 private:
  struct Pending {
    int stage;    // 1-based spent stage, or the host stage of a booster group
    int booster;  // 1-based booster group, 0 for a spent stage
    double t;
    Vec7<double> x;
    int jettison = 0;  // 1-based Vehicle::jettisons entry of a followed dropped mass
  };
  enum class SegmentEnd { kReached, kImpact, kStepLimit, kJettison };

  void add_event(EventKind k, int body, int stage, double t, const Vec7<double>& x, int booster = 0) {
    FlightEvent e{k, body, stage, describe_state(m_, t, x), booster};
    e.at.event = k;
    res_.bodies[body].samples.push_back(e.at);
    res_.events.push_back(std::move(e));
  }

  // Integrates one body through one segment [t, t_end], sampling and recording
  // events (the system decides which roots it watches).
  SegmentEnd segment(int body, int stage, const FlightSystem& sys, double& t, Vec7<double>& x,
                     double t_end) {
    if (!(t_end > t)) return SegmentEnd::kReached;
    integ_->start(sys, t, x, t_end);
    const double dt = o_.output_step_s;
    // Samples on the global grid k*dt, strictly inside the segment; they are
    // interpolated from the integrator's dense output after each step.
    double next = dt > 0.0 ? (std::floor(t / dt + 1e-9) + 1.0) * dt : t_end;
    std::vector<int> found;
    Vec7<double> xs;
    long steps = 0;
    while (true) {
      if (++steps > o_.max_steps) {
        add_event(EventKind::kStepLimit, body, stage, t, x);
        return SegmentEnd::kStepLimit;
      }
      const AdvanceStatus st = integ_->step(t, x, found);
      if (dt > 0.0) {
        while (next < t && next < t_end) {
          if (++samples_ > SimOptions::kMaxSamples) {
            throw InputError(m_.source, "output.step_s",
                             "the trajectories would hold more than " + number_text(double(SimOptions::kMaxSamples)) +
                                 " samples at " + number_text(dt) + " s: raise output.step_s (or lower simulation.max_coast_s)");
          }
          integ_->interpolate(next, xs);
          res_.bodies[body].samples.push_back(describe_state(m_, next, xs));
          next += dt;
        }
      }
      if (st == AdvanceStatus::kRoot) {
        if (found[kRootImpact]) {
          add_event(EventKind::kImpact, body, stage, t, x);
          return SegmentEnd::kImpact;
        }
        if (found[kRootApogee]) add_event(EventKind::kApogee, body, stage, t, x);
        if (found[kRootMaxQ]) add_event(EventKind::kMaxDynamicPressure, body, stage, t, x);
        for (std::size_t i = kNumRoots; i < found.size(); ++i)
          if (found[i]) {
            fired_ = sys.jettison_of_root(static_cast<int>(i));
            return SegmentEnd::kJettison;
          }
        continue;
      }
      if (st == AdvanceStatus::kReachedStop || t >= t_end) {
        t = t_end;
        return SegmentEnd::kReached;
      }
    }
  }

  // The vehicle drops Vehicle::jettisons entry e at (t, x).
  void drop_jettison(int e, int stage, double t, Vec7<double>& x) {
    const Jettison& j = m_.vehicle.jettisons[static_cast<std::size_t>(e)];
    add_event(EventKind::kJettison, 0, stage, t, x);
    res_.events.back().jettison = e + 1;
    if (j.followed()) {  // the dropped mass flies on as a body of its own
      Vec7<double> xj = x;
      xj(cart::kMass) = j.mass_kg;
      pending_.push_back({stage, 0, t, xj, e + 1});
    }
    x(cart::kMass) -= j.mass_kg;
    dropped_[static_cast<std::size_t>(e)] = 1;
  }

  // A segment of the vehicle: the altitude- and pressure-triggered jettisons are
  // watched, each drop restarts the integration at the event.
  SegmentEnd fly(int stage, FlightSystem& sys, double& t, Vec7<double>& x, double t_end) {
    sys.watch_jettisons(&dropped_);
    while (true) {
      const SegmentEnd end = segment(0, stage, sys, t, x, t_end);
      if (end != SegmentEnd::kJettison) return end;
      drop_jettison(fired_, stage, t, x);
    }
  }

  // True when a segment of the vehicle ran to its end; otherwise its flight is
  // over (on the ground, or stopped by the step limit) and the outcome is recorded.
  bool flew_on(SegmentEnd end, double t, const std::string& when) {
    if (end == SegmentEnd::kReached) return true;
    if (end == SegmentEnd::kImpact) {
      res_.outcome = FlightOutcome::kSuborbital;
      res_.termination = "the vehicle hit the ground at t = " + number_text(t) + " s " + when;
    } else {
      res_.outcome = FlightOutcome::kMaxSteps;
      res_.termination = "the vehicle's flight was stopped at t = " + number_text(t) + " s " + when +
                         ": more than " + std::to_string(o_.max_steps) +
                         " integrator steps in one segment (raise simulation.max_steps or loosen the tolerances)";
    }
    return false;
  }

  void fly_vehicle() {
    const Vehicle& veh = m_.vehicle;
    const std::size_t n = veh.stages.size();
    const std::vector<BurnPhase> phases = veh.burn_phases(m_.staging.separation_offset_s);
    res_.bodies.push_back({"vehicle", 0, {}});
    double t = 0.0;
    Vec7<double> x = liftoff_state(m_);
    add_event(EventKind::kLiftoff, 0, 1, t, x);
    const double t_rise = m_.pitch.rise_duration_s;
    const double t_kick_end = t_rise + m_.pitch.kick_duration_s;
    const double off = m_.staging.separation_offset_s;
    const Steering turn = law_ ? Steering::kExternal : Steering::kGravityTurn;

    dropped_.assign(veh.jettisons.size(), 0);
    std::size_t ph = 0;  // next burn phase
    for (std::size_t k = 0; k < n; ++k) {
      const Stage& st = veh.stages[k];
      const int sn = static_cast<int>(k) + 1;
      const bool last = k + 1 == n;
      if (k > 0 && m_.staging.coast_before(k) > 0.0) {  // coast after the last separation
        FlightSystem coast(m_, Steering::kNone, 0.0, 0.0, true);
        if (!flew_on(fly(sn, coast, t, x, t + m_.staging.coast_before(k)), t,
                     "before igniting stage " + std::to_string(sn)))
          return;
      }
      const double t_ig = t;
      if (k > 0) add_event(EventKind::kIgnition, 0, sn, t, x);
      const double t_bo = t_ig + st.burn_time_s + st.restart_coast_total_s();
      double coasted = 0.0;  // the restart coasts of this stage so far
      const double t_sep = last ? t_bo : t_bo + off;

      // The burn phases of this stage; within them the vertical rise and the kick
      // (stage 1 only) cut further segments.
      for (; ph < phases.size() && phases[ph].stage == sn; ++ph) {
        const BurnPhase& bp = phases[ph];
        const int pn = static_cast<int>(ph) + 1;
        if (bp.coast_before_s > 0.0) {  // a restart: cut-off, unpowered coast, re-ignition
          add_event(EventKind::kCutoff, 0, sn, t, x);
          FlightSystem coast(m_, Steering::kNone, 0.0, 0.0, true);
          if (!flew_on(fly(sn, coast, t, x, t + bp.coast_before_s), t,
                       "coasting before a restart of stage " + std::to_string(sn)))
            return;
          coasted += bp.coast_before_s;
          add_event(EventKind::kRestart, 0, sn, t, x);
        }
        for (int g : bp.ignites) add_event(EventKind::kIgnition, 0, sn, t, x, g + 1);
        BurnRecord rec;
        rec.phase = pn;
        rec.stage = sn;
        rec.begin = describe_state(m_, t, x);
        const double t1 = t_ig + coasted + bp.end_s;
        while (t < t1) {
          double t_end = t1;
          Steering s = turn;
          std::optional<EventKind> end;  // the rise or the kick ends within this burn
          if (k == 0 && t < t_rise) {
            s = Steering::kVertical;
            if (t_rise <= t1) { t_end = t_rise; end = EventKind::kEndOfRise; }
          } else if (k == 0 && t < t_kick_end) {  // t >= t_rise: a zero kick never gets here
            s = Steering::kKick;
            if (t_kick_end <= t1) { t_end = t_kick_end; end = EventKind::kEndOfKick; }
          }
          FlightSystem sys(m_, s, bp.thrust_N, bp.mdot_kgps, true, law_, pn);
          sys.set_burn(&bp, t_ig + coasted);
          if (!flew_on(fly(sn, sys, t, x, t_end), t, "during the burn of stage " + std::to_string(sn)))
            return;
          t = t_end;
          if (end) add_event(*end, 0, sn, t, x);
        }
        rec.end = describe_state(m_, t, x);
        res_.burns.push_back(std::move(rec));
        // Boosters burning out here are dropped: each group flies on as one body.
        for (int g : bp.burns_out) {
          const BoosterGroup& b = veh.boosters[static_cast<std::size_t>(g)];
          add_event(EventKind::kBurnout, 0, sn, t, x, g + 1);
          add_event(EventKind::kSeparation, 0, sn, t, x, g + 1);
          Vec7<double> xb = x;
          xb(cart::kMass) = b.structure_kg;
          x(cart::kMass) -= b.dropped_kg();
          pending_.push_back({sn, g + 1, t, xb});
        }
        for (int e : bp.jettisons) drop_jettison(e, sn, t, x);
      }
      if (t_bo <= t_sep) add_event(EventKind::kBurnout, 0, sn, t, x);
      if (last) break;
      if (t_sep > t_bo) {  // coast with the burnt-out stage still attached
        FlightSystem coast(m_, Steering::kNone, 0.0, 0.0, true);
        if (!flew_on(fly(sn, coast, t, x, t_sep), t, "before separating stage " + std::to_string(sn)))
          return;
      }
      // Separation: the spent stage (structure + unburnt propellant) leaves.
      const double unburnt = st.throttle.empty() ? st.mdot_kgps() * std::max(0.0, t_bo - t_sep)
                                                 : st.propellant_kg - st.propellant_burnt_kg(std::min(t_bo, t_sep) - t_ig);
      Vec7<double> xs = x;
      xs(cart::kMass) = st.structure_kg + unburnt;
      add_event(EventKind::kSeparation, 0, sn, t, x);
      x(cart::kMass) -= xs(cart::kMass);
      pending_.push_back({sn, 0, t, xs});
    }
    add_event(EventKind::kInjection, 0, static_cast<int>(n), t, x);
    res_.injection = res_.events.back().at;
    const OrbitalElements el =
        elements_from_state(m_.earth.mu_m3ps2, Vec3<double>(x.head<3>()), Vec3<double>(x.segment<3>(3)));
    res_.orbit = el;
    if (el.e >= 1.0) {
      res_.outcome = FlightOutcome::kEscape;
      res_.termination = "the last stage burnt out on an escape (hyperbolic) trajectory, e = " + number_text(el.e) +
                         ": not a closed orbit";
      return;
    }
    if (el.perigee_radius_m() > m_.earth.radius_m) {
      res_.outcome = FlightOutcome::kOrbit;
      res_.termination = "injection at the burnout of the last stage";
      return;
    }
    // A bound path through the Earth: the payload and the last stage fall back
    // together, coasting with drag to impact.
    const std::string burnout = "the last stage burnt out at t = " + number_text(t) +
                                " s on a trajectory whose perigee (" +
                                number_text((el.perigee_radius_m() - m_.earth.radius_m) / 1e3) +
                                " km altitude) is below the surface";
    const FlightSystem fall(m_, Steering::kNone, 0.0, 0.0, false);
    const int last = static_cast<int>(n);
    const double t_bo = t;
    switch (segment(0, last, fall, t, x, t_bo + o_.max_coast_s)) {
      case SegmentEnd::kImpact: {
        const FlightPoint& p = res_.events.back().at;
        res_.outcome = FlightOutcome::kSuborbital;
        res_.termination = burnout + "; the payload hit the ground at t = " + number_text(p.t_s) + " s, " +
                           number_text(p.latitude_deg) + " deg N " + number_text(p.longitude_deg) + " deg E, " +
                           number_text(p.downrange_km) + " km from the pad";
        break;
      }
      case SegmentEnd::kReached:
        add_event(EventKind::kEndOfCoast, 0, last, t, x);
        res_.outcome = FlightOutcome::kMaxCoast;
        res_.termination = burnout + "; the payload was still falling at t = " + number_text(t) +
                           " s, simulation.max_coast_s after the burnout";
        break;
      case SegmentEnd::kStepLimit:
        flew_on(SegmentEnd::kStepLimit, t, "falling after the last burnout");
        break;
      case SegmentEnd::kJettison:  // the fall watches no jettison
        break;
    }
  }

  void fly_spent_stage(const Pending& p) {
    if (p.jettison > 0) return fly_jettisoned(p);
    const int body = static_cast<int>(res_.bodies.size());
    if (p.booster > 0) {
      const BoosterGroup& b = m_.vehicle.boosters[static_cast<std::size_t>(p.booster - 1)];
      res_.bodies.push_back({"booster " + b.name, 0, {}, p.booster, b.count});
    } else {
      res_.bodies.push_back({"stage " + std::to_string(p.stage), p.stage, {}});
    }
    res_.bodies.back().samples.push_back(describe_state(m_, p.t, p.x));
    double t = p.t;
    Vec7<double> x = p.x;
    const FlightSystem coast(m_, Steering::kNone, 0.0, 0.0, false);
    const int es = p.booster > 0 ? 0 : p.stage;  // a booster body's events name no stage
    if (segment(body, es, coast, t, x, p.t + o_.max_coast_s) == SegmentEnd::kReached) {
      add_event(EventKind::kEndOfCoast, body, es, t, x);
    }
  }

  // A jettisoned mass followed to impact: the one force model with the body's own
  // drag (Jettison::drag_area_m2, cd; no lift), the mission's Earth, air and wind.
  void fly_jettisoned(const Pending& p) {
    const Jettison& j = m_.vehicle.jettisons[static_cast<std::size_t>(p.jettison - 1)];
    Mission own = m_;
    own.vehicle.aero.reference_area_m2 = *j.drag_area_m2;
    own.vehicle.aero.cd_model = CdTable({0.0, 1.0}, {*j.cd, *j.cd}, m_.source + ": jettison " + j.name);
    own.vehicle.aero.cl = 0.0;  // the vehicle's Cd dispersion (cd_scale) applies to it too
    const int body = static_cast<int>(res_.bodies.size());
    BodyTrajectory b{"jettison " + j.name, 0, {}};
    b.jettison = p.jettison;
    res_.bodies.push_back(std::move(b));
    res_.bodies.back().samples.push_back(describe_state(m_, p.t, p.x));
    double t = p.t;
    Vec7<double> x = p.x;
    const FlightSystem coast(own, Steering::kNone, 0.0, 0.0, false);
    if (segment(body, 0, coast, t, x, p.t + o_.max_coast_s) == SegmentEnd::kReached) {
      add_event(EventKind::kEndOfCoast, body, 0, t, x);
    }
  }

  const Mission& m_;
  const SimOptions& o_;
  const SteeringLaw* law_;
  std::unique_ptr<OdeIntegrator> integ_;
  SimulationResult res_;
  std::vector<Pending> pending_;
  std::vector<char> dropped_;  // per Vehicle::jettisons entry: dropped already
  int fired_ = -1;             // the jettison whose root ended the last segment
  long samples_ = 0;  // trajectory samples recorded on the output grid, all bodies
};

void validate_mission(const Mission& m) {
  const std::string& f = m.source;
  m.validate_required();
  m.vehicle.validate(f);
  if (!(std::isfinite(m.site.latitude_deg) && std::fabs(m.site.latitude_deg) < 89.9)) {
    throw InputError(f, "site.latitude_deg", "must lie strictly between -89.9 and 89.9 degrees, got " + number_text(m.site.latitude_deg));
  }
  if (!(std::isfinite(m.site.height_m) && m.site.height_m >= -500.0 && m.site.height_m <= 1e4))
    throw InputError(f, "site.height_m", "must lie in [-500, 10000] m, got " + number_text(m.site.height_m));
  if (!(m.site.longitude_deg >= -180.0 && m.site.longitude_deg <= 360.0))
    throw InputError(f, "site.longitude_deg", "must lie in [-180, 360] deg, got " + number_text(m.site.longitude_deg));
  if (!(m.azimuth_deg > -360.0 && m.azimuth_deg <= 360.0))
    throw InputError(f, "flight.azimuth_deg", "must lie in (-360, 360] deg, got " + number_text(m.azimuth_deg));
  const PitchProgram& p = m.pitch;
  if (!(std::isfinite(p.rise_duration_s) && p.rise_duration_s >= 0.0)) {
    throw InputError(f, "pitch_program.rise_duration_s", "must be non-negative, got " + number_text(p.rise_duration_s));
  }
  if (!(std::isfinite(p.kick_duration_s) && p.kick_duration_s >= 0.0)) {
    throw InputError(f, "pitch_program.kick_duration_s", "must be non-negative, got " + number_text(p.kick_duration_s));
  }
  if (!(std::isfinite(p.kick_angle_deg) && p.kick_angle_deg >= 0.0 && p.kick_angle_deg < 90.0)) {
    throw InputError(f, "pitch_program.kick_angle_deg", "must lie in [0, 90), got " + number_text(p.kick_angle_deg));
  }
  if (!(std::isfinite(p.gravity_turn_bias_deg) && std::fabs(p.gravity_turn_bias_deg) < 90.0)) {
    throw InputError(f, "dispersions.pitch_bias_deg", "must lie in (-90, 90) deg, got " + number_text(p.gravity_turn_bias_deg));
  }
  if (!(std::isfinite(p.initial_speed_mps) && p.initial_speed_mps >= 0.0 && p.initial_speed_mps < 1000.0)) {
    throw InputError(f, "pitch_program.initial_speed_mps", "must lie in [0, 1000) m/s, got " + number_text(p.initial_speed_mps));
  }
  if (!(std::isfinite(p.initial_flight_angle_deg) && p.initial_flight_angle_deg >= 0.0 &&
        p.initial_flight_angle_deg < 90.0)) {
    throw InputError(f, "pitch_program.initial_flight_angle_deg", "must lie in [0, 90) degrees, got " + number_text(p.initial_flight_angle_deg));
  }
  if (m.wind) m.wind->validate();
  const double off = m.staging.separation_offset_s;
  double shortest = m.vehicle.stages[0].burn_time_s;
  for (const Stage& s : m.vehicle.stages) shortest = std::min(shortest, s.burn_time_s);
  if (!(std::isfinite(off) && off > -shortest)) {
    throw InputError(f, "staging.separation_offset_s",
                     "must be finite and greater than minus the shortest burn time (" + number_text(shortest) + " s), got " + number_text(off));
  }
  // The booster timeline against the thrust ends this offset gives (validate()
  // checked it with offset 0).
  if (off != 0.0) m.vehicle.validate_timeline(f, off);
  const auto& coast = m.staging.coast_before_s;
  if (!coast.empty() && coast.size() != m.vehicle.stages.size())
    throw InputError(f, "staging.coast_before_s", "needs one value per stage, got " + std::to_string(coast.size()));
  for (std::size_t k = 0; k < coast.size(); ++k)
    if (!(std::isfinite(coast[k]) && coast[k] >= 0.0 && (k > 0 || coast[k] == 0.0)))
      throw InputError(f, "staging.coast_before_s[" + std::to_string(k) + "]",
                       k == 0 ? "must be 0 (stage 1 ignites at lift-off)" : "must be finite and not negative");
  const double stage1_end = m.vehicle.stages[0].burn_time_s + std::min(0.0, off);
  if (p.rise_duration_s + p.kick_duration_s >= stage1_end) {
    throw InputError(f, "pitch_program", "the vertical rise and kick (" + number_text(p.rise_duration_s + p.kick_duration_s) +
                                             " s) must end before stage 1 stops thrusting (" + number_text(stage1_end) + " s)");
  }
  if (p.kick_angle_deg == 0.0 && p.kick_duration_s > 0.0) {
    // A zero kick leaves the vehicle vertical: the gravity turn never starts.
    throw InputError(f, "pitch_program.kick_angle_deg", "is 0: without a pitch-over the vehicle climbs vertically and never turns");
  }
}

}  // namespace

SimulationResult simulate(const Mission& mission, const SimOptions& options) {
  options.validate(mission.source);
  if (mission.steering_table) {
    const SteeringTable& table = *mission.steering_table;
    table.validate();
    Mission m = mission;
    if (table.from_liftoff()) {  // the table replaces the rise and the kick
      m.pitch.rise_duration_s = m.pitch.kick_duration_s = 0.0;
      m.pitch.initial_speed_mps = m.pitch.initial_flight_angle_deg = 0.0;
    }
    validate_mission(m);
    const int phases = static_cast<int>(m.vehicle.burn_phases(m.staging.separation_offset_s).size());
    if (table.burns() != 0 && table.burns() != phases)
      throw InputError(table.source, "column burn",
                       "the table steers " + std::to_string(table.burns()) + " burn phases, the vehicle has " +
                           std::to_string(phases));
    const TableSteering law(table, m.earth);
    return Runner(m, options, &law).run();
  }
  validate_mission(mission);
  return Runner(mission, options, nullptr).run();
}

SimulationResult simulate_coast(const Mission& mission, const SimOptions& options, double t_s,
                                const Vec7<double>& x_eci) {
  options.validate(mission.source);
  validate_mission(mission);
  if (!(std::isfinite(t_s) && x_eci.allFinite() && x_eci(cart::kMass) > 0.0))
    throw InputError(mission.source, "state", "a coasting body needs a finite time and state and a positive mass");
  return Runner(mission, options, nullptr).run_coast(t_s, x_eci);
}

SimulationResult simulate(const Mission& mission, const SimOptions& options,
                          const SteeringLaw& steering) {
  options.validate(mission.source);
  validate_mission(mission);
  return Runner(mission, options, &steering).run();
}

}  // namespace ascendo
