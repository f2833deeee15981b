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
#include "ascendo/opt/optimize.hpp"
#include "ascendo/opt/orbit_target.hpp"
#include "ascendo/sim/calibration.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

std::string source(const char* rel) { return std::string(ASCENDO_SOURCE_DIR) + "/" + rel; }

double angle_gap_deg(double a_rad, double b_deg) {
  return std::remainder(rad_to_deg(a_rad) - b_deg, 360.0);
}

// The maximum payload into the 250 x 800 km orbit with the case's integrator, 20
// segments per burn, the fits of data/.
OptimizeRequest payload_request(const CaseFile& c) {
  OptimizeRequest rq;
  rq.objective = AscentObjective::kMaximumPayload;
  rq.orbit.perigee_altitude_m = 250e3;
  rq.orbit.apogee_altitude_m = 800e3;
  rq.sim = c.sim;
  rq.program.segments_per_burn = 20;
  rq.fits_dir = source("data/fits");
  return rq;
}

// The five elements are set away from the unconstrained optimum (which ends at
// i = 89.19°, Ω = 14.68°, ω = 78.05° for this perigee and apogee), so every row binds.
OptimizeRequest five_element_request(const CaseFile& c) {
  OptimizeRequest rq = payload_request(c);
  rq.orbit.inclination_deg = 89.8;
  rq.orbit.raan_deg = 15.2;
  rq.orbit.arg_perigee_deg = 120.0;
  rq.program.allow_yaw = true;
  return rq;
}

TEST(BoosterOrbit, FiveElementEllipticOrbitFromAHighLatitudeSite) {
  const CaseFile c = load_case_file(source("data/cases/boosters_andoya.toml"));
  ASSERT_GT(c.mission.site.latitude_deg, 60.0);
  const OptimizeRequest rq = five_element_request(c);
  const OptimizeReport run = optimize(c.mission, rq);
  const SolveResult& r = run.result;
  std::printf("%s, payload %.3f kg, %d solves, %.2f s\n", r.brief_report().c_str(), run.solution.payload_kg,
              run.solves, run.solve_wall_s);
  ASSERT_TRUE(r.solved()) << r.ipopt_status;
  EXPECT_EQ(run.status, "solved");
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
  // The program's burns hold the whole vehicle: flown from lift-off, the propellant
  // they burn and the masses they drop add up to the lift-off mass without the
  // payload and the last stage's structure (which stays on the last burn) ...
  const Vehicle& veh = run.mission.vehicle;
  const std::vector<ProgramBurn> from_liftoff = program_burns(run.mission, rq.program, 0.0);
  ASSERT_EQ(from_liftoff.size(), phases.size());
  double burnt_and_dropped = 0.0;
  for (const ProgramBurn& b : from_liftoff) burnt_and_dropped += b.mass_flow_kgps * b.nominal_duration_s + b.dropped_kg;
  EXPECT_EQ(from_liftoff.back().dropped_kg, 0.0);
  EXPECT_NEAR(burnt_and_dropped + veh.stages.back().structure_kg, veh.liftoff_mass_kg() - veh.payload_kg, 1e-6);
  // ... the collocation starts after the kick with the solved payload and the first
  // phase's flow burnt since lift-off (ProgramStart holds the simulated state of the
  // last solve, whose payload is the previous iterate's, within payload_tolerance_kg) ...
  EXPECT_NEAR(r.phases.front().state.front()(6),
              veh.liftoff_mass_kg() - from_liftoff.front().mass_flow_kgps * run.start.time_s, 1e-6);
  EXPECT_NEAR(run.start.state(6), r.phases.front().state.front()(6), rq.payload_tolerance_kg);
  // ... and the last burn ends with the payload and the burnt-out last stage.
  EXPECT_NEAR(r.phases.back().state.back()(6), veh.payload_kg + c.mission.vehicle.stages.back().structure_kg, 1e-6);
  EXPECT_NEAR(run.solution.last_burn_s, c.mission.vehicle.stages.back().burn_time_s, 1e-9);

  // The collocation end state is on the target ...
  const double Re = c.mission.earth.radius_m;
  const OrbitalElements& col = run.solution.orbit;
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
  const OptimizeRequest rq = payload_request(c);
  const OptimizeReport with = optimize(c.mission, rq);
  Mission bare = c.mission;
  bare.vehicle.boosters.clear();
  // The guess of each vehicle is its own gravity turn, with the kick calibrated the
  // same way (`ascendo calibrate --radius-km 6598.14`: injection at 220 km).
  const KickCalibration cal = calibrate_kick_angle(bare, c.sim, c.mission.earth.radius_m + 220e3);
  ASSERT_TRUE(cal.converged);
  bare.pitch.kick_angle_deg = cal.kick_angle_deg;
  const OptimizeReport without = optimize(bare, rq);
  std::printf("kick without boosters %.6f deg\n", cal.kick_angle_deg);
  std::printf("with boosters %.3f kg (%s), without %.3f kg (%s); ideal dV %.1f vs %.1f m/s\n",
              with.solution.payload_kg, with.result.brief_report().c_str(), without.solution.payload_kg,
              without.result.brief_report().c_str(), c.mission.vehicle.ideal_delta_v_mps(),
              bare.vehicle.ideal_delta_v_mps());
  ASSERT_TRUE(with.result.solved());
  ASSERT_TRUE(without.result.solved());
  EXPECT_GT(with.solution.payload_kg, without.solution.payload_kg + 50.0);
}

}  // namespace
