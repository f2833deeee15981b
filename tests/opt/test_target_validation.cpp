// Physical validation of orbit targets before any work (OrbitTarget::validate,
// validate_for_site): the perigee a target implies against the surface plus the
// 80 km floor, escape trajectories named as such, and the inclinations a direct
// ascent reaches from the site's latitude.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimize.hpp"
#include "ascendo/opt/orbit_target.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

std::string problem_of(const OrbitTarget& t, const EarthModel& e) {
  try {
    t.validate(e);
  } catch (const InputError& err) {
    return std::string(err.key()) + ": " + err.problem();
  }
  return "";
}

TEST(TargetValidation, ImpliedPerigeeBelowTheSurfaceIsRefused) {
  const EarthModel earth = EarthModel::paper();
  OrbitTarget t;
  t.apogee_altitude_m = 300e3;
  t.eccentricity = 0.05;
  // r_p = r_a (1 - e) / (1 + e), computed here from the numbers.
  const double hp_km = ((earth.radius_m + 300e3) * 0.95 / 1.05 - earth.radius_m) / 1e3;
  ASSERT_NEAR(hp_km, -336.0, 0.1);
  ASSERT_NEAR(*t.implied_perigee_radius_m(earth), earth.radius_m + hp_km * 1e3, 1e-6);
  const std::string p = problem_of(t, earth);
  EXPECT_NE(p.find("apogee_altitude and eccentricity"), std::string::npos) << p;
  EXPECT_NE(p.find("-336.0 km altitude"), std::string::npos) << p;
  // a (1 - e) just under and just over the 80 km floor.
  t = {};
  t.eccentricity = 0.01;
  t.semi_major_axis_m = (earth.radius_m + 79e3) / 0.99;
  EXPECT_NE(problem_of(t, earth).find("semi_major_axis and eccentricity"), std::string::npos);
  t.semi_major_axis_m = (earth.radius_m + 81e3) / 0.99;
  EXPECT_EQ(problem_of(t, earth), "");
  // A perigee, a circular altitude, an apogee below 80 km; a below the floor.
  for (const double h : {79e3, 0.0, -10e3}) {
    OrbitTarget u;
    u.perigee_altitude_m = h;
    EXPECT_NE(problem_of(u, earth).find("perigee_altitude"), std::string::npos);
    u = {};
    u.circular_altitude_m = h;
    EXPECT_NE(problem_of(u, earth).find("circular_altitude"), std::string::npos);
    u = {};
    u.apogee_altitude_m = h;
    EXPECT_NE(problem_of(u, earth).find("apogee_altitude"), std::string::npos);
    u = {};
    u.semi_major_axis_m = earth.radius_m + h;
    EXPECT_NE(problem_of(u, earth).find("semi_major_axis"), std::string::npos);
  }
  t = {};
  t.circular_altitude_m = OrbitTarget::kMinimumPerigeeAltitude_m;
  EXPECT_EQ(problem_of(t, earth), "");
}

TEST(TargetValidation, EscapeIsNamedAsSuch) {
  const EarthModel earth = EarthModel::paper();
  for (const double e : {1.0, 1.5, 1e300}) {
    OrbitTarget t;
    t.eccentricity = e;
    const std::string p = problem_of(t, earth);
    EXPECT_NE(p.find("escape"), std::string::npos) << p;
    EXPECT_EQ(p.find("below the surface"), std::string::npos) << p;
  }
  OrbitTarget t;
  t.eccentricity = std::nan("");
  EXPECT_NE(problem_of(t, earth).find("finite"), std::string::npos);
}

// The simulator names an escape trajectory too: the paper's third stage with
// 2.5 times its exhaust velocity leaves the Earth (e > 1).
TEST(TargetValidation, SimulatorNamesAnEscape) {
  CaseFile c = load_default_case();
  c.mission.vehicle.stages.back().exhaust_velocity_mps *= 2.5;
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_TRUE(r.orbit.has_value());
  ASSERT_GE(r.orbit->e, 1.0);
  EXPECT_FALSE(r.reached_orbit());
  EXPECT_NE(r.termination.find("escape"), std::string::npos) << r.termination;
  EXPECT_EQ(r.termination.find("below the surface"), std::string::npos) << r.termination;
}

TEST(TargetValidation, InclinationBelowTheSiteLatitudeNeedsYaw) {
  const EarthModel earth = EarthModel::paper();
  OrbitTarget t;
  t.circular_altitude_m = 300e3;
  t.inclination_deg = 5.0;
  // From 12 deg: a vertical-plane ascent reaches [12, 168] deg.
  EXPECT_TRUE(t.needs_dog_leg(12.0));
  EXPECT_TRUE(t.needs_dog_leg(-12.0));
  EXPECT_THROW(t.validate_for_site(earth, 12.0, false), InputError);
  EXPECT_NO_THROW(t.validate_for_site(earth, 12.0, true));
  EXPECT_NO_THROW(t.validate_for_site(earth, 4.9, false));
  t.inclination_deg = 170.0;
  EXPECT_THROW(t.validate_for_site(earth, 12.0, false), InputError);
  t.inclination_deg = 12.5;
  EXPECT_FALSE(t.needs_dog_leg(12.0));
  // The library's pipeline refuses it before simulating anything: the request is
  // validated first, so the refusal comes ahead of the missing models (no models,
  // no fits directory) that would stop it next.
  const CaseFile c = load_default_case();
  OptimizeRequest rq;
  rq.sim = c.sim;
  rq.orbit.circular_altitude_m = 300e3;
  rq.orbit.inclination_deg = std::fabs(c.mission.site.latitude_deg) - 1.0;
  for (const bool through_optimize : {false, true}) {
    try {
      if (through_optimize)
        optimize(c.mission, rq);
      else
        rq.validate(c.mission);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "inclination");
      EXPECT_NE(std::string(e.problem()).find("dog-leg"), std::string::npos) << e.problem();
    }
  }
  // With yaw allowed the same request passes validation.
  rq.program.allow_yaw = true;
  EXPECT_NO_THROW(rq.validate(c.mission));
}

}  // namespace
