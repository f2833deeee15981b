// size_propulsion refuses a first stage that cannot lift the vehicle off the pad
// (T/W <= 1 at lift-off) and derived motor values that overflow; an upper stage
// may have T/W < 1.
#include <gtest/gtest.h>

#include <string>

#include "ascendo/vehicle/staging.hpp"

namespace {

ascendo::StagedVehicle two_stages() {
  ascendo::StagedVehicle v;
  v.payload_kg = 100.0;
  v.stages = {ascendo::sized_stage("1", 9000.0, 1000.0, 2500.0), ascendo::sized_stage("2", 900.0, 100.0, 3000.0)};
  return v;
}

std::string problem(const std::vector<double>& tw) {
  try {
    ascendo::size_propulsion(two_stages(), tw);
  } catch (const ascendo::InputError& e) {
    return e.key() + ": " + e.problem();
  }
  return "";
}

TEST(Liftoff, FirstStageMustOutweighTheVehicle) {
  for (const double tw : {0.5, 0.999, 1.0})
    EXPECT_NE(problem({tw, 1.0}).find("stage 1 thrust_to_weight: the lift-off thrust-to-weight ratio must exceed 1"),
              std::string::npos)
        << tw;
  EXPECT_EQ(problem({1.001, 0.5}), "");  // an upper stage may be below 1
  // The thrust is T/W times the lift-off weight: 1.2 g0 (11100 kg).
  const ascendo::PropulsionSizing p = ascendo::size_propulsion(two_stages(), {1.2, 0.5});
  EXPECT_NEAR(p.stages[0].thrust_N, 1.2 * ascendo::kG0_mps2 * 11100.0, 1e-6);
}

TEST(Liftoff, OverflowingMotorIsRefused) {
  EXPECT_NE(problem({1e308, 1.0}).find("not all positive and finite"), std::string::npos);
}

}  // namespace
