// A vehicle with parallel strap-on boosters (two lit on the pad, two lit in flight)
// launched from a high-latitude site (Andøya, 69.3° N) to a fully specified
// elliptic orbit: perigee, apogee, inclination, node and argument of perigee. The
// optimiser's phases come from the case file's staging sequence; the answer is
// re-flown open loop with the CVODE simulator and must land on the target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/orbit_target.hpp"
#include "ascendo/sim/calibration.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

std::string source(const char* rel) { return std::string(ASCENDO_SOURCE_DIR) + "/" + rel; }

double angle_gap_deg(double a_rad, double b_deg) {
  return std::remainder(rad_to_deg(a_rad) - b_deg, 360.0);
}

// The five elements are set away from the unconstrained optimum (which ends at
// i = 89.19°, Ω = 14.68°, ω = 78.05° for this perigee and apogee), so every row binds.
OrbitGoal five_element_goal() {
  OrbitGoal goal;
  goal.objective = AscentObjective::kMaximumPayload;
  goal.target.perigee_altitude_m = 250e3;
  goal.target.apogee_altitude_m = 800e3;
  goal.target.inclination_deg = 89.8;
  goal.target.raan_deg = 15.2;
  goal.target.arg_perigee_deg = 120.0;
  return goal;
}

TEST(BoosterOrbit, FiveElementEllipticOrbitFromAHighLatitudeSite) {
  const CaseFile c = load_case_file(source("data/cases/boosters_andoya.toml"));
  ASSERT_GT(c.mission.site.latitude_deg, 60.0);
  const OptimiserModels models = load_optimiser_models(c.mission, source("data/fits"));
  const OrbitGoal goal = five_element_goal();
  const OrbitAscentRun run =
      solve_orbit_from_simulation(c.mission, c.sim, models, goal, 20, SolverOptions{}, /*allow_yaw=*/true);
  const SolveResult& r = run.solution.result;
  std::printf("%s, payload %.3f kg, %d solves, %.2f s\n", r.brief_report().c_str(), run.solution.payload_kg,
              run.solves, run.solve_wall_s);
  ASSERT_TRUE(r.solved()) << r.ipopt_status;
  // One collocation phase per burn phase of the staging sequence, linked by the
  // masses dropped at the booster separations and the stagings.
  const auto phases = c.mission.vehicle.burn_phases();
  ASSERT_EQ(r.phases.size(), phases.size());
  for (std::size_t k = 0; k + 1 < r.phases.size(); ++k) {
    double drop = 0.0;
    for (int g : phases[k].burns_out) {
      const BoosterGroup& b = c.mission.vehicle.boosters[static_cast<std::size_t>(g)];
      drop += b.count * b.structure_kg;
    }
    if (phases[k + 1].stage != phases[k].stage) drop += c.mission.vehicle.stages[static_cast<std::size_t>(phases[k].stage - 1)].structure_kg;
    EXPECT_NEAR(r.phases[k].state.back()(6) - r.phases[k + 1].state.front()(6), drop, 1e-6) << "after burn " << k + 1;
    EXPECT_NEAR(r.phases[k + 1].start_time_s(), r.phases[k].end_time_s(), 1e-9);
  }
  EXPECT_NEAR(r.phases[1].end_time_s() - r.phases[1].start_time_s(), 45.0, 1e-9);  // the air-lit pair
  // The spec's burns hold the whole vehicle: propellant and dropped masses add up to
  // the lift-off mass (the last stage's structure stays on the last burn).
  EXPECT_NEAR(run.setup.spec.liftoff_mass_kg() - run.setup.spec.payload_kg,
              run.mission.vehicle.liftoff_mass_kg() - run.mission.vehicle.payload_kg, 1e-6);
  EXPECT_NEAR(run.setup.spec.stages.back().structure_kg, c.mission.vehicle.stages.back().structure_kg, 1e-12);
  EXPECT_NEAR(run.solution.last_burn_s, c.mission.vehicle.stages.back().burn_time_s, 1e-9);

  // The collocation end state is on the target ...
  const double Re = c.mission.earth.radius_m;
  const OrbitalElements& col = run.solution.achieved;
  EXPECT_NEAR(col.perigee_radius_m() - Re, 250e3, 1.0);
  EXPECT_NEAR(col.apogee_radius_m() - Re, 800e3, 1.0);
  EXPECT_NEAR(rad_to_deg(col.i_rad), 89.8, 1e-6);
  EXPECT_NEAR(angle_gap_deg(col.raan_rad, 15.2), 0.0, 1e-6);
  EXPECT_NEAR(angle_gap_deg(col.arg_perigee_rad, 120.0), 0.0, 1e-4);
  // ... and so is the CVODE re-flight of the optimised steering with the mission's
  // own tables (ARDC 1959, PCHIP Cd) instead of the optimiser's smooth fits.
  ASSERT_TRUE(run.resimulated.has_value());
  const OrbitalElements& re = run.resimulated->orbit;
  std::printf("re-flown: perigee %.4f km, apogee %.4f km, e %.6f, i %.5f, raan %.5f, argp %.4f deg\n",
              (re.perigee_radius_m() - Re) / 1e3, (re.apogee_radius_m() - Re) / 1e3, re.e,
              rad_to_deg(re.i_rad), rad_to_deg(re.raan_rad), rad_to_deg(re.arg_perigee_rad));
  EXPECT_NEAR(re.perigee_radius_m() - Re, 250e3, 1e3);
  EXPECT_NEAR(re.apogee_radius_m() - Re, 800e3, 1e3);
  EXPECT_NEAR(re.e, col.e, 1e-3);
  EXPECT_NEAR(rad_to_deg(re.i_rad), 89.8, 0.02);
  EXPECT_NEAR(angle_gap_deg(re.raan_rad, 15.2), 0.0, 0.02);
  EXPECT_NEAR(angle_gap_deg(re.arg_perigee_rad, 120.0), 0.0, 0.05);
  // The re-flown vehicle drops both booster pairs and lands them downrange.
  int impacts = 0;
  for (std::size_t b = 0; b < run.resimulated->simulation.bodies.size(); ++b)
    if (run.resimulated->simulation.bodies[b].booster > 0 &&
        run.resimulated->simulation.find(EventKind::kImpact, static_cast<int>(b)))
      ++impacts;
  EXPECT_EQ(impacts, 2);
}

// The boosters add 376 m/s of ideal ΔV (9884 against 9508 m/s) and lift-off thrust:
// the same vehicle without them carries much less into the same (in-plane) orbit.
TEST(BoosterOrbit, BoostersRaiseThePayload) {
  const CaseFile c = load_case_file(source("data/cases/boosters_andoya.toml"));
  const OptimiserModels models = load_optimiser_models(c.mission, source("data/fits"));
  OrbitGoal goal;
  goal.objective = AscentObjective::kMaximumPayload;
  goal.target.perigee_altitude_m = 250e3;
  goal.target.apogee_altitude_m = 800e3;
  const OrbitAscentRun with = solve_orbit_from_simulation(c.mission, c.sim, models, goal, 20);
  Mission bare = c.mission;
  bare.vehicle.boosters.clear();
  // The guess of each vehicle is its own gravity turn, with the kick calibrated the
  // same way (`ascendo calibrate --radius-km 6598.14`: injection at 220 km).
  const KickCalibration cal = calibrate_kick_angle(bare, c.sim, c.mission.earth.radius_m + 220e3);
  ASSERT_TRUE(cal.converged);
  bare.pitch.kick_angle_deg = cal.kick_angle_deg;
  const OrbitAscentRun without = solve_orbit_from_simulation(bare, c.sim, models, goal, 20);
  std::printf("kick without boosters %.6f deg\n", cal.kick_angle_deg);
  std::printf("with boosters %.3f kg (%s), without %.3f kg (%s); ideal dV %.1f vs %.1f m/s\n",
              with.solution.payload_kg, with.solution.result.brief_report().c_str(), without.solution.payload_kg,
              without.solution.result.brief_report().c_str(), c.mission.vehicle.ideal_delta_v_mps(),
              bare.vehicle.ideal_delta_v_mps());
  ASSERT_TRUE(with.solution.result.solved());
  ASSERT_TRUE(without.solution.result.solved());
  EXPECT_GT(with.solution.payload_kg, without.solution.payload_kg + 50.0);
}

}  // namespace
