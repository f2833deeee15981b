// The forward simulator against the rocket equation, conservation of mass,
// event definitions, a second integrator and its own tolerance sequence.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "ascendo/core/angles.hpp"
#include "ascendo/dynamics/cartesian.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/calibration.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

using namespace ascendo;

CaseFile paper() { return load_default_case(); }

TEST(Simulator, FieldFreeVerticalFlightFollowsRocketEquationThroughStaging) {
  CaseFile c = paper();
  Mission& m = c.mission;
  m.earth.mu_m3ps2 = 1e-3;  // gravity negligible
  m.earth.j2 = 0.0;
  m.earth.omega_radps = 0.0;
  m.vehicle.aero.cd_model = CdTable({0.0, 1.0}, {0.0, 0.0});
  m.pitch.kick_duration_s = 0.0;  // stays vertical: thrust along the velocity
  c.sim.propagate_stages = false;
  c.sim.rtol = 1e-12;  // the check is on the physics, not on the default tolerance
  c.sim.atol_position_m = 1e-6;
  c.sim.atol_velocity_mps = 1e-9;
  c.sim.atol_mass_kg = 1e-8;
  const SimulationResult r = simulate(m, c.sim);
  double dv = 0.0;
  for (std::size_t k = 0; k < m.vehicle.stages.size(); ++k) {
    const Stage& s = m.vehicle.stages[k];
    const double m0 = m.vehicle.ignition_mass_kg(k);
    dv += s.exhaust_velocity_mps * std::log(m0 / (m0 - s.propellant_kg));
    const FlightEvent* bo = r.find(EventKind::kBurnout, 0, static_cast<int>(k) + 1);
    ASSERT_NE(bo, nullptr);
    EXPECT_NEAR(bo->at.speed_mps, dv, 1e-7 * dv) << "stage " << k + 1;
    EXPECT_NEAR(bo->at.mass_kg, m0 - s.propellant_kg, 1e-6);
  }
  EXPECT_NEAR(dv, m.vehicle.ideal_delta_v_mps(), 1e-9 * dv);
  EXPECT_NEAR(r.injection->flight_angle_deg, 0.0, 1e-6);
}

TEST(Simulator, PaperCaseReachesOrbitWithConsistentEvents) {
  const CaseFile c = paper();
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_TRUE(r.reached_orbit()) << r.termination;
  const Vehicle& v = c.mission.vehicle;
  // Mass bookkeeping: the payload and the last structure reach orbit.
  EXPECT_NEAR(r.injection->mass_kg, v.payload_kg + v.stages.back().structure_kg, 1e-6);
  EXPECT_NEAR(r.injection->t_s, v.stages[0].burn_time_s + v.stages[1].burn_time_s + v.stages[2].burn_time_s, 1e-9);
  // Both lower stages fall back to the sea; each impact is at altitude 0.
  for (int k = 1; k <= 2; ++k) {
    int body = -1;
    for (std::size_t b = 0; b < r.bodies.size(); ++b) if (r.bodies[b].stage == k) body = static_cast<int>(b);
    ASSERT_GE(body, 0);
    const FlightEvent* imp = r.find(EventKind::kImpact, body);
    ASSERT_NE(imp, nullptr) << "stage " << k;
    EXPECT_NEAR(imp->at.altitude_m, -0.01, 1e-3);  // impact is declared 1 cm down
    EXPECT_NEAR(imp->at.mass_kg, v.stages[k - 1].structure_kg, 1e-9);
    // Apogee: the radial velocity vanishes there.
    const FlightEvent* ap = r.find(EventKind::kApogee, body);
    ASSERT_NE(ap, nullptr);
    const Vec3<double> rr = ap->at.x_eci.head<3>(), vv = ap->at.x_eci.segment<3>(3);
    EXPECT_LT(std::fabs(rr.dot(vv) / rr.norm()), 1e-6);
    EXPECT_LT(ap->at.t_s, imp->at.t_s);
  }
  // Max q is a maximum of the sampled dynamic pressure.
  const FlightEvent* q = r.max_q();
  ASSERT_NE(q, nullptr);
  for (const FlightPoint& p : r.bodies[0].samples) {
    EXPECT_LE(p.dynamic_pressure_pa, q->at.dynamic_pressure_pa * (1.0 + 1e-9));
  }
}

TEST(Simulator, UnburntPropellantFallsWithEarlySeparation) {
  CaseFile c = paper();
  c.mission.staging.separation_offset_s = -5.0;
  const SimulationResult r = simulate(c.mission, c.sim);
  const Stage& s1 = c.mission.vehicle.stages[0];
  ASSERT_GE(r.bodies.size(), 2u);
  EXPECT_NEAR(r.bodies[1].samples.front().mass_kg, s1.structure_kg + 5.0 * s1.mdot_kgps(), 1e-9);
  const FlightEvent* sep = r.find(EventKind::kSeparation, 0, 1);
  ASSERT_NE(sep, nullptr);
  EXPECT_NEAR(sep->at.t_s, s1.burn_time_s - 5.0, 1e-9);
  EXPECT_EQ(r.find(EventKind::kBurnout, 0, 1), nullptr);  // stage 1 never burnt out attached
}

TEST(Simulator, IdaAgreesWithCvodeOnInjection) {
  CaseFile c = paper();
  c.sim.propagate_stages = false;
  c.sim.rtol = 1e-11;
  c.sim.atol_position_m = 1e-5;
  c.sim.atol_velocity_mps = 1e-8;
  c.sim.atol_mass_kg = 1e-7;
  const SimulationResult a = simulate(c.mission, c.sim);
  c.sim.integrator = IntegratorKind::kIda;
  const SimulationResult b = simulate(c.mission, c.sim);
  c.sim.integrator = IntegratorKind::kCvodeBdf;
  const SimulationResult d = simulate(c.mission, c.sim);
  const Vec7<double> xa = a.injection->x_eci, xb = b.injection->x_eci, xd = d.injection->x_eci;
  EXPECT_LT((xa.head<3>() - xb.head<3>()).norm() / xa.head<3>().norm(), 1e-6);
  EXPECT_LT((xa.segment<3>(3) - xb.segment<3>(3)).norm() / xa.segment<3>(3).norm(), 1e-6);
  EXPECT_LT((xa.head<3>() - xd.head<3>()).norm() / xa.head<3>().norm(), 1e-6);
  EXPECT_LT((xa.segment<3>(3) - xd.segment<3>(3)).norm() / xa.segment<3>(3).norm(), 1e-6);
}

TEST(Simulator, ToleranceSequenceConverges) {
  CaseFile c = paper();
  c.sim.propagate_stages = false;
  c.sim.output_step_s = 0.0;
  std::vector<Vec7<double>> x;
  for (double rtol : {1e-6, 1e-8, 1e-10, 1e-12}) {
    c.sim.rtol = rtol;
    c.sim.atol_position_m = rtol * 1e6;
    c.sim.atol_velocity_mps = rtol * 1e3;
    c.sim.atol_mass_kg = rtol * 1e4;
    x.push_back(simulate(c.mission, c.sim).injection->x_eci);
  }
  const Vec7<double> ref = x.back();
  double prev = 1e300;
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double err = (x[k].head<3>() - ref.head<3>()).norm();
    EXPECT_LT(err, prev) << k;
    prev = err;
  }
  EXPECT_LT(prev, 1.0);  // rtol 1e-10 is within a metre of rtol 1e-12
}

TEST(Simulator, RejectsInvalidMissionsAndOptions) {
  CaseFile c = paper();
  SimOptions o = c.sim;
  o.rtol = -1.0;
  EXPECT_THROW(simulate(c.mission, o), InputError);
  Mission m = c.mission;
  m.pitch.kick_angle_deg = 95.0;
  EXPECT_THROW(simulate(m, c.sim), InputError);
  m = c.mission;
  m.pitch.rise_duration_s = 200.0;
  EXPECT_THROW(simulate(m, c.sim), InputError);
  m = c.mission;
  m.staging.separation_offset_s = -500.0;
  EXPECT_THROW(simulate(m, c.sim), InputError);
}

}  // namespace

namespace {
TEST(Calibration, DefaultCaseCarriesTheCalibratedKick) {
  // The embedded case's kick angle is the one that puts the injection at the
  // paper's Table 3 radius; recalibrating from a different start finds it again.
  ascendo::CaseFile c = ascendo::load_default_case();
  const double in_file = c.mission.pitch.kick_angle_deg;
  c.mission.pitch.kick_angle_deg = 2.0;
  const ascendo::KickCalibration cal = ascendo::calibrate_kick_angle(c.mission, c.sim, 6649.7e3);
  EXPECT_TRUE(cal.converged);
  EXPECT_LT(std::fabs(cal.error_m), 1.0);
  EXPECT_NEAR(cal.kick_angle_deg, in_file, 1e-7);
  // Sensitivity: 0.01 deg more kick lowers the injection by kilometres.
  c.mission.pitch.kick_angle_deg = in_file + 0.01;
  const ascendo::SimulationResult r = ascendo::simulate(c.mission, c.sim);
  EXPECT_LT(r.injection->r_m, 6649.7e3 - 1e3);
}
}  // namespace

namespace {
// Flying the gravity turn through the external-steering path reproduces the
// built-in law exactly: the two code paths agree.
struct ExplicitGravityTurn final : ascendo::SteeringLaw {
  ascendo::EarthModel earth;
  ascendo::Vec3<double> direction(double, const ascendo::Vec7<double>& x, int) const override {
    const ascendo::Vec3<double> v = ascendo::relative_velocity(
        earth, ascendo::Vec3<double>(x.head<3>()), ascendo::Vec3<double>(x.segment<3>(3)));
    return v.normalized();
  }
};
TEST(Simulator, ExternalSteeringLawReproducesGravityTurn) {
  ascendo::CaseFile c = ascendo::load_default_case();
  c.sim.propagate_stages = false;
  ExplicitGravityTurn law;
  law.earth = c.mission.earth;
  const auto a = ascendo::simulate(c.mission, c.sim);
  const auto b = ascendo::simulate(c.mission, c.sim, law);
  EXPECT_LT((a.injection->x_eci - b.injection->x_eci).norm(), 1e-6);
}
}  // namespace

namespace {
// The smooth fitted models (ascendo fit) in place of the tables: the flight is
// the same to within what the fits' errors allow (Cd within 0.002, density within
// 0.25 %), and the fitted atmosphere is really used.
TEST(Simulator, FittedModelsFlyTheSameAscent) {
  const ascendo::CaseFile table = ascendo::load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/tests/data/cases/good_paper.toml");
  const ascendo::CaseFile smooth = ascendo::load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/tests/data/cases/good_paper_smooth.toml");
  ASSERT_TRUE(std::holds_alternative<ascendo::SmoothAtmosphere>(smooth.mission.atmosphere_model()));
  ASSERT_TRUE(std::holds_alternative<ascendo::SmoothCd>(smooth.mission.vehicle.aero.cd_model));
  const auto a = ascendo::simulate(table.mission, table.sim);
  const auto b = ascendo::simulate(smooth.mission, smooth.sim);
  ASSERT_TRUE(b.reached_orbit());
  const double dr = std::fabs(a.injection->r_m - b.injection->r_m);
  const double dv = std::fabs(a.injection->inertial_speed_mps - b.injection->inertial_speed_mps);
  EXPECT_GT(dr + dv, 0.0);  // a different model, not the same one twice
  // Measured: the fits move the injection by 1.06 m and 1.6 mm/s (docs/reproduction.md,
  // "Smooth fits in place of the tables"). Each flight carries its own integrator
  // error, up to 1.31 m and 3.9 mm/s at the case's tolerances (change at rtol 1e-12,
  // atol 1000 x smaller). Bound: 2 x measured + 2 x the integrator error.
  EXPECT_LT(dr, 2.0 * 1.06 + 2.0 * 1.31);
  EXPECT_LT(dv, 2.0 * 0.0016 + 2.0 * 0.0039);
  // q_max moves by 85 Pa (0.24 %, measured); the fits' own errors bound it: density
  // within 0.25 % below 120 km, Cd within 0.0005 at the nodes, of Cd = 0.281 at
  // Mach 1.5 (0.18 %).
  EXPECT_NEAR(a.max_q()->at.dynamic_pressure_pa, b.max_q()->at.dynamic_pressure_pa,
              (0.0025 + 0.0018) * a.max_q()->at.dynamic_pressure_pa);
}
}  // namespace

namespace {
// The step limit per segment ends the flight as a result: tests/sim/test_flight_outcome.cpp.
TEST(Simulator, EventSamplesAreMarkedInTheTrajectory) {
  const ascendo::CaseFile c = ascendo::load_default_case();
  const auto r = ascendo::simulate(c.mission, c.sim);
  int marked = 0;
  for (const auto& p : r.bodies[0].samples) {
    if (p.event) ++marked;
  }
  int vehicle_events = 0;
  for (const auto& e : r.events) {
    if (e.body == 0) ++vehicle_events;
  }
  EXPECT_EQ(marked, vehicle_events);
}
}  // namespace

// A vehicle file's relative Cd path is relative to the vehicle file, whatever
// directory the case lives in: here the case is in tests/data/cases and the vehicle
// file, given by a relative path, in a directory below the working directory.
TEST(CaseFile, VehicleFileCdPathIsRelativeToTheVehicleFile) {
  namespace fs = std::filesystem;
  const std::string dir = "vehicle-file-cd-path";
  fs::create_directories(dir);
  fs::copy_file(std::string(ASCENDO_SOURCE_DIR) + "/data/aero/cd_paper.csv", dir + "/cd_copy.csv",
                fs::copy_options::overwrite_existing);
  {
    std::ofstream v(dir + "/vehicle.toml");
    v << "[vehicle]\ncd_table = \"cd_copy.csv\"\n";
  }
  const std::string case_path = std::string(ASCENDO_SOURCE_DIR) + "/tests/data/cases/good_paper.toml";
  const ascendo::CaseFile plain = ascendo::load_case_file(case_path);
  const ascendo::CaseFile with = ascendo::load_case_with_vehicle(case_path, dir + "/vehicle.toml");
  for (const double mach : {0.3, 0.95, 1.2, 3.0})
    EXPECT_EQ(with.mission.vehicle.aero.cd(mach), plain.mission.vehicle.aero.cd(mach)) << mach;
  fs::remove_all(dir);
}
