// The simulator flying liquid engines and jettisons (vehicle/engine.hpp,
// vehicle/vehicle.hpp): a throttled burn in field-free space against the rocket
// equation and the hand-integrated mass history; jettisons at a time, an altitude and
// a falling dynamic pressure: the mass steps by the dropped mass at the event, the
// velocity does not, and the event lies where its trigger says.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ascendo/dynamics/ascent.hpp"
#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

using namespace ascendo;

const FlightEvent* find_event(const SimulationResult& r, EventKind k, int stage = 0) {
  for (const FlightEvent& e : r.events)
    if (e.kind == k && e.body == 0 && (stage == 0 || e.stage == stage)) return &e;
  return nullptr;
}

// The paper's three-stage rocket in field-free space: gravity parameter 1 m^3/s^2 (an
// acceleration of 2e-14 m/s^2 at the surface), no J2, no rotation, air of density
// 1e-30 kg/m^3 (no drag, no pressure thrust). The thrust follows the Earth-relative
// velocity, radial from the pad: every burn is a straight line.
Mission field_free() {
  Mission m = load_default_case().mission;
  m.earth.mu_m3ps2 = 1.0;
  m.earth.j2 = 0.0;
  m.earth.omega_radps = 0.0;
  m.atmosphere = ExponentialAtmosphere(1e-30, 7200.0, 288.15);
  m.pitch = PitchProgram{5.0, 1.0, 0.0, 0.0, 0.0};
  m.staging = StagingPlan{};
  return m;
}

SimOptions quiet(double step_s = 1.0) {
  SimOptions o;
  o.propagate_stages = false;
  o.output_step_s = step_s;
  return o;
}

// Stage 1 throttled to 60 % from 20 s to 40 s (ramps of 10 s each way), its burn
// lengthened until its propellant is exhausted.
TEST(EngineFlight, ThrottledBurnFollowsTheRocketEquation) {
  Mission m = field_free();
  Stage& s1 = m.vehicle.stages[0];
  const double full_s = s1.burn_time_s, mdot = s1.mdot_kgps();
  s1.throttle = ThrottleSchedule({{0.0, 1.0}, {10.0, 0.6}, {30.0, 0.6}, {40.0, 1.0}}, "test", "throttle");
  // By hand: the integral of the throttle to 40 s is 8 + 12 + 8 = 28 s of full thrust.
  s1.burn_time_s = 40.0 + (full_s - 28.0);
  EXPECT_NEAR(s1.mdot_kgps(), mdot, 1e-12 * mdot);
  const SimulationResult r = simulate(m, quiet());
  const FlightEvent* bo = find_event(r, EventKind::kBurnout, 1);
  ASSERT_NE(bo, nullptr);
  EXPECT_NEAR(bo->at.t_s, s1.burn_time_s, 1e-9);
  // Mass history: m0 - mdot x integral of the throttle, at 25 s (integral 8 + 0.6 x 15).
  const double m0 = m.vehicle.liftoff_mass_kg();
  bool seen = false;
  for (const FlightPoint& p : r.bodies[0].samples)
    if (std::fabs(p.t_s - 25.0) < 1e-9) {
      EXPECT_NEAR(p.mass_kg, m0 - mdot * (8.0 + 0.6 * 15.0), 1e-4);
      seen = true;
    }
  EXPECT_TRUE(seen);
  EXPECT_NEAR(bo->at.mass_kg, m0 - s1.propellant_kg, 1e-3);  // the integrator's mass error
  // Speed at the last burnout against sum ve ln(m_ignition / m_burnout), stage by stage.
  double dv = 0.0;
  for (std::size_t k = 0; k < m.vehicle.stages.size(); ++k) {
    const double mi = m.vehicle.ignition_mass_kg(k);
    dv += m.vehicle.stages[k].exhaust_velocity_mps * std::log(mi / (mi - m.vehicle.stages[k].propellant_kg));
  }
  ASSERT_TRUE(r.injection.has_value());
  EXPECT_NEAR(r.injection->inertial_speed_mps, dv, 1e-6 * dv);
  EXPECT_NEAR(m.vehicle.ideal_delta_v_mps(), dv, 1e-9 * dv);
}

// Throttling changes the speed history but not the field-free final speed: a check
// that the throttle reaches the force model and not only the mass.
TEST(EngineFlight, ThrottleSlowsTheClimbButNotTheFinalSpeed) {
  Mission a = field_free();
  Mission b = a;
  Stage& s1 = b.vehicle.stages[0];
  s1.throttle = ThrottleSchedule({{0.0, 0.8}}, "test", "throttle");
  s1.burn_time_s /= 0.8;
  const SimulationResult ra = simulate(a, quiet()), rb = simulate(b, quiet());
  const FlightEvent* ba = find_event(ra, EventKind::kBurnout, 1);
  const FlightEvent* bb = find_event(rb, EventKind::kBurnout, 1);
  ASSERT_TRUE(ba && bb);
  EXPECT_NEAR(bb->at.t_s, ba->at.t_s / 0.8, 1e-9);
  EXPECT_NEAR(bb->at.inertial_speed_mps, ba->at.inertial_speed_mps, 1e-6 * ba->at.inertial_speed_mps);
  // The same speed against burnt mass, reached 1/0.8 times later: 1.25 times the height.
  EXPECT_NEAR(bb->at.altitude_m, ba->at.altitude_m / 0.8, 1e-6 * ba->at.altitude_m);
}

// A fairing of 20 kg dropped 10 s after the ignition of stage 2 of the paper's rocket.
TEST(EngineFlight, TimedJettisonStepsTheMassNotTheVelocity) {
  const Mission plain = load_default_case().mission;
  Mission m = plain;
  Jettison j;
  j.name = "fairing";
  j.mass_kg = 20.0;
  j.value = 10.0;
  j.stage = 2;
  m.vehicle.jettisons.push_back(j);
  EXPECT_NEAR(m.vehicle.liftoff_mass_kg(), plain.vehicle.liftoff_mass_kg() + 20.0, 1e-9);
  EXPECT_NEAR(m.vehicle.ignition_mass_kg(1), plain.vehicle.ignition_mass_kg(1) + 20.0, 1e-9);
  EXPECT_NEAR(m.vehicle.ignition_mass_kg(2), plain.vehicle.ignition_mass_kg(2), 1e-9);
  const SimulationResult r = simulate(m, quiet(0.01));
  const FlightEvent* e = find_event(r, EventKind::kJettison);
  const FlightEvent* ig = find_event(r, EventKind::kIgnition, 2);
  ASSERT_TRUE(e && ig);
  EXPECT_EQ(e->jettison, 1);
  EXPECT_EQ(e->stage, 2);
  EXPECT_NEAR(e->at.t_s, ig->at.t_s + 10.0, 1e-9);
  // After the drop the vehicle's mass is the plain rocket's at the same time.
  const SimulationResult p = simulate(plain, quiet(0.01));
  ASSERT_TRUE(r.injection && p.injection);
  EXPECT_NEAR(r.injection->mass_kg, p.injection->mass_kg, 1e-6);
  // The samples around the event: the mass steps by 20 kg less 0.01 s of burning, the
  // velocity changes by the thrust acceleration over 0.01 s only.
  const auto& s = r.bodies[0].samples;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    if (s[i].event != EventKind::kJettison) continue;
    const FlightPoint &before = s[i - 1], &at = s[i], &after = s[i + 1];
    const double mdot = m.vehicle.stages[1].mdot_kgps();
    EXPECT_NEAR(before.mass_kg - after.mass_kg, 20.0 + mdot * (after.t_s - before.t_s), 1e-6);
    const double accel = m.vehicle.stages[1].thrust_N() / after.mass_kg;
    const double dv = (after.x_eci.segment<3>(3) - at.x_eci.segment<3>(3)).norm();
    EXPECT_LT(dv, 1.2 * accel * (after.t_s - at.t_s) + 1e-9);
  }
}

// Altitude and falling dynamic pressure triggers: the event lies on its value.
TEST(EngineFlight, AltitudeAndPressureTriggersFireOnTheirValues) {
  Mission m = load_default_case().mission;
  Jettison a;
  a.name = "fairing";
  a.mass_kg = 15.0;
  a.trigger = Jettison::Trigger::kAltitude;
  a.value = 80000.0;
  Jettison q;
  q.name = "cover";
  q.mass_kg = 2.0;
  q.trigger = Jettison::Trigger::kDynamicPressureBelow;
  q.value = 5000.0;
  m.vehicle.jettisons = {a, q};
  const SimulationResult r = simulate(m, quiet());
  int seen = 0;
  const FlightEvent* mq = r.max_q();
  ASSERT_NE(mq, nullptr);
  for (const FlightEvent& e : r.events) {
    if (e.kind != EventKind::kJettison) continue;
    ++seen;
    if (e.jettison == 1) {
      EXPECT_NEAR(e.at.altitude_m, 80000.0, 1e-3);
    }
    if (e.jettison == 2) {
      EXPECT_NEAR(e.at.dynamic_pressure_pa, 5000.0, 1e-3);
      EXPECT_GT(e.at.t_s, mq->at.t_s);  // falling through the value, after max q
    }
  }
  EXPECT_EQ(seen, 2);
  ASSERT_TRUE(r.injection.has_value());
  const SimulationResult plain = simulate(load_default_case().mission, quiet());
  EXPECT_NEAR(r.injection->mass_kg, plain.injection->mass_kg, 1e-6);
}

// The falling-q trigger watches the q of the force model: the dispersed density
// (density_scale) and the velocity relative to the air in a wind. Recomputed here
// from the atmosphere table at the event's altitude, the scale, and v − ω × r − wind.
//
// The paper case in air 1.25 times denser than the table with a constant 40 m/s wind
// towards the east, dropping one mass by `trigger`, flown; and the independent
// recomputation of the flown density and air-relative speed at a state.
struct WindyDrop {
  static constexpr double kScale = 1.25, kEastMps = 40.0;
  Mission m = load_default_case().mission;
  SimulationResult r;
  explicit WindyDrop(Jettison::Trigger trigger, double value) {
    m.density_scale = kScale;
    WindProfile w;
    w.altitude_m = {0.0};
    w.east_mps = {kEastMps};
    w.north_mps = {0.0};
    m.wind = w;
    Jettison j;
    j.name = "cover";
    j.mass_kg = 2.0;
    j.trigger = trigger;
    j.value = value;
    m.vehicle.jettisons = {j};
    r = simulate(m, quiet());
  }
  double altitude_m(const Vec7<double>& x) const { return x.head<3>().norm() - m.earth.radius_m; }  // the sphere
  double table_density(const Vec7<double>& x) const {
    return atmosphere_at(m.atmosphere_model(), altitude_m(x)).density_kgpm3;
  }
  Vec3<double> ground_velocity(const Vec7<double>& x) const {
    const Vec3<double> pos = x.head<3>();
    return Vec3<double>(x.segment<3>(3)) - Vec3<double>(0.0, 0.0, m.earth.omega_radps).cross(pos);
  }
  double air_speed(const Vec7<double>& x) const {
    const Vec3<double> pos = x.head<3>();
    const Vec3<double> east = Vec3<double>(0.0, 0.0, 1.0).cross(pos).normalized();
    return (ground_velocity(x) - kEastMps * east).norm();
  }
};

TEST(EngineFlight, PressureTriggerUsesTheDispersedAirAndTheWind) {
  const WindyDrop d(Jettison::Trigger::kDynamicPressureBelow, 5000.0);
  const FlightEvent* e = find_event(d.r, EventKind::kJettison);
  ASSERT_NE(e, nullptr);
  const double rho = d.table_density(e->at.x_eci), speed = d.air_speed(e->at.x_eci);
  EXPECT_NEAR(0.5 * WindyDrop::kScale * rho * speed * speed, 5000.0, 0.05);
  // The undispersed still air gives another q there: the trigger would fire elsewhere.
  EXPECT_GT(std::fabs(0.5 * rho * d.ground_velocity(e->at.x_eci).squaredNorm() - 5000.0), 500.0);
}

// The free-molecular heat-flux trigger: the drop where ½ρ|v_rel|³ of the flown air falls
// through the value, recomputed as above; after the flux's peak, and not where q
// would put it (the flux is q times the speed, a few km/s).
TEST(EngineFlight, HeatFluxTriggerFiresWhereHalfRhoVCubedFallsThroughItsValue) {
  const WindyDrop d(Jettison::Trigger::kHeatFluxBelow, 1135.0);
  const FlightEvent* e = find_event(d.r, EventKind::kJettison);
  ASSERT_NE(e, nullptr);
  const double rho = WindyDrop::kScale * d.table_density(e->at.x_eci), speed = d.air_speed(e->at.x_eci);
  EXPECT_NEAR(0.5 * rho * speed * speed * speed, 1135.0, 0.05);
  const FlightEvent* mq = d.r.max_q();
  ASSERT_NE(mq, nullptr);
  EXPECT_GT(e->at.t_s, mq->at.t_s);
  EXPECT_GT(d.altitude_m(e->at.x_eci), 60e3);
  EXPECT_LT(0.5 * rho * speed * speed, 1.0);
  ASSERT_TRUE(d.r.injection.has_value());
  EXPECT_LT(e->at.t_s, d.r.injection->t_s);
}

TEST(EngineFlight, JettisonInputIsCheckedByFileAndKey) {
  const std::string base =
      "[site]\nlatitude_deg = 5.2\nlongitude_deg = -52.8\n[flight]\nazimuth_deg = 90.0\n"
      "[models]\natmosphere = \"us1976\"\n"
      "[vehicle]\npayload_kg = 500.0\ndiameter_m = 2.0\ncd_constant = 0.3\n"
      "[[vehicle.stages]]\npropellant_kg = 20000.0\nstructure_kg = 2000.0\nisp_vac_s = 300.0\nburn_time_s = 100.0\n"
      "[[vehicle.jettison]]\nname = \"fairing\"\nmass_kg = 100.0\n";
  struct Case {
    std::string keys, key, words;
  } cases[] = {
      {"time_s = 100.0\n", "vehicle.jettison[0].time_s", "within its stage's burn"},
      {"time_s = 20.0\naltitude_m = 1e5\n", "vehicle.jettison[0].altitude_m", "exactly one"},
      {"\n", "vehicle.jettison[0].time_s", "exactly one"},
      {"altitude_m = 1e5\nstage = 1\n", "vehicle.jettison[0].stage", "time_s only"},
      {"time_s = 20.0\nstage = 2\n", "vehicle.jettison[0].stage", "core stage"},
      {"dynamic_pressure_below_pa = -1.0\n", "vehicle.jettison[0].dynamic_pressure_below_pa", "must lie"},
      {"heat_flux_below_w_m2 = 0.0\n", "vehicle.jettison[0].heat_flux_below_w_m2", "must lie"},
      {"heat_flux_below_w_m2 = 1135.0\naltitude_m = 1e5\n", "vehicle.jettison[0].heat_flux_below_w_m2", "exactly one"},
      {"heat_flux_below_w_m2 = 1135.0\nstage = 1\n", "vehicle.jettison[0].stage", "time_s only"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.keys);
    try {
      const CaseFile f = parse_case_text(base + c.keys, "drop.toml", "");
      (void)simulate(f.mission, f.sim);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "drop.toml");
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(std::string(e.problem()).find(c.words), std::string::npos) << e.what();
    }
  }
  const std::string bad_mass =
      "[site]\nlatitude_deg = 5.2\nlongitude_deg = -52.8\n[flight]\nazimuth_deg = 90.0\n[models]\natmosphere = \"us1976\"\n"
      "[vehicle]\npayload_kg = 500.0\ndiameter_m = 2.0\ncd_constant = 0.3\n"
      "[[vehicle.stages]]\npropellant_kg = 20000.0\nstructure_kg = 2000.0\nisp_vac_s = 300.0\nburn_time_s = 100.0\n"
      "[[vehicle.jettison]]\nmass_kg = 0.0\ntime_s = 20.0\n";
  try {
    (void)parse_case_text(bad_mass, "drop.toml", "");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "vehicle.jettison[0].mass_kg") << e.what();
  }
}

}  // namespace
