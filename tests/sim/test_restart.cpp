// Engine restarts (Stage::restart_cutoff_s, restart_coast_s; vehicle/vehicle.hpp)
// flown by the simulator: in field-free space each burn gains ve ln(m0/m1) and the
// coast between them keeps mass and velocity; in a central field (no J2, no air) the
// coast ends where Kepler's equation puts it; the burn phases, the case keys and the
// refusals of restarts the model does not fly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "ascendo/core/orbit.hpp"
#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/io/simulation_json.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

using namespace ascendo;

const FlightEvent* find_event(const SimulationResult& r, EventKind k, int stage) {
  for (const FlightEvent& e : r.events)
    if (e.kind == k && e.body == 0 && e.stage == stage) return &e;
  return nullptr;
}

// The paper's three-stage rocket without air (density 1e-30 kg/m^3: no drag) and
// without rotation or J2; `mu` 1 m^3/s^2 is field-free space.
Mission airless(double mu) {
  Mission m = load_default_case().mission;
  m.earth.mu_m3ps2 = mu;
  m.earth.j2 = 0.0;
  m.earth.omega_radps = 0.0;
  m.atmosphere = ExponentialAtmosphere(1e-30, 7200.0, 288.15);
  m.staging = StagingPlan{};
  return m;
}

SimOptions quiet() {
  SimOptions o;
  o.propagate_stages = false;
  o.output_step_s = 5.0;
  o.rtol = 1e-11;
  return o;
}

// Stage 2 shuts down after 40 % of its burn, coasts 200 s and burns the rest.
TEST(Restart, EachBurnFollowsTheRocketEquationAndTheCoastKeepsMassAndSpeed) {
  Mission m = airless(1.0);
  m.pitch = PitchProgram{5.0, 1.0, 0.0, 0.0, 0.0};  // radial thrust: a straight line
  Stage& s2 = m.vehicle.stages[1];
  const double bt = s2.burn_time_s, cut = 0.4 * bt, coast = 200.0;
  s2.restart_cutoff_s = {cut};
  s2.restart_coast_s = {coast};
  const SimulationResult r = simulate(m, quiet());
  const FlightEvent* ig = find_event(r, EventKind::kIgnition, 2);
  const FlightEvent* off = find_event(r, EventKind::kCutoff, 2);
  const FlightEvent* on = find_event(r, EventKind::kRestart, 2);
  const FlightEvent* bo = find_event(r, EventKind::kBurnout, 2);
  ASSERT_TRUE(ig && off && on && bo);
  // The timeline: cut-off after `cut` s of burning, restart `coast` s later, burnout
  // after the rest of the burn.
  EXPECT_NEAR(off->at.t_s - ig->at.t_s, cut, 1e-9);
  EXPECT_NEAR(on->at.t_s - off->at.t_s, coast, 1e-9);
  EXPECT_NEAR(bo->at.t_s - on->at.t_s, bt - cut, 1e-9);
  // Mass: the first burn's propellant, nothing lost in the coast, the rest by burnout.
  const double m_ig = m.vehicle.ignition_mass_kg(1), mdot = s2.mdot_kgps();
  EXPECT_NEAR(ig->at.mass_kg, m_ig, 1e-6);
  EXPECT_NEAR(off->at.mass_kg, m_ig - mdot * cut, 1e-3);
  EXPECT_NEAR(on->at.mass_kg, off->at.mass_kg, 1e-9);
  EXPECT_NEAR(bo->at.mass_kg, m_ig - s2.propellant_kg, 1e-3);
  // Delta-v of each burn: ve ln(m0 / m1).
  const double ve = s2.exhaust_velocity_mps;
  const double dv1 = ve * std::log(m_ig / (m_ig - mdot * cut));
  const double dv2 = ve * std::log((m_ig - mdot * cut) / (m_ig - s2.propellant_kg));
  EXPECT_NEAR(off->at.inertial_speed_mps - ig->at.inertial_speed_mps, dv1, 1e-6 * dv1);
  EXPECT_NEAR(bo->at.inertial_speed_mps - on->at.inertial_speed_mps, dv2, 1e-6 * dv2);
  // The coast: the speed kept, the vehicle `coast` s further along the line.
  EXPECT_NEAR(on->at.inertial_speed_mps, off->at.inertial_speed_mps, 1e-6);
  const double moved = (on->at.x_eci.head<3>() - off->at.x_eci.head<3>()).norm();
  EXPECT_NEAR(moved, off->at.inertial_speed_mps * coast, 1e-6 * moved);
  // The whole flight gains the ideal delta-v, as without the restart.
  ASSERT_TRUE(r.injection.has_value());
  EXPECT_NEAR(r.injection->inertial_speed_mps, m.vehicle.ideal_delta_v_mps(), 1e-6 * r.injection->inertial_speed_mps);
  // The simulation JSON: stage 2's restart with its cut-off and coast.
  const nlohmann::json j = simulation_json(m, r);
  ASSERT_EQ(j["stages"][1]["restarts"].size(), 1u);
  EXPECT_NEAR(j["stages"][1]["restarts"][0]["coast_s"].get<double>(), coast, 1e-9);
  EXPECT_NEAR(j["stages"][1]["restarts"][0]["cutoff"]["t_s"].get<double>(), off->at.t_s, 1e-9);
  EXPECT_FALSE(j["stages"][0].contains("restarts"));
  // Burn records: the split burn is two phases, the second starting at the restart.
  ASSERT_EQ(r.burns.size(), 4u);
  EXPECT_NEAR(r.burns[2].begin.t_s, on->at.t_s, 1e-9);
  EXPECT_NEAR(r.burns[1].end.t_s, off->at.t_s, 1e-9);
}

// Eccentric anomaly of mean anomaly M (Newton on Kepler's equation M = E − e sin E).
double eccentric_anomaly(double M, double e) {
  double E = M;
  for (int i = 0; i < 50; ++i) E -= (E - e * std::sin(E) - M) / (1.0 - e * std::cos(E));
  return E;
}

// The last stage shuts down halfway through its burn and coasts 60 s under
// point-mass gravity: the restart state against the two-body orbit of the cut-off
// state advanced by Kepler's equation.
TEST(Restart, TheCoastFollowsKeplersEquation) {
  Mission m = airless(EarthModel::paper().mu_m3ps2);
  Stage& s3 = m.vehicle.stages[2];
  const double coast = 60.0;
  s3.restart_cutoff_s = {0.5 * s3.burn_time_s};
  s3.restart_coast_s = {coast};
  const SimulationResult r = simulate(m, quiet());
  const FlightEvent* off = find_event(r, EventKind::kCutoff, 3);
  const FlightEvent* on = find_event(r, EventKind::kRestart, 3);
  std::string timeline;
  for (const FlightEvent& e : r.events)
    timeline += std::string(to_string(e.kind)) + " " + std::to_string(e.at.t_s) + " s " +
                std::to_string(e.at.altitude_m) + " m; ";
  ASSERT_TRUE(off && on) << r.termination << "\n" << timeline;
  const double mu = m.earth.mu_m3ps2;
  OrbitalElements el = elements_from_state(mu, Vec3<double>(off->at.x_eci.head<3>()),
                                           Vec3<double>(off->at.x_eci.segment<3>(3)));
  ASSERT_LT(el.e, 1.0);
  const double nu0 = el.true_anomaly_rad;
  const double E0 = 2.0 * std::atan(std::sqrt((1.0 - el.e) / (1.0 + el.e)) * std::tan(0.5 * nu0));
  const double M1 = E0 - el.e * std::sin(E0) + std::sqrt(mu / (el.a_m * el.a_m * el.a_m)) * coast;
  const double E1 = eccentric_anomaly(M1, el.e);
  el.true_anomaly_rad = 2.0 * std::atan(std::sqrt((1.0 + el.e) / (1.0 - el.e)) * std::tan(0.5 * E1));
  Vec3<double> r1, v1;
  state_from_elements(mu, el, r1, v1);
  EXPECT_LT((on->at.x_eci.head<3>() - r1).norm(), 1.0);          // m, after ~400 km of coast
  EXPECT_LT((on->at.x_eci.segment<3>(3) - v1).norm(), 1e-3);     // m/s
  EXPECT_NEAR(on->at.mass_kg, off->at.mass_kg, 1e-9);
}

TEST(Restart, BurnPhasesSplitAtTheCutoffsWithTheCoastBeforeTheRestart) {
  Vehicle v = load_default_case().mission.vehicle;
  Stage& s2 = v.stages[1];
  s2.restart_cutoff_s = {10.0, 30.0};
  s2.restart_coast_s = {100.0, 200.0};
  v.validate("test");
  const std::vector<BurnPhase> p = v.burn_phases();
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[1].stage, 2);
  EXPECT_DOUBLE_EQ(p[1].end_s, 10.0);
  EXPECT_DOUBLE_EQ(p[1].coast_before_s, 0.0);
  EXPECT_DOUBLE_EQ(p[2].begin_s, 10.0);
  EXPECT_DOUBLE_EQ(p[2].coast_before_s, 100.0);
  EXPECT_DOUBLE_EQ(p[3].coast_before_s, 200.0);
  EXPECT_DOUBLE_EQ(p[3].end_s, s2.burn_time_s);
  // No mass leaves between the burns of one stage; the structure after the last.
  EXPECT_DOUBLE_EQ(v.dropped_after_kg(p, 1), 0.0);
  EXPECT_DOUBLE_EQ(v.dropped_after_kg(p, 2), 0.0);
  EXPECT_DOUBLE_EQ(v.dropped_after_kg(p, 3), s2.structure_kg);
  EXPECT_DOUBLE_EQ(s2.restart_coast_total_s(), 300.0);
}

TEST(Restart, RefusedWhereTheModelCannotFlyIt) {
  const Vehicle base = load_default_case().mission.vehicle;
  const auto refused = [&](auto change, const std::string& key) {
    Vehicle v = base;
    v.stages[1].restart_cutoff_s = {10.0};
    v.stages[1].restart_coast_s = {100.0};
    change(v.stages[1]);
    try {
      v.validate("case.toml");
      ADD_FAILURE() << key << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "case.toml");
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  refused([](Stage& s) { s.solid = true; }, "vehicle.stages[1].restart_cutoff_s");
  refused([](Stage& s) { s.restart_coast_s = {-5.0}; }, "vehicle.stages[1].restart_coast_s[0]");
  refused([&](Stage& s) { s.restart_coast_s = {nan}; }, "vehicle.stages[1].restart_coast_s[0]");
  refused([&](Stage& s) { s.restart_cutoff_s = {nan}; }, "vehicle.stages[1].restart_cutoff_s[0]");
  refused([](Stage& s) { s.restart_cutoff_s = {s.burn_time_s + 1.0}; }, "vehicle.stages[1].restart_cutoff_s[0]");
  refused([](Stage& s) { s.restart_cutoff_s = {10.0, 5.0}; s.restart_coast_s = {1.0, 1.0}; },
          "vehicle.stages[1].restart_cutoff_s[1]");
  refused([](Stage& s) { s.restart_coast_s = {1.0, 2.0}; }, "vehicle.stages[1].restart_coast_s");
  refused([](Stage& s) { s.throttle = ThrottleSchedule({{0.0, 1.0}, {5.0, 0.8}}, "t", "throttle"); },
          "vehicle.stages[1].restart_cutoff_s");
}

}  // namespace
