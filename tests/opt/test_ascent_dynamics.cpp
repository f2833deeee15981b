// One force model for both consumers (include/ascendo/opt/ascent_dynamics.hpp): the
// collocation's burn and coast dynamics and the simulator's right-hand side
// (flight_rate) evaluated at the same states with the same models agree to rounding,
// lift and the rest state on the pad included; and their forces against a hand
// evaluation of gravity, thrust, drag and lift.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/frames.hpp"
#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/environment/gravity.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/sim/simulator.hpp"
#include "ascendo/vehicle/smooth_cd.hpp"

namespace {

using namespace ascendo;

struct Models {
  Mission mission;
  ExponentialAtmosphere atm{1.1, 7600.0, 250.0};
  SmoothCd cd = SmoothCd::from_json(std::string(ASCENDO_SOURCE_DIR) + "/data/fits/cd_paper.json");
  Models() {
    mission = load_default_case().mission;
    mission.atmosphere = atm;  // both consumers fly the same smooth models
    mission.vehicle.aero.cd_model = cd;
    mission.vehicle.aero.cl = 0.1;
  }
  opt::BurnDynamics<ExponentialAtmosphere, SmoothCd> burn(double thrust, double mdot) const {
    return {mission.earth, atm, {cd, mission.vehicle.aero.cl, mission.vehicle.aero.reference_area_m2}, thrust, mdot, {}};
  }
  opt::CoastDynamics<ExponentialAtmosphere, SmoothCd> coast() const {
    return {mission.earth, atm, {cd, mission.vehicle.aero.cl, mission.vehicle.aero.reference_area_m2}, {}};
  }
};

// A state at altitude h with Earth-relative speed V at flight angle g from the
// vertical towards azimuth a, at latitude/longitude (lat, lon).
Vec7<double> state(const Mission& m, double h, double V, double g_deg, double a_deg, double lat, double lon, double mass) {
  Vec7<double> s;
  s << m.earth.radius_m + h, deg_to_rad(lat), deg_to_rad(lon), V, deg_to_rad(g_deg), deg_to_rad(a_deg), mass;
  return spherical_to_cartesian_eci(m.earth, 0.0, s);
}

// Agreement to `rel` of each block's size (position rates, accelerations, mass rate):
// an acceleration component can be a small difference of large terms.
void expect_close(const Vec7<double>& a, const Vec7<double>& b, double rel) {
  const double sv = b.head<3>().norm() + 1e-3, sa = b.segment<3>(3).norm() + 10.0, sm = std::fabs(b(6)) + 1e-3;
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(a(i), b(i), rel * (i < 3 ? sv : i < 6 ? sa : sm)) << "component " << i;
}

TEST(AscentDynamics, BurnAndSimulatorRatesAgreeAtTheSameStates) {
  const Models m;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> h(0.0, 150e3), V(1.0, 7800.0), g(0.5, 120.0), a(0.0, 360.0),
      lat(-60.0, 60.0), lon(-180.0, 180.0), mass(300.0, 60000.0), c(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Vec7<double> x = state(m.mission, h(rng), V(rng), g(rng), a(rng), lat(rng), lon(rng), mass(rng));
    const Vec3<double> u = Vec3<double>(c(rng), c(rng), c(rng)).normalized();
    const double thrust = 8.3e5, mdot = 386.0;
    Vec7<double> d_opt;
    m.burn(thrust, mdot)(0.0, x.data(), u.data(), static_cast<const double*>(nullptr), d_opt.data());
    expect_close(d_opt, flight_rate(m.mission, x, u, thrust, mdot), 1e-14);
    Vec7<double> d_coast;
    const double* none = nullptr;
    m.coast()(0.0, x.data(), none, none, d_coast.data());
    expect_close(d_coast, flight_rate(m.mission, x, Vec3<double>::Zero(), 0.0, 0.0), 1e-14);
  }
}

TEST(AscentDynamics, RatesAgreeOnThePadAtRest) {
  const Models m;
  const Vec7<double> x = liftoff_state(m.mission);
  const Vec3<double> up = x.head<3>().normalized();
  Vec7<double> d;
  m.burn(8.3e5, 386.0)(0.0, x.data(), up.data(), static_cast<const double*>(nullptr), d.data());
  ASSERT_TRUE(d.allFinite());
  expect_close(d, flight_rate(m.mission, x, up, 8.3e5, 386.0), 1e-14);
  // At rest relative to the air there is no drag or lift: thrust and gravity alone.
  const Vec3<double> g = gravity_cartesian(m.mission.earth, Vec3<double>(x.head<3>()));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d(3 + i), g(i) + 8.3e5 / x(6) * up(i), 1e-12);
}

// Against a hand evaluation: drag q A Cd(M) against v_rel, lift q A CL normal to it in
// the vertical plane, towards the local vertical.
TEST(AscentDynamics, DragAndLiftByHand) {
  const Models m;
  const Vec7<double> x = state(m.mission, 12e3, 600.0, 60.0, 45.0, 12.0, -72.0, 40000.0);
  const Vec3<double> r = x.head<3>(), v = x.segment<3>(3);
  const Vec3<double> vr = relative_velocity(m.mission.earth, r, v);
  const auto air = m.atm.at(r.norm() - m.mission.earth.radius_m);
  const double q = 0.5 * air.density_kgpm3 * vr.squaredNorm();
  const double qA = q * m.mission.vehicle.aero.reference_area_m2;
  const Vec3<double> along = vr.normalized();
  const Vec3<double> up = r.normalized();
  const Vec3<double> normal = (up - up.dot(along) * along).normalized();
  const double cd = m.cd(vr.norm() / air.speed_of_sound_mps);
  const Vec3<double> force = -qA * cd * along + qA * 0.1 * normal;
  Vec7<double> d;
  const double* none = nullptr;
  m.coast()(0.0, x.data(), none, none, d.data());
  const Vec3<double> g = gravity_cartesian(m.mission.earth, r);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d(3 + i), g(i) + force(i) / x(6), 1e-12) << i;
  EXPECT_EQ(d(6), 0.0);
  // Lift points up (towards the local vertical) for CL > 0 at a climbing state.
  EXPECT_GT((Vec3<double>(d.segment<3>(3)) - g).dot(normal), 0.0);
}

// A throttled engine with a nozzle exit area: the collocation's burn dynamics and the
// simulator's right-hand side fed the same phase (Vehicle::burn_phases) agree, and the
// thrust is tau T_vac - p A_e at the state's pressure.
TEST(AscentDynamics, ThrottledEngineWithExitAreaAgrees) {
  Models m;
  Stage& s1 = m.mission.vehicle.stages[0];
  s1.exit_area_m2 = 0.05;
  s1.throttle = ThrottleSchedule({{0.0, 1.0}, {20.0, 0.7}}, "test", "throttle");
  const BurnPhase bp = m.mission.vehicle.burn_phases().front();
  auto burn = m.burn(bp.thrust_N, bp.mdot_kgps);
  burn.engine = bp;
  burn.ignition_time_s = 0.0;
  for (double t : {5.0, 14.0, 30.0}) {
    const Vec7<double> x = state(m.mission, 1000.0 * t, 30.0 * t, 10.0, 90.0, 11.0, -72.0, 40000.0);
    double vac = 0.0, mdot = 0.0;
    bp.vacuum_thrust_at(t, vac, mdot);
    const double tau = t < 20.0 ? 1.0 - 0.3 * t / 20.0 : 0.7;
    EXPECT_NEAR(vac, tau * bp.thrust_N, 1e-9 * bp.thrust_N);
    EXPECT_NEAR(mdot, tau * bp.mdot_kgps, 1e-12 * bp.mdot_kgps);
    const Vec3<double> u = x.segment<3>(3).normalized();
    Vec7<double> d;
    const double* none = nullptr;
    burn(t, x.data(), u.data(), none, d.data());
    const Vec7<double> sim = flight_rate(m.mission, x, u, vac, mdot, bp.exit_area_m2);
    expect_close(d, sim, 1e-12);
    // The pressure term alone: the same state with and without the exit area.
    const Vec7<double> bare = flight_rate(m.mission, x, u, vac, mdot);
    const double p = m.atm.at(x.head<3>().norm() - m.mission.earth.radius_m).pressure_Pa;
    EXPECT_NEAR((bare - sim).segment<3>(3).dot(u) * x(6), p * 0.05, 1e-6 * p * 0.05 + 1e-9);
  }
}

// The optimiser sees a timed jettison as a mass step at a phase boundary; it refuses
// altitude and pressure triggers, and a throttle on a stage whose ignition it chooses.
TEST(AscentProgramEngines, JettisonAndThrottleInTheProgram) {
  Mission m = load_default_case().mission;
  Jettison j;
  j.name = "fairing";
  j.mass_kg = 20.0;
  j.value = 10.0;
  j.stage = 2;
  m.vehicle.jettisons.push_back(j);
  const auto plain = opt::program_burns(load_default_case().mission, opt::ProgramOptions{}, 0.0);
  const auto burns = opt::program_burns(m, opt::ProgramOptions{}, 0.0);
  ASSERT_EQ(burns.size(), plain.size() + 1);
  EXPECT_NEAR(burns[1].nominal_duration_s, 10.0, 1e-12);
  EXPECT_NEAR(burns[1].dropped_kg, 20.0, 1e-12);
  EXPECT_NEAR(burns[1].nominal_duration_s + burns[2].nominal_duration_s, plain[1].nominal_duration_s, 1e-9);
  m.vehicle.jettisons[0].trigger = Jettison::Trigger::kAltitude;
  m.vehicle.jettisons[0].value = 1e5;
  try {
    (void)opt::program_burns(m, opt::ProgramOptions{}, 0.0);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "vehicle.jettison[0].altitude_m");
  }
  Mission t = load_default_case().mission;
  t.vehicle.stages[1].throttle = ThrottleSchedule({{0.0, 0.8}}, "test", "throttle");
  const auto tb = opt::program_burns(t, opt::ProgramOptions{}, 0.0);
  EXPECT_NEAR(tb[1].ignition_time_s, t.vehicle.stages[0].burn_time_s, 1e-12);
  opt::ProgramOptions coast;
  coast.coast_max_s = {0.0, 30.0, 0.0};
  try {
    (void)opt::program_burns(t, coast, 0.0);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "vehicle.stages[1].throttle");
  }
}

// A throttle schedule's corners cut its stage into phases (Vehicle::burn_phases);
// the program gives them the segments of one burn in proportion to their durations
// (at least the minimum each), so the corners are mesh nodes and the mesh of the
// stage keeps its size; the other stages keep segments_per_burn.
TEST(AscentProgramEngines, ThrottleCornersShareTheSegmentsOfTheBurn) {
  Mission t = load_default_case().mission;
  const double bt = t.vehicle.stages[1].burn_time_s;
  t.vehicle.stages[1].throttle =
      ThrottleSchedule({{0.0, 1.0}, {0.25 * bt, 1.0}, {0.5 * bt, 0.8}}, "test", "throttle");
  t.vehicle.stages[1].burn_time_s = t.vehicle.stages[1].throttle.time_for_integral(bt);
  opt::ProgramOptions o;
  o.segments_per_burn = 20;
  const auto plain = opt::program_burns(load_default_case().mission, o, 0.0);
  const auto burns = opt::program_burns(t, o, 0.0);
  ASSERT_EQ(burns.size(), plain.size() + 2);
  for (const auto& b : plain) EXPECT_EQ(b.segments, 20);
  EXPECT_EQ(burns[0].segments, 20);
  EXPECT_EQ(burns.back().segments, 20);
  // Stage 2: 0.25 bt, 0.25 bt and the rest of its (longer) burn.
  const double d2 = t.vehicle.stages[1].burn_time_s;
  EXPECT_NEAR(burns[1].nominal_duration_s, 0.25 * bt, 1e-9);
  EXPECT_NEAR(burns[2].nominal_duration_s, 0.25 * bt, 1e-9);
  EXPECT_NEAR(burns[3].nominal_duration_s, d2 - 0.5 * bt, 1e-9);
  int sum = 0;
  for (int k = 1; k <= 3; ++k) {
    EXPECT_EQ(burns[k].stage, 2);
    EXPECT_EQ(burns[k].segments, static_cast<int>(std::lround(20.0 * burns[k].nominal_duration_s / d2)));
    EXPECT_GE(burns[k].segments, opt::ProgramOptions::kMinSegmentsPerBurn);
    sum += burns[k].segments;
  }
  EXPECT_NEAR(sum, 20, 1);
}

}  // namespace
