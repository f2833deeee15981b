// A calibration whose root find closes on a flight that does not reach orbit (a
// radius 60 m above the surface: the vehicle falls back through it) is not
// converged and says why.
#include <gtest/gtest.h>

#include <string>

#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/calibration.hpp"

namespace {

TEST(CalibrationFailure, AFlightThatFallsBackIsNotACalibration) {
  const ascendo::CaseFile c = ascendo::load_default_case();
  const double r = c.mission.earth.radius_m + 60.0;
  const ascendo::KickCalibration cal = ascendo::calibrate_kick_angle(c.mission, c.sim, r);
  // The residual is zero (the trajectory does pass the radius) ...
  EXPECT_LT(std::fabs(cal.error_m), 1.0);
  // ... but on the way down, below orbit.
  EXPECT_FALSE(cal.converged);
  EXPECT_NE(cal.failure.find("does not reach orbit"), std::string::npos) << cal.failure;
  EXPECT_GT(cal.injection.flight_angle_deg, 90.0);  // descending
}

TEST(CalibrationFailure, AConvergedCalibrationHasNoFailure) {
  const ascendo::CaseFile c = ascendo::load_default_case();
  const ascendo::KickCalibration cal = ascendo::calibrate_kick_angle(c.mission, c.sim, 6649.7e3);
  EXPECT_TRUE(cal.converged);
  EXPECT_EQ(cal.failure, "");
}

}  // namespace
