// The throttle as an optimisation control on the Kourou example
// (data/cases/liquid_kourou.toml): with the bounds pinned at the value a fixed
// schedule holds, the free-throttle program (ThrottledBurnDynamics, a burn of free
// duration ending when the propellant is exhausted) reproduces the fixed-schedule
// solution; its re-flight flies the solution's throttle.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimize.hpp"
#include "ascendo/opt/orbit_target.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

OptimizeRequest request(const CaseFile& c) {
  OptimizeRequest rq;
  set_orbit_element(rq.orbit, "circular_km", 400.0);
  rq.objective = AscentObjective::kMaximumPayload;
  rq.limits.max_angle_of_attack_deg = 5.0;
  rq.sim = c.sim;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  return rq;
}

TEST(ThrottleOptimize, BoundsPinnedAtAConstantScheduleReproduceTheFixedSolution) {
  CaseFile c = load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/liquid_kourou.toml");
  // A constant schedule at 0.9: the same engines, the burn 1/0.9 as long.
  Stage& s1 = c.mission.vehicle.stages[0];
  const double full = s1.mdot_kgps();
  s1.fly_throttle(ThrottleSchedule({{0.0, 0.9}}, "test", "throttle"));
  ASSERT_NEAR(s1.mdot_kgps(), full, 1e-9 * full);
  const OptimizeReport fixed = optimize(c.mission, request(c));
  ASSERT_EQ(fixed.status, "solved");
  Mission pinned = c.mission;
  pinned.vehicle.stages[0].throttle_min = pinned.vehicle.stages[0].throttle_max = 0.9;
  const OptimizeReport chosen = optimize(pinned, request(c));
  ASSERT_EQ(chosen.status, "solved");
  // The same problem in two transcriptions (a fixed burn time; a free one the
  // propellant constraint pins): the same answer to the solver's tolerance.
  EXPECT_NEAR(chosen.solution.payload_kg, fixed.solution.payload_kg, 0.05);
  EXPECT_NEAR(chosen.solution.stage_burn_s[0], fixed.solution.stage_burn_s[0], 1e-3);
  EXPECT_NEAR(chosen.resimulated->orbit.a_m, fixed.resimulated->orbit.a_m, 50.0);
  // The throttled program's controls carry the throttle, at its pinned value.
  for (const PhaseTrajectory& ph : chosen.result.phases) {
    if (!ph.is_coast() && ph.control.front().size() == 4) {
      for (const auto& u : ph.control) EXPECT_NEAR(u(3), 0.9, 1e-9);
    }
  }
}

}  // namespace
