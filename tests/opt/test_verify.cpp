// Judging a re-flight (opt/verify.hpp): each check against an analytic orbit, the
// angle wrap, a hyperbolic re-flight, the tolerance keys, and the paper's solve at
// 2 and 20 segments per burn re-flown by CVODE (the coarse mesh misses the target).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimize.hpp"
#include "ascendo/opt/verify.hpp"
#include "kourou_request.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

// The paper's Table 3 injection state (the [target] of the default case).
InjectionTarget table3() {
  const CaseFile c = load_default_case();
  if (!c.target) throw InputError(c.mission.source, "target", "the paper case has no [target]");
  return {c.target->radius_m, c.target->inertial_speed_mps, c.target->inertial_flight_angle_deg,
          VelocityFrameKind::kInertial};
}

// The paper's problem as a request: Table 3, the case's integrator, the fits of data/.
OptimizeRequest paper_request(const CaseFile& c, int segments) {
  OptimizeRequest rq;
  rq.injection = table3();
  rq.sim = c.sim;
  rq.program.segments_per_burn = segments;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  return rq;
}

const ReflightCheckItem* find(const ReflightCheck& c, const std::string& name) {
  for (const auto& i : c.checks)
    if (i.name == name) return &i;
  return nullptr;
}

// The state at perigee of an orbit with perigee and apogee radii rp, ra and
// inclination i (node on the x axis, perigee at the node).
OrbitalElements orbit_at_perigee(const EarthModel& earth, double rp, double ra, double i_rad,
                                 double dv_mps = 0.0) {
  const double a = 0.5 * (rp + ra);
  const double v = std::sqrt(earth.mu_m3ps2 * (2.0 / rp - 1.0 / a)) + dv_mps;
  return elements_from_state(earth.mu_m3ps2, Vec3<double>(rp, 0.0, 0.0),
                             Vec3<double>(0.0, v * std::cos(i_rad), v * std::sin(i_rad)));
}

TEST(Verify, InjectionStateChecks) {
  const InjectionTarget t = table3();
  ASSERT_EQ(t.radius_m, 6649.7e3);  // Table 3
  ASSERT_EQ(t.speed_mps, 8041.57);
  ASSERT_EQ(t.flight_angle_deg, 90.94);
  FlightPoint p;
  p.r_m = t.radius_m + 900.0;
  p.inertial_speed_mps = t.speed_mps - 0.9;
  p.inertial_flight_angle_deg = t.flight_angle_deg + 0.019;
  ReflightCheck c = verify_reflight(t, p);
  ASSERT_EQ(c.checks.size(), 3u);
  EXPECT_TRUE(c.passed()) << c.failures();
  EXPECT_TRUE(c.failures().empty());
  EXPECT_NEAR(find(c, "r_km")->difference, 0.9, 1e-9);
  // 1.1 km off: the radius alone fails, with the numbers in the message.
  p.r_m = t.radius_m - 1100.0;
  c = verify_reflight(t, p);
  EXPECT_FALSE(c.passed());
  EXPECT_FALSE(find(c, "r_km")->passed);
  EXPECT_TRUE(find(c, "inertial_speed_mps")->passed);
  EXPECT_NEAR(find(c, "r_km")->difference, -1.1, 1e-9);
  EXPECT_NE(c.failures().find("r_km: re-flown 6648.6, target 6649.7, difference -1.1 exceeds 1"),
            std::string::npos)
      << c.failures();
  // A wider tolerance from the --reflight-tol key accepts it.
  ReflightTolerances tol;
  tol.set("r_km", 2.0);
  EXPECT_TRUE(verify_reflight(t, p, tol).passed());
  // A NaN never passes.
  p.inertial_speed_mps = std::nan("");
  EXPECT_FALSE(verify_reflight(t, p, tol).passed());
}

TEST(Verify, EarthRelativeFrameChecksRelativeSpeed) {
  InjectionTarget t = table3();
  t.frame = VelocityFrameKind::kEarthRelative;
  t.speed_mps = 7600.0;
  t.flight_angle_deg = 90.0;
  FlightPoint p;
  p.r_m = t.radius_m;
  p.speed_mps = 7600.5;
  p.flight_angle_deg = 90.01;
  p.inertial_speed_mps = 8000.0;  // not the target's frame: not compared
  const ReflightCheck c = verify_reflight(t, p);
  EXPECT_TRUE(c.passed()) << c.failures();
  EXPECT_NE(find(c, "speed_mps"), nullptr);
  EXPECT_EQ(find(c, "inertial_speed_mps"), nullptr);
}

TEST(Verify, OrbitElementsAgainstVisViva) {
  const EarthModel earth = EarthModel::paper();
  const double Re = earth.radius_m;
  OrbitTarget t;
  t.perigee_altitude_m = 250e3;
  t.apogee_altitude_m = 800e3;
  t.inclination_deg = 89.8;
  const double rp = Re + 250e3, ra = Re + 800e3, i = 89.8 * kRadPerDeg;
  EXPECT_TRUE(verify_reflight(t, earth, orbit_at_perigee(earth, rp, ra, i)).passed());
  // 2 m/s more at perigee: the apogee rises by what vis-viva says, beyond 5 km.
  const double v = std::sqrt(earth.mu_m3ps2 * (2.0 / rp - 2.0 / (rp + ra))) + 2.0;
  const double a_new = 1.0 / (2.0 / rp - v * v / earth.mu_m3ps2);
  const double dra_km = (2.0 * a_new - rp - ra) / 1e3;
  ASSERT_GT(dra_km, 5.0);
  const ReflightCheck c = verify_reflight(t, earth, orbit_at_perigee(earth, rp, ra, i, 2.0));
  EXPECT_FALSE(c.passed());
  EXPECT_TRUE(find(c, "perigee_alt_km")->passed);
  EXPECT_TRUE(find(c, "inclination_deg")->passed);
  EXPECT_FALSE(find(c, "apogee_alt_km")->passed);
  EXPECT_NEAR(find(c, "apogee_alt_km")->difference, dra_km, 1e-6);
}

TEST(Verify, CircularTargetChecksBothApsides) {
  const EarthModel earth = EarthModel::paper();
  OrbitTarget t;
  t.circular_altitude_m = 300e3;
  const double r = earth.radius_m + 300e3;
  const ReflightCheck ok = verify_reflight(t, earth, orbit_at_perigee(earth, r, r, 0.5));
  ASSERT_EQ(ok.checks.size(), 3u);  // the perigee floor, the perigee and the apogee
  EXPECT_TRUE(ok.passed()) << ok.failures();
  // The coarse mesh: perigee 165.6 km, apogee 298.7 km.
  const ReflightCheck bad =
      verify_reflight(t, earth, orbit_at_perigee(earth, earth.radius_m + 165.6e3, earth.radius_m + 298.7e3, 0.5));
  EXPECT_FALSE(bad.passed());
  EXPECT_NEAR(find(bad, "perigee_alt_km")->difference, -134.4, 1e-6);
}

// A target that leaves the perigee free is not met by an orbit that falls back: every
// orbit check also needs a bound orbit with its perigee above the validation floor.
TEST(Verify, EveryOrbitCheckKeepsThePerigeeAboveTheFloor) {
  const EarthModel earth = EarthModel::paper();
  OrbitTarget t;
  t.semi_major_axis_m = 6800e3;
  const double Re = earth.radius_m;
  // a = 6800 km with the perigee 728 km below the surface (the re-flight).
  const double rp_low = Re - 728e3, ra_low = 2.0 * 6800e3 - rp_low;
  const ReflightCheck low = verify_reflight(t, earth, orbit_at_perigee(earth, rp_low, ra_low, 0.5));
  EXPECT_FALSE(low.passed());
  ASSERT_NE(find(low, "perigee_floor_alt_km"), nullptr);
  EXPECT_FALSE(find(low, "perigee_floor_alt_km")->passed);
  EXPECT_NEAR(find(low, "perigee_floor_alt_km")->reflown, -728.0, 1e-6);
  EXPECT_TRUE(find(low, "a_km")->passed);
  // The same a with the perigee 1 km above the 80 km floor passes; 1 km below fails.
  const double rp_ok = Re + 81e3;
  EXPECT_TRUE(verify_reflight(t, earth, orbit_at_perigee(earth, rp_ok, 2.0 * 6800e3 - rp_ok, 0.5)).passed());
  const double rp_bad = Re + 79e3;
  EXPECT_FALSE(verify_reflight(t, earth, orbit_at_perigee(earth, rp_bad, 2.0 * 6800e3 - rp_bad, 0.5)).passed());
  // An escape re-flight (e > 1) has a perigee above the floor but is no orbit.
  OrbitalElements hyperbola;
  hyperbola.a_m = -20000e3;
  hyperbola.e = 1.5;  // perigee radius a(1 - e) = 10 000 km
  OrbitTarget inc;
  inc.inclination_deg = 0.0;
  EXPECT_FALSE(verify_reflight(inc, earth, hyperbola).passed());
}

TEST(Verify, NodeDifferenceTakesTheShortWayRound) {
  const EarthModel earth = EarthModel::paper();
  OrbitTarget t;
  t.circular_altitude_m = 400e3;
  t.raan_deg = 359.99;
  OrbitalElements el;
  el.a_m = earth.radius_m + 400e3;
  el.e = 0.0;
  el.raan_rad = 0.005 * kRadPerDeg;
  const ReflightCheck c = verify_reflight(t, earth, el);
  EXPECT_NEAR(find(c, "raan_deg")->difference, 0.015, 1e-9);
  EXPECT_TRUE(c.passed()) << c.failures();
}

TEST(Verify, HyperbolicReflightHasNoApogee) {
  const EarthModel earth = EarthModel::paper();
  OrbitTarget t;
  t.circular_altitude_m = 300e3;
  const double r = earth.radius_m + 300e3;
  const double v_escape = std::sqrt(2.0 * earth.mu_m3ps2 / r);
  const OrbitalElements el = elements_from_state(earth.mu_m3ps2, Vec3<double>(r, 0.0, 0.0),
                                                 Vec3<double>(0.0, 1.1 * v_escape, 0.0));
  ASSERT_GT(el.e, 1.0);
  const ReflightCheck c = verify_reflight(t, earth, el);
  EXPECT_TRUE(find(c, "perigee_alt_km")->passed);  // it does pass 300 km at perigee
  EXPECT_FALSE(find(c, "apogee_alt_km")->passed);
  EXPECT_FALSE(c.passed());
}

TEST(Verify, ToleranceKeys) {
  ReflightTolerances tol;
  tol.set("alt_km", 2.5);
  tol.set("v_mps", 0.5);
  tol.set("gamma_deg", 0.01);
  tol.set("e", 1e-4);
  tol.set("angle_deg", 0.1);
  tol.set("argp_deg", 2.0);
  EXPECT_DOUBLE_EQ(tol.altitude_m, 2500.0);
  EXPECT_DOUBLE_EQ(tol.speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(tol.flight_angle_deg, 0.01);
  EXPECT_DOUBLE_EQ(tol.eccentricity, 1e-4);
  EXPECT_DOUBLE_EQ(tol.angle_deg, 0.1);
  EXPECT_DOUBLE_EQ(tol.arg_perigee_deg, 2.0);
  EXPECT_THROW(tol.set("r_m", 1.0), InputError);
  EXPECT_THROW(tol.set("r_km", 0.0), InputError);
  EXPECT_THROW(tol.set("r_km", -1.0), InputError);
  EXPECT_THROW(tol.set("r_km", std::nan("")), InputError);
  ReflightTolerances bad;
  bad.eccentricity = HUGE_VAL;
  EXPECT_THROW(bad.validate(), InputError);
  EXPECT_THROW(verify_reflight(OrbitTarget{}, EarthModel::paper(), OrbitalElements{}), InputError);
}

// The paper's problem solved and re-flown: 20 segments per burn land within
// 1 km / 1 m/s / 0.02 deg of the injection state (about 20 m, 12 mm/s), 2 segments
// do not (the transcription error of the coarse mesh: about -3.3 km, -40 m/s).
// The pipeline judges the injection state by its three checks and the re-flight's outcome.
TEST(Verify, PaperSolveVerifiedOnlyOnAFineEnoughMesh) {
  const CaseFile c = load_default_case();
  for (const int segments : {2, 20}) {
    const OptimizeReport rep = optimize(c.mission, paper_request(c, segments));
    ASSERT_TRUE(rep.result.solved()) << segments;
    ASSERT_TRUE(rep.resimulated.has_value()) << rep.reflight_error;
    ASSERT_TRUE(rep.verification.has_value());
    const ReflightCheck& check = *rep.verification;
    ASSERT_EQ(check.checks.size(), 4u);
    EXPECT_EQ(check.checks[0].name, "r_km");
    EXPECT_EQ(check.checks[1].name, "inertial_speed_mps");
    EXPECT_EQ(check.checks[2].name, "inertial_flight_angle_deg");
    // The re-flight's outcome (both meshes reach an orbit, about 270 km perigee).
    EXPECT_EQ(check.checks[3].name, "reached_orbit");
    EXPECT_EQ(check.checks[3].passed, rep.resimulated->simulation.reached_orbit());
    EXPECT_TRUE(rep.resimulated->simulation.reached_orbit());
    // The report's check is the re-flight's against the target, recomputed here.
    const ReflightCheck again = verify_reflight(table3(), rep.resimulated->injection);
    EXPECT_EQ(again.passed(), check.passed());
    EXPECT_EQ(find(again, "r_km")->difference, find(check, "r_km")->difference);
    if (segments == 2) {
      EXPECT_FALSE(check.passed());
      EXPECT_STREQ(verified_status(rep.result, check), "reflight_mismatch");
      EXPECT_EQ(rep.status, "reflight_mismatch");
      EXPECT_FALSE(rep.verified());
      EXPECT_LT(find(check, "r_km")->difference, -1.0);
      EXPECT_LT(find(check, "inertial_speed_mps")->difference, -10.0);
    } else {
      EXPECT_TRUE(check.passed()) << check.failures();
      EXPECT_STREQ(verified_status(rep.result, check), "solved");
      EXPECT_EQ(rep.status, "solved");
      EXPECT_TRUE(rep.verified());
      EXPECT_LT(std::fabs(find(check, "r_km")->difference), 0.1);
      EXPECT_LT(std::fabs(find(check, "inertial_speed_mps")->difference), 0.1);
    }
  }
}

// An orbit-targeting run is judged on its target's elements (a circular orbit: the
// perigee floor, the perigee and the apogee), an injection run on the injection
// state (above); a run whose solve fails is neither re-flown nor judged.
TEST(Verify, OrbitRunChoosesItsChecks) {
  const CaseFile c = load_default_case();
  OptimizeRequest rq = paper_request(c, 20);
  rq.injection.reset();
  rq.orbit.circular_altitude_m = 300e3;
  const OptimizeReport orbit = optimize(c.mission, rq);
  ASSERT_TRUE(orbit.verification.has_value()) << orbit.status << " " << orbit.reflight_error;
  const ReflightCheck& oc = *orbit.verification;
  ASSERT_EQ(oc.checks.size(), 3u);
  EXPECT_EQ(oc.checks[0].name, "perigee_floor_alt_km");
  EXPECT_EQ(oc.checks[1].name, "perigee_alt_km");
  EXPECT_EQ(oc.checks[2].name, "apogee_alt_km");
  EXPECT_TRUE(oc.passed()) << oc.failures();
  EXPECT_EQ(orbit.status, "solved");
  EXPECT_EQ(find(oc, "perigee_alt_km")->reflown,
            (orbit.resimulated->orbit.perigee_radius_m() - c.mission.earth.radius_m) / 1e3);
  // Two Ipopt iterations do not converge: no re-flight, no verdict, the solver's status.
  rq.solver.max_iterations = 2;
  const OptimizeReport cut = optimize(c.mission, rq);
  EXPECT_FALSE(cut.result.solved());
  EXPECT_FALSE(cut.resimulated.has_value());
  EXPECT_FALSE(cut.verification.has_value());
  EXPECT_FALSE(cut.verified());
  EXPECT_EQ(cut.status, to_string(cut.result.status));
  EXPECT_NE(cut.status, "solved");
}

// ---- the requested path limits on the re-flight ----------------------------------

// A constructed re-flight: stage 1 at 30 kPa with 5.1 deg, stage 2 at 10 Pa with 20 deg
// (where the bound fades), q up to 45.05 kPa in a coast.
Resimulation constructed_reflight() {
  Resimulation r;
  PhaseExtremes b1, c2, b2;
  b1.burn = 1;
  b1.stage = 1;
  c2.coast = true;
  c2.burn = 2;
  c2.stage = 2;
  b2.burn = 2;
  b2.stage = 2;
  r.attitude = {{10.0, 1, Vec3<double>::UnitX(), 30e3, 4.9}, {11.0, 1, Vec3<double>::UnitX(), 30e3, 5.1},
                {200.0, 2, Vec3<double>::UnitX(), 10.0, 20.0}};
  for (const ReflownAttitude& a : r.attitude) (a.burn == 1 ? b1 : b2).add(a.t_s, a.dynamic_pressure_pa, deg_to_rad(a.angle_of_attack_deg), UsualPathValues::kLoadedQ_pa);
  c2.add(150.0, 45.05e3, 0.0, UsualPathValues::kLoadedQ_pa);
  r.path.phases = {b1, c2, b2};
  r.path.finish();
  return r;
}

TEST(Verify, PathLimitsJudgedOnTheReflownSamples) {
  const Resimulation r = constructed_reflight();
  AscentPathLimits lim;
  lim.max_angle_of_attack_deg = 5.0;
  lim.max_dynamic_pressure_pa = 45e3;
  const PathLimitCheck c = verify_path_limits(lim, r);
  ASSERT_EQ(c.checks.size(), 2u);
  EXPECT_FALSE(c.passed());
  // q: 45.05 kPa in the coast before burn 2, 0.11 % above: within the 0.2 % tolerance.
  EXPECT_EQ(c.checks[0].name, "q_kpa");
  EXPECT_NEAR(c.checks[0].excess, 0.05, 1e-12);
  EXPECT_NEAR(c.checks[0].tolerance, 0.09, 1e-12);
  EXPECT_TRUE(c.checks[0].passed);
  EXPECT_TRUE(c.checks[0].coast);
  // α: 0.1 deg above at t = 11 s in stage 1 (q = 30 kPa: the faded bound is 5 deg to
  // 1e-12); the 20 deg at 10 Pa in stage 2 lie within the faded bound there,
  // acos(w cos 5° − (1 − w)) = 129.6 deg with w = 1 − exp(−10/50).
  const PathLimitCheckItem& a = c.checks[1];
  EXPECT_EQ(a.name, "angle_of_attack_deg");
  EXPECT_FALSE(a.passed);
  EXPECT_NEAR(a.excess, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(a.t_s, 11.0);
  EXPECT_EQ(a.burn, 1);
  EXPECT_EQ(a.stage, 1);
  EXPECT_NE(c.failures().find("angle_of_attack_deg: re-flown 5.1 at t = 11.00 s (burn 1, stage 1)"), std::string::npos)
      << c.failures();
  // Without the fade, stage 2's 20 deg is the largest excess; a looser tolerance passes stage 1.
  lim.aoa_fade_q_pa = 0.0;
  EXPECT_NEAR(verify_path_limits(lim, r).checks[1].excess, 15.0, 1e-9);
  lim.aoa_fade_q_pa = AscentPathLimits::kDefaultAoaFadeQ_pa;
  ReflightTolerances tol;
  tol.set("aoa_deg", 0.2);
  EXPECT_TRUE(verify_path_limits(lim, r, tol).passed());
  lim.max_dynamic_pressure_pa = 44e3;  // 1.05 kPa above
  const PathLimitCheck q = verify_path_limits(lim, r, tol);
  EXPECT_FALSE(q.checks[0].passed);
  EXPECT_NEAR(q.checks[0].excess, 1.05, 1e-9);
  // No limits: nothing to judge.
  EXPECT_TRUE(verify_path_limits(AscentPathLimits{}, r).checks.empty());
}

// The Kourou liquid launcher at 5 deg and 45 kPa, to 400 km at maximum payload.
using test::kourou_request;

CaseFile kourou() { return load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/liquid_kourou.toml"); }

// Without back-off the Kourou re-flight exceeds the angle-of-attack bound between
// collocation points (the quadratic control at the end of the bounded arc of burn 3,
// 45-65 s): status path_limit_exceeded, with the excess recomputed here from the
// re-flown states and thrust directions.
TEST(Verify, ReflightBeyondAPathLimitIsNotSolved) {
  const CaseFile c = kourou();
  OptimizeRequest rq = kourou_request(c);
  rq.max_backoff_solves = 0;
  const OptimizeReport rep = optimize(c.mission, rq);
  ASSERT_TRUE(rep.resimulated.has_value()) << rep.status;
  ASSERT_TRUE(rep.verification && rep.verification->passed()) << rep.verification->failures();
  ASSERT_TRUE(rep.path_check.has_value());
  EXPECT_EQ(rep.status, "path_limit_exceeded");
  EXPECT_FALSE(rep.verified());
  EXPECT_EQ(rep.backoff.stopped_by, "the back-off limit (0 re-solves)");
  const PathLimitCheckItem& a = rep.path_check->checks.at(1);
  EXPECT_EQ(a.name, "angle_of_attack_deg");
  EXPECT_FALSE(a.passed);
  // The largest α where q > 1 kPa, from the samples: v − ω × r − wind against the thrust.
  const Mission& m = rep.mission;
  double worst = 0.0, at = 0.0;
  for (const FlightPoint& p : rep.resimulated->simulation.bodies.front().samples)
    for (const ReflownAttitude& s : rep.resimulated->attitude) {
      if (s.t_s != p.t_s || s.dynamic_pressure_pa < 1e3) continue;
      const Vec3<double> r = p.x_eci.head<3>();
      Vec3<double> up, east, north;
      local_axes_eci(m.earth, r, up, east, north);
      double we, wn;
      m.wind->east_north(p.altitude_m, we, wn);
      const Vec3<double> air = p.x_eci.segment<3>(3) - Vec3<double>(0.0, 0.0, m.earth.omega_radps).cross(r) -
                               we * east - wn * north;
      const double alpha = rad_to_deg(std::atan2(s.thrust_dir_eci.cross(air).norm(), s.thrust_dir_eci.dot(air)));
      if (alpha > worst) worst = alpha, at = s.t_s;
    }
  std::printf("re-flown alpha %.4f deg at %.2f s, check %.4f deg at %.2f s (burn %d)\n", worst, at, a.reflown, a.t_s,
              a.burn);
  EXPECT_NEAR(a.reflown, worst, 1e-6);
  EXPECT_DOUBLE_EQ(a.t_s, at);
  EXPECT_NEAR(a.excess, worst - 5.0, 1e-6);
  EXPECT_GT(a.excess, 0.05);
  EXPECT_EQ(a.stage, 1);
}

// With the back-off the bound is tightened by the excess and the problem re-solved:
// the re-flight holds 5 deg within the tolerance, at a tighter imposed bound.
TEST(Verify, BackOffHoldsTheLimitOnTheReflight) {
  const CaseFile c = kourou();
  const OptimizeRequest rq = kourou_request(c);
  const OptimizeReport held = optimize(c.mission, rq);
  EXPECT_EQ(held.status, "solved") << (held.path_check ? held.path_check->failures() : held.status);
  ASSERT_TRUE(held.path_check.has_value());
  EXPECT_GE(held.backoff.solves, 1);
  ASSERT_EQ(held.backoff.imposed.size(), static_cast<std::size_t>(held.backoff.solves) + 1);
  EXPECT_DOUBLE_EQ(held.backoff.imposed.front().max_angle_of_attack_deg, 5.0);
  EXPECT_LT(held.backoff.imposed.back().max_angle_of_attack_deg, 5.0 - 0.05);
  EXPECT_DOUBLE_EQ(held.backoff.imposed.back().max_dynamic_pressure_pa, 45e3);  // q was within its limit
  EXPECT_TRUE(held.backoff.stopped_by.empty());
  EXPECT_LE(held.path_check->checks.at(1).reflown, 5.0 + rq.tolerances.angle_of_attack_deg);
}

}  // namespace

namespace {

// With dual_warm_start the back-off re-solves (and the payload iterations) start from the
// previous solve's multipliers as well as its primal point: the same answer, verified on
// the re-flight, in fewer Ipopt iterations than from the primal point alone.
TEST(Verify, BackOffFromThePreviousMultipliersReachesTheSameAnswer) {
  const CaseFile c = kourou();
  OptimizeRequest rq = kourou_request(c);
  const OptimizeReport primal = optimize(c.mission, rq);
  rq.dual_warm_start = true;
  const OptimizeReport dual = optimize(c.mission, rq);
  std::printf("primal only: %.4f kg, %d back-off solves, %d iterations; with multipliers: %.4f kg, %d, %d\n",
              primal.solution.payload_kg, primal.backoff.solves, primal.iterations_total, dual.solution.payload_kg,
              dual.backoff.solves, dual.iterations_total);
  ASSERT_EQ(primal.status, "solved");
  ASSERT_EQ(dual.status, "solved");
  ASSERT_GE(dual.backoff.solves, 1);
  ASSERT_EQ(dual.backoff.solves, primal.backoff.solves);
  EXPECT_NEAR(dual.solution.payload_kg, primal.solution.payload_kg, 0.02);
  // One count per run of the pipeline, summing to the total.
  ASSERT_EQ(dual.backoff.iterations.size(), dual.backoff.imposed.size());
  int sum = 0, back_primal = 0, back_dual = 0;
  for (std::size_t k = 0; k < dual.backoff.iterations.size(); ++k) {
    sum += dual.backoff.iterations[k];
    std::printf("run %zu: %d iterations from the primal point, %d with the multipliers\n", k,
                primal.backoff.iterations.at(k), dual.backoff.iterations[k]);
    if (k > 0) back_primal += primal.backoff.iterations.at(k), back_dual += dual.backoff.iterations[k];
  }
  EXPECT_EQ(sum, dual.iterations_total);
  EXPECT_LT(back_dual, back_primal);  // the back-off re-solves themselves
}

}  // namespace
