// The turn-rate limit judged on the CVODE re-flight (opt/verify.hpp): the measurement
// on constructed samples against the analytic rate of a uniform rotation, and on the
// paper's minimum-steering injection with --max-pitch-rate-dps against the rate of the
// collocation's own controls of the same solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimize.hpp"
#include "ascendo/opt/verify.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

// The unit vector at `deg` from x towards y in the xy plane.
Vec3<double> towards(double deg) { return {std::cos(deg_to_rad(deg)), std::sin(deg_to_rad(deg)), 0.0}; }

// Burn 1 (stage 1) turns at 0.5 deg/s from 10 to 20 s; at 20 s burn 2 (stage 2) takes
// over 5 deg further round (a jump at the shared instant) and turns at 0.8 deg/s, with a
// sample 0.1 ms after the one at 23 s that is 0.01 deg off the rotation (a steep
// difference over a step the measurement skips).
Resimulation constructed_reflight() {
  Resimulation r;
  for (int i = 0; i <= 10; ++i) r.attitude.push_back({10.0 + i, 1, towards(0.5 * i), 1e3, 1.0});
  const double start = 5.0 + 0.5 * 10;
  for (int i = 0; i <= 6; ++i) {
    r.attitude.push_back({20.0 + i, 2, towards(start + 0.8 * i), 1e3, 1.0});
    if (i == 3) r.attitude.push_back({23.0001, 2, towards(start + 0.8 * 3 + 0.01), 1e3, 1.0});
  }
  PhaseExtremes b1, b2;
  b1.burn = 1;
  b1.stage = 1;
  b2.burn = 2;
  b2.stage = 2;
  r.path.phases = {b1, b2};
  return r;
}

TEST(ReflightTurnRate, UniformRotationsAndTheirJumpMeasured) {
  const Resimulation r = constructed_reflight();
  const TurnRate rate = reflown_turn_rate(r);
  EXPECT_NEAR(rate.max_dps, 0.8, 1e-9);  // not the 5 deg jump, not the 0.01 deg over 0.1 ms
  EXPECT_EQ(rate.burn, 2);
  EXPECT_GT(rate.t_s, 20.0);
  // Burn 1 alone: its 0.5 deg/s.
  Resimulation first = r;
  first.attitude.resize(11);
  EXPECT_NEAR(reflown_turn_rate(first).max_dps, 0.5, 1e-9);
  EXPECT_EQ(reflown_turn_rate(Resimulation{}).max_dps, 0.0);

  AscentPathLimits lim;
  lim.max_pitch_rate_dps = 0.6;
  const PathLimitCheck c = verify_path_limits(lim, r);
  ASSERT_EQ(c.checks.size(), 1u);
  const PathLimitCheckItem& k = c.checks[0];
  EXPECT_EQ(k.name, "turn_rate_dps");
  EXPECT_FALSE(k.passed);
  EXPECT_NEAR(k.excess, 0.2, 1e-9);
  EXPECT_EQ(k.burn, 2);
  EXPECT_EQ(k.stage, 2);
  EXPECT_NE(c.failures().find("turn_rate_dps: re-flown 0.8"), std::string::npos) << c.failures();
  ReflightTolerances tol;
  tol.set("rate_dps", 0.25);
  EXPECT_TRUE(verify_path_limits(lim, r, tol).passed());
  EXPECT_THROW(tol.set("rate_dps", 0.0), InputError);
  lim.max_pitch_rate_dps = 0.8;
  EXPECT_TRUE(verify_path_limits(lim, r).passed());
}

// The largest turn rate between consecutive collocation points of each burn (the
// controls the limit bounds), deg/s.
double collocation_turn_rate_dps(const SolveResult& r) {
  double worst = 0.0;
  for (const PhaseTrajectory& ph : r.phases) {
    if (ph.is_coast()) continue;
    for (std::size_t j = 0; j + 1 < ph.time_s.size(); ++j) {
      const Vec3<double> a = ph.control[j].head<3>(), b = ph.control[j + 1].head<3>();
      worst = std::max(worst, rad_to_deg(std::atan2(a.cross(b).norm(), a.dot(b))) / (ph.time_s[j + 1] - ph.time_s[j]));
    }
  }
  return worst;
}

// The paper's injection at minimum steering turns at up to 0.92 deg/s; held to
// 0.6 deg/s the limit binds, the re-flight verifies with the limit judged on it, and
// its measured rate is the collocation's to within what sampling the quadratic control
// between the points adds.
TEST(ReflightTurnRate, LimitedPaperInjectionVerifiesOnTheReflight) {
  const CaseFile c = load_default_case();
  OptimizeRequest rq;
  rq.injection = InjectionTarget{c.target->radius_m, c.target->inertial_speed_mps, c.target->inertial_flight_angle_deg,
                                 VelocityFrameKind::kInertial};
  rq.sim = c.sim;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  const double limit = 0.6;
  rq.limits.max_pitch_rate_dps = limit;
  const OptimizeReport rep = optimize(c.mission, rq);
  ASSERT_TRUE(rep.resimulated && rep.path_check) << rep.status << " " << rep.reflight_error;
  const double col = collocation_turn_rate_dps(rep.result);
  const TurnRate flown = reflown_turn_rate(*rep.resimulated);
  std::printf("turn rate: collocation %.6f deg/s, re-flight %.6f deg/s at t = %.2f s (burn %d), %d back-off solves\n",
              col, flown.max_dps, flown.t_s, flown.burn, rep.backoff.solves);
  EXPECT_EQ(rep.status, "solved") << rep.path_check->failures();
  const auto it = std::find_if(rep.path_check->checks.begin(), rep.path_check->checks.end(),
                               [](const PathLimitCheckItem& k) { return k.name == "turn_rate_dps"; });
  ASSERT_NE(it, rep.path_check->checks.end());
  EXPECT_TRUE(it->passed);
  EXPECT_DOUBLE_EQ(it->reflown, flown.max_dps);
  EXPECT_GT(col, 0.99 * rep.backoff.imposed.back().max_pitch_rate_dps);  // the limit binds
  EXPECT_NEAR(flown.max_dps, col, 0.04);
  EXPECT_LE(flown.max_dps, limit + ReflightTolerances{}.turn_rate_dps);
}

}  // namespace
