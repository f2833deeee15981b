// Warm starts (opt/solver.hpp WarmStart) and payload maps (opt/payload_map.hpp) on the
// paper case: a warm start reaches the cold solve's optimum, a primal-dual start at
// the optimum needs almost no iterations, and the payload falls with the altitude.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/payload_map.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

std::string source(const std::string& rel) { return std::string(ASCENDO_SOURCE_DIR) + "/" + rel; }

// Maximum payload to a circular orbit, steered from lift-off: one solve per run (the
// start does not depend on the payload), so two runs of one target solve one NLP.
OptimizeRequest circular(const CaseFile& c, double altitude_km) {
  OptimizeRequest rq;
  rq.orbit.circular_altitude_m = altitude_km * 1e3;
  rq.objective = AscentObjective::kMaximumPayload;
  rq.program.steer_from = SteerFrom::kLiftoff;
  rq.sim = c.sim;
  rq.fits_dir = source("data/fits");
  return rq;
}

// From its neighbour's solution (300 km) the 350 km solve reaches the optimum of the
// cold solve from the simulated gravity turn, in fewer iterations. (The problem is not
// convex: at 400 and 500 km the cold solve stops at a local optimum 0.9 and 0.8 kg
// below the one the warm start reaches; docs/optimizer.md, "Payload maps".)
TEST(WarmStart, NeighbourStartReachesTheColdOptimum) {
  const CaseFile c = load_default_case();
  const OptimizeReport cold = optimize(c.mission, circular(c, 350.0));
  const OptimizeReport near = optimize(c.mission, circular(c, 300.0));
  ASSERT_EQ(cold.status, "solved");
  ASSERT_EQ(near.status, "solved");
  OptimizeRequest rq = circular(c, 350.0);
  rq.warm_start = WarmStart::from(near.result);
  const OptimizeReport warm = optimize(c.mission, rq);
  std::printf("cold %s\nwarm %s\n", cold.result.brief_report().c_str(), warm.result.brief_report().c_str());
  ASSERT_EQ(warm.status, "solved");
  EXPECT_TRUE(warm.first_solve_warm_started);
  EXPECT_EQ(warm.solves, 1);  // no fallback to the guess
  EXPECT_NEAR(warm.result.objective, cold.result.objective, 1e-6);
  EXPECT_NEAR(warm.solution.payload_kg, cold.solution.payload_kg, 1e-4);
  EXPECT_LT(warm.result.iterations, cold.result.iterations);
}

// Started at its own optimum with its own multipliers, the solve stops within a few
// iterations at the same objective; the cold solve from the gravity turn takes tens.
// Multipliers read or handed back in the wrong scale would start Ipopt away from the
// optimum's complementarity and cost many iterations.
TEST(WarmStart, OwnPrimalDualOptimumNeedsAlmostNoIterations) {
  const CaseFile c = load_default_case();
  const OptimizeReport cold = optimize(c.mission, circular(c, 400.0));
  ASSERT_EQ(cold.status, "solved");
  ASSERT_EQ(cold.result.bound_multipliers_lower.size(), cold.result.z.size());
  OptimizeRequest rq = circular(c, 400.0);
  rq.warm_start = WarmStart::from(cold.result);
  const OptimizeReport again = optimize(c.mission, rq);
  std::printf("cold %s\nprimal-dual %s\n", cold.result.brief_report().c_str(), again.result.brief_report().c_str());
  ASSERT_EQ(again.status, "solved");
  EXPECT_TRUE(again.result.warm_started);
  EXPECT_GT(cold.result.iterations, 10);
  EXPECT_LE(again.result.iterations, 3);
  EXPECT_NEAR(again.result.objective, cold.result.objective, 1e-6);
}

// A start of another layout (another mesh) is not used: the solve starts cold.
TEST(WarmStart, StartOfAnotherLayoutIsIgnored) {
  const CaseFile c = load_default_case();
  OptimizeRequest coarse = circular(c, 400.0);
  coarse.program.segments_per_burn = 10;
  const OptimizeReport a = optimize(c.mission, coarse);
  ASSERT_EQ(a.status, "solved");
  OptimizeRequest rq = circular(c, 400.0);
  rq.warm_start = WarmStart::from(a.result);
  const OptimizeReport b = optimize(c.mission, rq);
  EXPECT_FALSE(b.first_solve_warm_started);
  EXPECT_EQ(b.status, "solved");
}

// Physics: a higher circular orbit needs more energy per kilogram, so the maximum
// payload falls monotonically with the altitude (after the kick, the case's plane).
TEST(PayloadMap, PayloadFallsWithAltitudeOnThePaperCase) {
  const CaseFile c = load_default_case();
  PayloadMapRequest rq;
  rq.base.sim = c.sim;
  rq.base.fits_dir = source("data/fits");
  rq.altitudes_km = {300.0, 400.0, 500.0};
  const PayloadMap map = payload_map(c.mission, rq);
  ASSERT_EQ(map.points.size(), 3u);
  for (const PayloadMapPoint& p : map.points) {
    std::printf("%g km: %s, %s kg, %d iterations, %d solves, %.3f s\n", p.altitude_km, p.status.c_str(),
                p.payload_kg ? std::to_string(*p.payload_kg).c_str() : "-", p.iterations, p.solves, p.solve_s);
    ASSERT_EQ(p.status, "solved");
    ASSERT_TRUE(p.payload_kg);
    ASSERT_TRUE(p.reflown_orbit);
    // The re-flown orbit is the target's (within the re-flight tolerance of optimize).
    const double perigee_km = (p.reflown_orbit->perigee_radius_m() - c.mission.earth.radius_m) / 1e3;
    EXPECT_NEAR(perigee_km, p.altitude_km, 5.0);
  }
  EXPECT_FALSE(map.points[0].warm_started);
  EXPECT_TRUE(map.points[1].warm_started);
  EXPECT_TRUE(map.points[2].warm_started);
  EXPECT_GT(*map.points[0].payload_kg, *map.points[1].payload_kg);
  EXPECT_GT(*map.points[1].payload_kg, *map.points[2].payload_kg);
}

TEST(PayloadMap, RefusesBadGrids) {
  const CaseFile c = load_default_case();
  EXPECT_THROW(altitude_range(500, 300, 100, "f", "k"), InputError);
  EXPECT_THROW(altitude_range(300, 500, 0, "f", "k"), InputError);
  EXPECT_THROW(altitude_range(300, 500, -1, "f", "k"), InputError);
  EXPECT_THROW(altitude_range(300, NAN, 1, "f", "k"), InputError);
  EXPECT_THROW(altitude_range(300, 1e6, 1e-3, "f", "k"), InputError);
  EXPECT_EQ(altitude_range(300, 500, 100, "f", "k"), (std::vector<double>{300, 400, 500}));
  EXPECT_EQ(altitude_range(300, 300, 100, "f", "k"), (std::vector<double>{300}));
  PayloadMapRequest rq;
  rq.base.sim = c.sim;
  rq.base.fits_dir = source("data/fits");
  EXPECT_THROW(rq.validate(c.mission), InputError);  // no altitude
  rq.altitudes_km = {300.0, 50.0};                    // below the lowest perigee
  EXPECT_THROW(rq.validate(c.mission), InputError);
  rq.altitudes_km = {300.0};
  rq.inclinations_deg = {40.0, NAN};
  EXPECT_THROW(rq.validate(c.mission), InputError);
  rq.inclinations_deg = {40.0};
  EXPECT_NO_THROW(rq.validate(c.mission));
}

}  // namespace
