// Warm starts (opt/solver.hpp WarmStart) and payload maps (opt/payload_map.hpp) on the
// paper case: a warm start reaches the cold solve's optimum, a primal-dual start at
// the optimum needs almost no iterations, and the payload falls with the altitude.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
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

// A point whose start cannot be made (here: the fairing's trigger altitude lies above
// anything the guess flight reaches) is reported as such, with the reason naming the
// case key, and the map goes on to its next point instead of ending.
TEST(PayloadMap, PointWithoutAStartIsReportedAndTheMapGoesOn) {
  CaseFile c = load_case_file(source("data/cases/liquid_kourou_fairing_altitude.toml"));
  ASSERT_EQ(c.mission.vehicle.jettisons.size(), 1u);
  ASSERT_EQ(c.mission.vehicle.jettisons[0].trigger, Jettison::Trigger::kAltitude);
  c.mission.vehicle.jettisons[0].value = 5000e3;
  PayloadMapRequest rq;
  rq.base.sim = c.sim;
  rq.base.fits_dir = source("data/fits");
  rq.altitudes_km = {350.0, 400.0};
  std::size_t reported = 0;
  const PayloadMap map = payload_map(c.mission, rq, [&](const PayloadMapPoint&) { ++reported; });
  ASSERT_EQ(map.points.size(), 2u);
  EXPECT_EQ(reported, 2u);
  for (const PayloadMapPoint& p : map.points) {
    EXPECT_EQ(p.status, "not_started");
    EXPECT_FALSE(p.payload_kg);
    EXPECT_FALSE(p.reflown_orbit);
    EXPECT_NE(p.message.find("vehicle.jettison[0].altitude_m"), std::string::npos) << p.message;
  }
}

// A solve in a SolverSession re-optimises the kept Ipopt application: from the same
// warm start it reaches the answer of a new application (the 350 km target's, not the
// 300 km one the application last solved: the bounds are the new problem's), verified by
// its re-flight; a problem of another layout gets a new application.
TEST(SolverSession, ReoptimisesTheKeptApplicationToTheNewProblemsAnswer) {
  const CaseFile c = load_default_case();
  const auto session = std::make_shared<SolverSession>();
  OptimizeRequest low = circular(c, 300.0);
  low.solver.session = session;
  const OptimizeReport first = optimize(c.mission, low);
  ASSERT_EQ(first.status, "solved");
  EXPECT_FALSE(first.result.reused_session);
  EXPECT_EQ(session->solves(), 1);
  EXPECT_EQ(session->reused_solves(), 0);

  OptimizeRequest rq = circular(c, 350.0);
  rq.warm_start = WarmStart::from(first.result);
  const OptimizeReport fresh = optimize(c.mission, rq);
  rq.solver.session = session;
  const OptimizeReport kept = optimize(c.mission, rq);
  std::printf("new application %s\nkept application %s\n", fresh.result.brief_report().c_str(),
              kept.result.brief_report().c_str());
  ASSERT_EQ(fresh.status, "solved");
  ASSERT_EQ(kept.status, "solved");
  EXPECT_FALSE(fresh.result.reused_session);
  EXPECT_TRUE(kept.result.reused_session);
  EXPECT_TRUE(kept.result.warm_started);
  EXPECT_EQ(session->reused_solves(), 1);
  EXPECT_NEAR(kept.solution.payload_kg, fresh.solution.payload_kg, 1e-4);
  EXPECT_NEAR(kept.result.objective, fresh.result.objective, 1e-6);
  EXPECT_GT(first.solution.payload_kg - kept.solution.payload_kg, 10.0);  // the 350 km answer
  EXPECT_LE(std::abs(kept.result.iterations - fresh.result.iterations), 2);

  OptimizeRequest coarse = circular(c, 350.0);
  coarse.program.segments_per_burn = 10;
  coarse.solver.session = session;
  const OptimizeReport other = optimize(c.mission, coarse);
  EXPECT_EQ(other.status, "solved");
  EXPECT_FALSE(other.result.reused_session);
  EXPECT_EQ(session->reused_solves(), 1);
}

// Ipopt 3.11 starts an application's max_cpu_time clock at its first solve only: a
// re-optimisation after the process has spent more than the limit elsewhere (flights,
// re-flights, other points of a map) must still get the whole limit for itself.
TEST(SolverSession, ReoptimisationGetsItsOwnCpuTimeLimit) {
  const CaseFile c = load_default_case();
  const auto session = std::make_shared<SolverSession>();
  OptimizeRequest rq = circular(c, 300.0);
  rq.solver.session = session;
  rq.solver.max_cpu_time_s = 4.0;
  const OptimizeReport first = optimize(c.mission, rq);
  ASSERT_EQ(first.status, "solved");
  // More CPU than the limit, spent outside Ipopt (the process's CPU clock; Ipopt reads
  // its user time).
  const std::clock_t t0 = std::clock();
  volatile double sink = 0.0;
  while (static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC < 1.25 * rq.solver.max_cpu_time_s)
    for (int i = 0; i < 1000000; ++i) sink = sink + std::sqrt(sink + 1.0);  // user time, few clock reads
  rq.warm_start = WarmStart::from(first.result);
  const OptimizeReport again = optimize(c.mission, rq);
  EXPECT_EQ(again.status, "solved") << again.result.brief_report();
  EXPECT_TRUE(again.result.reused_session);
  EXPECT_NEAR(again.solution.payload_kg, first.solution.payload_kg, 1e-4);
}

// After the kick the start depends on the payload, so each point is a fixed point of
// several solves. A warm map (neighbour's primal-dual start, one kept Ipopt application,
// no simulated guess) and a cold map (every point a lone `optimize`) reach the same
// verified payload at 350 km, the warm point in fewer Ipopt iterations, its solves
// re-optimising the kept application.
TEST(PayloadMap, WarmAndColdPointsAgreeAfterTheKick) {
  const CaseFile c = load_default_case();
  PayloadMapRequest rq;
  rq.base.sim = c.sim;
  rq.base.fits_dir = source("data/fits");
  rq.altitudes_km = {300.0, 350.0};
  const PayloadMap warm = payload_map(c.mission, rq);
  rq.warm_start = false;
  const PayloadMap cold = payload_map(c.mission, rq);
  ASSERT_EQ(warm.points.size(), 2u);
  ASSERT_EQ(cold.points.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const PayloadMapPoint &w = warm.points[k], &cd = cold.points[k];
    std::printf("%g km: warm %s kg, %d solves (%d re-optimised), %d iterations, %.3f s; cold %s kg, %d solves, %d "
                "iterations, %.3f s\n",
                w.altitude_km, w.payload_kg ? std::to_string(*w.payload_kg).c_str() : "-", w.solves, w.reused_solves,
                w.iterations, w.wall_s, cd.payload_kg ? std::to_string(*cd.payload_kg).c_str() : "-", cd.solves,
                cd.iterations, cd.wall_s);
    ASSERT_TRUE(w.payload_kg);
    ASSERT_TRUE(cd.payload_kg);
    EXPECT_NEAR(*w.payload_kg, *cd.payload_kg, 1e-4);
    EXPECT_EQ(cd.reused_solves, 0);
  }
  const PayloadMapPoint &w = warm.points[1], &cd = cold.points[1];
  EXPECT_TRUE(w.warm_started);
  EXPECT_FALSE(cd.warm_started);
  EXPECT_LT(w.iterations, cd.iterations);
  EXPECT_EQ(w.reused_solves, w.solves);  // the layout of the first point's solves
  EXPECT_GE(warm.points[0].reused_solves, 1);  // its own payload iterations after the first
}

// The secant predictor is exact on data linear in the parameter, also backwards and
// beyond the two points; the bound multipliers it extrapolates stay non-negative; two
// solutions of different layouts give the later one.
TEST(WarmStart, ExtrapolatedIsTheSecantThroughTwoSolutions) {
  const WarmStart a{{1.0, -2.0}, {0.5, 0.0}, {0.2, 0.1}, {3.0}};
  const WarmStart b{{2.0, -1.0}, {0.1, 0.0}, {0.3, 0.1}, {1.0}};
  const WarmStart c = WarmStart::extrapolated(a, 300.0, b, 350.0, 450.0);  // two steps beyond b
  ASSERT_EQ(c.z.size(), 2u);
  EXPECT_DOUBLE_EQ(c.z[0], 4.0);
  EXPECT_DOUBLE_EQ(c.z[1], 1.0);
  EXPECT_DOUBLE_EQ(c.constraint_multipliers[0], -3.0);  // a sign change is kept
  EXPECT_DOUBLE_EQ(c.bound_multipliers_lower[0], 0.0);  // 0.1 - 2 * 0.4 < 0: clamped
  EXPECT_DOUBLE_EQ(c.bound_multipliers_upper[0], 0.5);
  const WarmStart back = WarmStart::extrapolated(a, 300.0, b, 350.0, 325.0);  // between them
  EXPECT_DOUBLE_EQ(back.z[0], 1.5);
  EXPECT_DOUBLE_EQ(back.bound_multipliers_lower[0], 0.3);
  const WarmStart other{{1.0}, {0.0}, {0.0}, {}};
  EXPECT_EQ(WarmStart::extrapolated(other, 300.0, b, 350.0, 400.0).z, b.z);
  EXPECT_EQ(WarmStart::extrapolated(a, 350.0, b, 350.0, 400.0).z, b.z);
}

// Along a curve of the map the optimum moves smoothly with the altitude, so the secant
// through the 300 and 325 km solutions lands nearer the 350 km solution than the 325 km
// solution does, and a map with the predictor reaches the same payloads as one without
// it in fewer iterations at the points it predicts (from lift-off: one solve per point).
TEST(PayloadMap, SecantPredictorStartsNearerAndSavesIterations) {
  const CaseFile c = load_default_case();
  const OptimizeReport p300 = optimize(c.mission, circular(c, 300.0));
  ASSERT_EQ(p300.status, "solved");
  OptimizeRequest rq325 = circular(c, 325.0);
  rq325.warm_start = WarmStart::from(p300.result);
  const OptimizeReport p325 = optimize(c.mission, rq325);
  OptimizeRequest rq350 = circular(c, 350.0);
  rq350.warm_start = WarmStart::from(p325.result);
  const OptimizeReport p350 = optimize(c.mission, rq350);
  ASSERT_EQ(p325.status, "solved");
  ASSERT_EQ(p350.status, "solved");
  const WarmStart predicted =
      WarmStart::extrapolated(WarmStart::from(p300.result), 300.0, WarmStart::from(p325.result), 325.0, 350.0);
  // Distances with each variable relative to its size at 350 km (SI values span 1 to 1e7).
  const std::vector<double>& z = p350.result.z;
  ASSERT_EQ(predicted.z.size(), z.size());
  double miss_predicted = 0.0, miss_neighbour = 0.0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double w = 1.0 + std::fabs(z[i]);
    miss_predicted = std::hypot(miss_predicted, (predicted.z[i] - z[i]) / w);
    miss_neighbour = std::hypot(miss_neighbour, (p325.result.z[i] - z[i]) / w);
  }
  std::printf("distance to the 350 km solution: secant %.3e, neighbour %.3e\n", miss_predicted, miss_neighbour);
  EXPECT_LT(miss_predicted, 0.05 * miss_neighbour);  // about 0.01 measured

  PayloadMapRequest map_rq;
  map_rq.base = circular(c, 300.0);
  map_rq.altitudes_km = {300.0, 325.0, 350.0, 375.0};
  const PayloadMap with = payload_map(c.mission, map_rq);
  map_rq.secant_predictor = false;
  const PayloadMap without = payload_map(c.mission, map_rq);
  ASSERT_EQ(with.points.size(), 4u);
  ASSERT_EQ(without.points.size(), 4u);
  int it_with = 0, it_without = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const PayloadMapPoint &w = with.points[k], &o = without.points[k];
    std::printf("%g km: secant %s kg, %d iterations; neighbour %s kg, %d iterations\n", w.altitude_km,
                w.payload_kg ? std::to_string(*w.payload_kg).c_str() : "-", w.iterations,
                o.payload_kg ? std::to_string(*o.payload_kg).c_str() : "-", o.iterations);
    ASSERT_TRUE(w.payload_kg);
    ASSERT_TRUE(o.payload_kg);
    EXPECT_NEAR(*w.payload_kg, *o.payload_kg, 1e-3);
    if (k >= 2) {
      it_with += w.iterations;
      it_without += o.iterations;
    }
  }
  EXPECT_LT(it_with, it_without);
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
