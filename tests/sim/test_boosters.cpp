// Strap-on boosters: the burn phases of a multi-element vehicle, their masses, and
// the simulator flying them, checked against independent formulations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ascendo/core/error.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/io/trajectory_csv.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

using namespace ascendo;

std::string case_path(const char* name) { return std::string(ASCENDO_SOURCE_DIR) + "/data/cases/" + name; }

CaseFile booster_case() { return load_case_file(case_path("boosters_andoya.toml")); }

// Five phases: core + ground-lit pair, core + air-lit pair, core alone, stage 2, stage 3.
TEST(Boosters, PhasesOfTheExampleVehicle) {
  const Vehicle& v = booster_case().mission.vehicle;
  const auto ph = v.burn_phases();
  ASSERT_EQ(ph.size(), 5u);
  const double core = v.stages[0].thrust_N(), pair = v.boosters[0].thrust_N();
  EXPECT_DOUBLE_EQ(pair, 2 * 2400.0 * 3000.0 / 45.0);
  EXPECT_EQ(ph[0].stage, 1);
  EXPECT_NEAR(ph[0].end_s, 45.0, 1e-12);
  EXPECT_NEAR(ph[0].thrust_N, core + pair, 1e-6);
  EXPECT_EQ(ph[0].burns_out, std::vector<int>{0});
  EXPECT_TRUE(ph[0].ignites.empty());  // lit on the pad with the core: no separate event
  EXPECT_EQ(ph[1].ignites, std::vector<int>{1});
  EXPECT_EQ(ph[1].burns_out, std::vector<int>{1});
  EXPECT_NEAR(ph[1].thrust_N, core + v.boosters[1].thrust_N(), 1e-6);
  EXPECT_NEAR(ph[2].begin_s, 90.0, 1e-12);
  EXPECT_NEAR(ph[2].end_s, v.stages[0].burn_time_s, 1e-12);
  EXPECT_NEAR(ph[2].thrust_N, core, 1e-9);
  EXPECT_EQ(ph[3].stage, 2);
  EXPECT_EQ(ph[4].stage, 3);
  // The phases burn every kilogram of propellant exactly once.
  double burnt = 0.0, loaded = 0.0;
  for (const BurnPhase& p : ph) burnt += p.mdot_kgps * p.duration_s();
  for (const Stage& s : v.stages) loaded += s.propellant_kg;
  for (const BoosterGroup& b : v.boosters) loaded += b.count * b.propellant_kg;
  EXPECT_NEAR(burnt, loaded, 1e-9 * loaded);
}

// Ideal ΔV against a hand-written sequence of Tsiolkovsky burns (two exhaust
// velocities burning together add as a mass-flow-weighted ve).
TEST(Boosters, IdealDeltaVMatchesAPhaseByPhaseSum) {
  const Vehicle& v = booster_case().mission.vehicle;
  const Stage &s1 = v.stages[0], &s2 = v.stages[1], &s3 = v.stages[2];
  const BoosterGroup &g = v.boosters[0], &a = v.boosters[1];
  double m = v.liftoff_mass_kg();
  EXPECT_NEAR(m, s1.mass_kg() + s2.mass_kg() + s3.mass_kg() + 4 * 3400.0 + v.payload_kg, 1e-9);
  double dv = 0.0;
  const auto burn = [&](double ve, double dm) { dv += ve * std::log(m / (m - dm)); m -= dm; };
  const double c1 = s1.mdot_kgps();
  burn((s1.thrust_N() + g.thrust_N()) / (c1 + g.mdot_kgps()), (c1 + g.mdot_kgps()) * 45.0);
  m -= 2 * 400.0;
  burn((s1.thrust_N() + a.thrust_N()) / (c1 + a.mdot_kgps()), (c1 + a.mdot_kgps()) * 45.0);
  m -= 2 * 400.0;
  burn(2160.0, c1 * (s1.burn_time_s - 90.0));
  m -= s1.structure_kg;
  burn(2160.0, s2.propellant_kg);
  m -= s2.structure_kg;
  burn(2160.0, s3.propellant_kg);
  EXPECT_NEAR(v.ideal_delta_v_mps(), dv, 1e-9 * dv);
}

// A booster group burning beside the core for the core's whole burn with the
// core's exhaust velocity is, to the dynamics, the same stage with the boosters'
// propellant and structure added: the two formulations must fly the same flight.
TEST(Boosters, FullBurnBoostersEqualOneMergedStage) {
  CaseFile c = load_default_case();
  Mission with = c.mission;
  BoosterGroup b;
  b.name = "full-burn";
  b.count = 2;
  b.propellant_kg = 2000.0;
  b.structure_kg = 250.0;
  b.exhaust_velocity_mps = with.vehicle.stages[0].exhaust_velocity_mps;
  b.burn_time_s = with.vehicle.stages[0].burn_time_s;
  with.vehicle.boosters = {b};
  Mission merged = c.mission;
  merged.vehicle.stages[0].propellant_kg += 4000.0;
  merged.vehicle.stages[0].structure_kg += 500.0;
  SimOptions o = c.sim;
  o.output_step_s = 0.0;
  const SimulationResult rw = simulate(with, o), rm = simulate(merged, o);
  ASSERT_TRUE(rw.injection && rm.injection);
  std::printf("injection position gap %.3e m, speed gap %.3e m/s\n",
              (rw.injection->x_eci.head<3>() - rm.injection->x_eci.head<3>()).norm(),
              (rw.injection->x_eci.segment<3>(3) - rm.injection->x_eci.segment<3>(3)).norm());
  EXPECT_NEAR((rw.injection->x_eci.head<3>() - rm.injection->x_eci.head<3>()).norm(), 0.0, 0.05);
  EXPECT_NEAR((rw.injection->x_eci.segment<3>(3) - rm.injection->x_eci.segment<3>(3)).norm(), 0.0, 1e-4);
  EXPECT_NEAR(rw.injection->mass_kg, rm.injection->mass_kg, 1e-6);
  // The boosters fall with stage 1 (same state, their own mass and the same aero model).
  const FlightEvent* sep = rw.find(EventKind::kSeparation, 0, 1, 1);
  ASSERT_NE(sep, nullptr);
  EXPECT_NEAR(sep->at.t_s, b.burn_time_s, 1e-9);
  ASSERT_EQ(rw.bodies.size(), 4u);  // vehicle, booster group, stage 1, stage 2
}

// Mass bookkeeping along the simulated flight: at every phase boundary the
// vehicle has lost exactly the propellant burnt so far and the structures dropped.
TEST(Boosters, SimulatedMassFollowsThePhases) {
  const CaseFile c = booster_case();
  const Vehicle& v = c.mission.vehicle;
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_TRUE(r.reached_orbit()) << r.termination;
  const auto ph = v.burn_phases();
  ASSERT_EQ(r.burns.size(), ph.size());
  double m = v.liftoff_mass_kg();
  for (std::size_t k = 0; k < ph.size(); ++k) {
    const BurnRecord& br = r.burns[k];
    EXPECT_EQ(br.phase, static_cast<int>(k) + 1);
    EXPECT_NEAR(br.begin.mass_kg, m, 1e-6) << "phase " << k + 1;
    m -= ph[k].mdot_kgps * ph[k].duration_s();
    EXPECT_NEAR(br.end.mass_kg, m, 1e-4) << "phase " << k + 1;
    EXPECT_NEAR(br.end.t_s - br.begin.t_s, ph[k].duration_s(), 1e-9);
    for (int g : ph[k].burns_out) m -= v.boosters[static_cast<std::size_t>(g)].count * v.boosters[static_cast<std::size_t>(g)].structure_kg;
    if (k + 1 < ph.size() && ph[k + 1].stage != ph[k].stage) m -= v.stages[static_cast<std::size_t>(ph[k].stage - 1)].structure_kg;
  }
  EXPECT_NEAR(r.injection->mass_kg, v.stages[2].structure_kg + v.payload_kg, 1e-4);
  // Each dropped group falls as one body carrying one motor's structure, and lands
  // downrange of the pad before the air-lit group, which separated higher and faster.
  int booster_bodies = 0;
  double impact_dr[2] = {0.0, 0.0};
  for (std::size_t b = 0; b < r.bodies.size(); ++b) {
    const BodyTrajectory& body = r.bodies[b];
    if (body.booster == 0) continue;
    ++booster_bodies;
    EXPECT_EQ(body.count, 2);
    EXPECT_NEAR(body.samples.front().mass_kg, 400.0, 1e-12);
    const FlightEvent* im = r.find(EventKind::kImpact, static_cast<int>(b));
    ASSERT_NE(im, nullptr) << body.name;
    impact_dr[body.booster - 1] = im->at.downrange_km;
  }
  EXPECT_EQ(booster_bodies, 2);
  EXPECT_GT(impact_dr[0], 0.0);
  EXPECT_GT(impact_dr[1], impact_dr[0]);
  // The air-lit pair's ignition is an event; so are both burnouts and separations.
  const FlightEvent* ig = r.find(EventKind::kIgnition, 0, 1, 2);
  ASSERT_NE(ig, nullptr);
  EXPECT_NEAR(ig->at.t_s, 45.0, 1e-9);
  EXPECT_EQ(r.find(EventKind::kIgnition, 0, 1, 1), nullptr);
  EXPECT_NE(r.find(EventKind::kSeparation, 0, 1, 1), nullptr);
  EXPECT_NE(r.find(EventKind::kBurnout, 0, 1, 2), nullptr);
}

void expect_rejected(Mission m, const std::string& key) {
  SimOptions o;
  try {
    simulate(m, o);
    FAIL() << "accepted a bad booster (" << key << ")";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
  }
}

TEST(Boosters, BadBoosterTimelinesAreRejected) {
  const Mission good = booster_case().mission;
  Mission m = good;
  m.vehicle.boosters[1].ignition_delay_s = 100.0;  // burns out at 145 s, after the core's 130.5 s
  expect_rejected(m, "vehicle.boosters[1].burn_time_s");
  m = good;
  m.vehicle.boosters[0].stage = 4;
  expect_rejected(m, "vehicle.boosters[0].stage");
  m = good;
  m.vehicle.boosters[0].count = 0;
  expect_rejected(m, "vehicle.boosters[0].count");
  m = good;
  m.vehicle.boosters[0].structure_kg = -1.0;
  expect_rejected(m, "vehicle.boosters[0].structure_kg");
  m = good;  // a negative separation offset ends stage 1's thrust before the air-lit pair burns out
  m.staging.separation_offset_s = -45.0;
  expect_rejected(m, "vehicle.boosters[1].burn_time_s");
  m = good;  // 0.5 ms between one pair's burnout and the other's ignition: which comes first?
  m.vehicle.boosters[1].ignition_delay_s = 45.0005;
  expect_rejected(m, "vehicle.boosters");
  m = good;  // a group on the last stage that burns to its end would be dropped after injection
  m.vehicle.boosters[1].stage = 3;
  m.vehicle.boosters[1].ignition_delay_s = 0.0;
  m.vehicle.boosters[1].burn_time_s = m.vehicle.stages[2].burn_time_s;
  expect_rejected(m, "vehicle.boosters[1].burn_time_s");
  // The same instant written two ways (within 1 µs) is one event, not an error.
  m = good;
  m.vehicle.boosters[1].ignition_delay_s = 45.0 + 1e-9;
  SimOptions o;
  o.output_step_s = 0.0;
  EXPECT_NO_THROW(simulate(m, o));
  EXPECT_EQ(m.vehicle.burn_phases().size(), 5u);
}

// Booster names come from the case file: the event CSV quotes them as RFC 4180 asks.
TEST(Boosters, EventCsvQuotesBoosterNames) {
  Mission m = booster_case().mission;
  m.vehicle.boosters[0].name = "pair \"A\", pad-lit";
  SimOptions o;
  o.output_step_s = 0.0;
  const std::string csv = events_csv(simulate(m, o));
  EXPECT_NE(csv.find("\n\"booster pair \"\"A\"\", pad-lit\",0,impact,"), std::string::npos) << csv;
}

}  // namespace
