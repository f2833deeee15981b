// The pitch-kick calibration without a bracket from the caller: targets of three kinds
// on the paper's case and on a two-stage liquid vehicle from Mahia
// (tests/data/two_stage_calibrate.toml), each answer re-flown as `ascendo simulate`
// flies it (spent stages followed, trajectory sampled), independently of the
// calibration's own shortened flights.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ascendo/core/error.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/calibration.hpp"

namespace {

using namespace ascendo;

std::string source(const char* rel) { return std::string(ASCENDO_SOURCE_DIR) + "/" + rel; }

CaseFile two_stage() { return load_case_file(source("tests/data/two_stage_calibrate.toml")); }

SimulationResult reflight(const CaseFile& c, double kick_deg) {
  Mission m = c.mission;
  m.pitch.kick_angle_deg = kick_deg;
  return simulate(m, c.sim);
}

TEST(Calibration, PaperAltitudeTargetFindsTheRadiusCalibration) {
  // Table 3's radius 6649.7 km as an altitude above the case's sphere: the same kick as
  // the case file's radius calibration.
  CaseFile c = load_default_case();
  const double in_file = c.mission.pitch.kick_angle_deg;
  c.mission.pitch.kick_angle_deg = 3.0;
  const KickCalibration cal =
      calibrate_kick(c.mission, c.sim, CalibrationTarget::altitude(6649.7e3 - c.mission.earth.radius_m));
  ASSERT_TRUE(cal.converged) << cal.failure;
  EXPECT_EQ(cal.target.kind, CalibrationTargetKind::kAltitude);
  EXPECT_NEAR(cal.kick_angle_deg, in_file, 1e-7);
  EXPECT_LT(std::fabs(cal.error_m), 1.0);
  EXPECT_NEAR(cal.injection.r_m, 6649.7e3, 1.0);
}

TEST(Calibration, TwoStageRadiusOutsideTheOldFixedBracket) {
  const CaseFile c = two_stage();
  const double target = 6700e3;
  // The fixed bracket of earlier versions, [0.05, 5] deg, holds no solution ...
  EXPECT_THROW(calibrate_kick_angle(c.mission, c.sim, target, 0.05, 5.0), SolveError);
  // ... the scan over [0.01, 45] deg finds one.
  const KickCalibration cal = calibrate_kick(c.mission, c.sim, CalibrationTarget::radius(target));
  ASSERT_TRUE(cal.converged) << cal.failure;
  EXPECT_TRUE(cal.kick_angle_deg < 0.05 || cal.kick_angle_deg > 5.0) << cal.kick_angle_deg;
  const SimulationResult r = reflight(c, cal.kick_angle_deg);
  ASSERT_TRUE(r.reached_orbit()) << r.termination;
  EXPECT_LT(std::fabs(r.injection->r_m - target), 1.0);
  EXPECT_NEAR(r.injection->r_m, cal.injection.r_m, 1e-6);
}

TEST(Calibration, TwoStagePerigeeOnBothBranches) {
  // The perigee rises with the kick to a maximum and falls again: two kicks reach it.
  const CaseFile c = two_stage();
  const double target = 6550e3;
  const KickCalibration lofted = calibrate_kick(c.mission, c.sim, CalibrationTarget::perigee(target));
  CalibrationOptions o;
  o.branch = KickBranch::kDepressed;
  const KickCalibration depressed = calibrate_kick(c.mission, c.sim, CalibrationTarget::perigee(target), o);
  ASSERT_TRUE(lofted.converged) << lofted.failure;
  ASSERT_TRUE(depressed.converged) << depressed.failure;
  EXPECT_LT(lofted.kick_angle_deg, depressed.kick_angle_deg - 1e-3);
  for (const KickCalibration* cal : {&lofted, &depressed}) {
    const SimulationResult r = reflight(c, cal->kick_angle_deg);
    ASSERT_TRUE(r.reached_orbit()) << r.termination;
    EXPECT_LT(std::fabs(r.orbit->perigee_radius_m() - target), 1.0) << cal->kick_angle_deg;
  }
  // The lofted solution injects higher, climbing; the depressed one lower.
  EXPECT_GT(lofted.injection.r_m, depressed.injection.r_m);
  EXPECT_LT(lofted.injection.inertial_flight_angle_deg, 90.0);
}

TEST(Calibration, AnUnreachableTargetSaysWhatTheScanReached) {
  const CaseFile c = two_stage();
  try {
    calibrate_kick(c.mission, c.sim, CalibrationTarget::perigee(20000e3));
    FAIL() << "no SolveError";
  } catch (const SolveError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no kick angle in [0.01, 45] deg reaches the injection perigee 20000.000 km"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("it ranges from"), std::string::npos) << what;
  }
}

TEST(Calibration, AFlightIntoTheGroundCountsAsTheSurface) {
  // A kick of 45 deg bends the two-stage vehicle into the ground before its last burnout.
  const CaseFile c = two_stage();
  const SimulationResult r = reflight(c, 45.0);
  ASSERT_FALSE(r.injection.has_value()) << r.termination;
  const EarthModel& e = c.mission.earth;
  EXPECT_EQ(CalibrationTarget::radius(7e6).achieved_m(e, r), e.radius_m);
  EXPECT_EQ(CalibrationTarget::altitude(3e5).achieved_m(e, r), 0.0);
  EXPECT_EQ(CalibrationTarget::perigee(7e6).achieved_m(e, r), 0.0);
}

TEST(Calibration, TargetsAndOptionsAreChecked) {
  const CaseFile c = load_default_case();
  const double re = c.mission.earth.radius_m;
  EXPECT_THROW(calibrate_kick(c.mission, c.sim, CalibrationTarget::radius(re)), InputError);
  EXPECT_THROW(calibrate_kick(c.mission, c.sim, CalibrationTarget::perigee(re - 1.0)), InputError);
  EXPECT_THROW(calibrate_kick(c.mission, c.sim, CalibrationTarget::altitude(0.0)), InputError);
  EXPECT_THROW(calibrate_kick(c.mission, c.sim, CalibrationTarget::altitude(NAN)), InputError);
  EXPECT_THROW(calibrate_kick(c.mission, c.sim, CalibrationTarget::radius(1.1e8)), InputError);
  CalibrationOptions o;
  o.min_kick_deg = 5.0;
  o.max_kick_deg = 5.0;
  EXPECT_THROW(calibrate_kick(c.mission, c.sim, CalibrationTarget::radius(6649.7e3), o), InputError);
  o = {};
  o.scan_points = 1;
  EXPECT_THROW(calibrate_kick(c.mission, c.sim, CalibrationTarget::radius(6649.7e3), o), InputError);
}

}  // namespace
