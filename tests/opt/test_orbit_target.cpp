// Orbit targets as terminal constraints: the smooth target functions against finite
// differences and against the elements of core/orbit.hpp, and the paper's rocket
// solved for its maximum payload into circular orbits, re-flown with CVODE.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimize.hpp"
#include "ascendo/opt/orbit_target.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

std::string fits_dir() { return std::string(ASCENDO_SOURCE_DIR) + "/data/fits"; }

// An eccentric inclined orbit state (elements chosen away from every degenerate case).
OrbitalElements sample_elements() {
  OrbitalElements el;
  el.a_m = 7218.6e3;
  el.e = 0.0805;
  el.i_rad = deg_to_rad(36.3);
  el.raan_rad = deg_to_rad(251.0);
  el.arg_perigee_rad = deg_to_rad(121.0);
  el.true_anomaly_rad = deg_to_rad(-20.0 + 360.0);
  return el;
}

OrbitTarget all_elements_of(const EarthModel& e, const OrbitalElements& el) {
  OrbitTarget t;
  t.perigee_altitude_m = el.perigee_radius_m() - e.radius_m;
  t.apogee_altitude_m = el.apogee_radius_m() - e.radius_m;
  t.inclination_deg = rad_to_deg(el.i_rad);
  t.raan_deg = rad_to_deg(el.raan_rad);
  t.arg_perigee_deg = rad_to_deg(el.arg_perigee_rad);
  return t;
}

std::vector<double> rows_at(const OrbitTargetFunctions& fn, const double* x, std::vector<double>* lo = nullptr,
                            std::vector<double>* hi = nullptr, std::vector<double>* sc = nullptr) {
  std::vector<double> g(OrbitTargetFunctions::kMaxRows), l(g.size()), h(g.size()), s(g.size());
  const int n = fn.evaluate<double>(x, g.data(), l.data(), h.data(), s.data());
  g.resize(n);
  l.resize(n);
  h.resize(n);
  s.resize(n);
  if (sc) *sc = s;
  if (lo) *lo = l;
  if (hi) *hi = h;
  return g;
}

TEST(OrbitTarget, FunctionsVanishOnTheOrbitOfTheirElements) {
  const EarthModel earth = EarthModel::paper();
  const OrbitalElements el = sample_elements();
  Vec3<double> r, v;
  state_from_elements(earth.mu_m3ps2, el, r, v);
  const double x[6] = {r(0), r(1), r(2), v(0), v(1), v(2)};
  // Perigee and apogee; then a with e; then each apsis alone with e.
  std::vector<OrbitTarget> targets;
  targets.push_back(all_elements_of(earth, el));
  OrbitTarget ae;
  ae.semi_major_axis_m = el.a_m;
  ae.eccentricity = el.e;
  ae.inclination_deg = rad_to_deg(el.i_rad);
  targets.push_back(ae);
  OrbitTarget pe;
  pe.perigee_altitude_m = el.perigee_radius_m() - earth.radius_m;
  pe.eccentricity = el.e;
  targets.push_back(pe);
  OrbitTarget ap;
  ap.apogee_altitude_m = el.apogee_radius_m() - earth.radius_m;
  ap.eccentricity = el.e;
  targets.push_back(ap);
  for (const OrbitTarget& t : targets) {
    t.validate(earth);
    const OrbitTargetFunctions fn{t, earth};
    std::vector<double> lo, hi, sc;
    const std::vector<double> g = rows_at(fn, x, &lo, &hi, &sc);
    ASSERT_EQ(static_cast<int>(g.size()), fn.count());
    for (std::size_t k = 0; k < g.size(); ++k) {
      if (lo[k] == hi[k]) {
        EXPECT_NEAR(g[k], 0.0, 1e-9 * sc[k]) << "row " << k;  // sc: the row's SI unit
      } else {
        EXPECT_GT(g[k], 0.0) << "row " << k;  // the sign rows hold strictly
      }
    }
  }
  // A different node or argument of perigee, 180° away, violates the sign rows and
  // 30° away the equality rows: the rows identify the angle, not just its line.
  for (double shift : {180.0, 30.0}) {
    OrbitTarget t = all_elements_of(earth, el);
    t.raan_deg = *t.raan_deg + shift - 360.0;
    t.arg_perigee_deg = *t.arg_perigee_deg + shift;
    const std::vector<double> g = rows_at(OrbitTargetFunctions{t, earth}, x);
    const std::size_t n = g.size();  // ..., Ω eq, Ω sign, ω eq, ω sign
    if (shift == 180.0) {
      EXPECT_LT(g[n - 3], 0.0);
      EXPECT_LT(g[n - 1], 0.0);
    } else {
      EXPECT_GT(std::fabs(g[n - 4]), 0.1);
      EXPECT_GT(std::fabs(g[n - 2]), 0.01);
    }
  }
}

TEST(OrbitTarget, CircularRowsVanishOnlyOnTheCircularOrbit) {
  const EarthModel earth = EarthModel::paper();
  OrbitTarget t;
  t.circular_altitude_m = 400e3;
  const OrbitTargetFunctions fn{t, earth};
  OrbitalElements el;
  el.a_m = earth.radius_m + 400e3;
  el.i_rad = 0.6;
  el.raan_rad = 1.0;
  el.true_anomaly_rad = 2.0;
  Vec3<double> r, v;
  state_from_elements(earth.mu_m3ps2, el, r, v);
  double x[6] = {r(0), r(1), r(2), v(0), v(1), v(2)};
  for (double g : rows_at(fn, x)) EXPECT_NEAR(g, 0.0, 1e-9);
  // 1 m/s more speed breaks the energy row by 2 dv / v.
  x[3] += v(0) / v.norm();
  x[4] += v(1) / v.norm();
  x[5] += v(2) / v.norm();
  EXPECT_NEAR(rows_at(fn, x)[2], 2.0 / v.norm(), 1e-6);
}

// AD derivatives of every row against central differences.
TEST(OrbitTarget, DerivativesMatchFiniteDifferences) {
  const EarthModel earth = EarthModel::paper();
  const OrbitalElements el = sample_elements();
  Vec3<double> r, v;
  state_from_elements(earth.mu_m3ps2, el, r, v);
  // A state off the target, so that no row is at a special point.
  const double x0[6] = {r(0) + 3e3, r(1) - 2e3, r(2) + 1e3, v(0) + 5.0, v(1) - 7.0, v(2) + 3.0};
  std::vector<OrbitTarget> targets{all_elements_of(earth, el)};
  OrbitTarget c;
  c.circular_altitude_m = 300e3;
  c.inclination_deg = 40.0;
  c.raan_deg = 120.0;
  targets.push_back(c);
  OrbitTarget pe;
  pe.perigee_altitude_m = 250e3;
  pe.eccentricity = 0.05;
  targets.push_back(pe);
  OrbitTarget ap;
  ap.apogee_altitude_m = 900e3;
  ap.eccentricity = 0.05;
  targets.push_back(ap);
  using D = Dual<6>;
  for (const OrbitTarget& t : targets) {
    const OrbitTargetFunctions fn{t, earth};
    D xd[6], gd[OrbitTargetFunctions::kMaxRows];
    for (int i = 0; i < 6; ++i) xd[i] = D::variable(x0[i], i);
    const int n = fn.evaluate<D>(xd, gd);
    for (int i = 0; i < 6; ++i) {
      const double h = i < 3 ? 1.0 : 1e-3;  // m, m/s
      double xp[6], xm[6];
      std::copy(x0, x0 + 6, xp);
      std::copy(x0, x0 + 6, xm);
      xp[i] += h;
      xm[i] -= h;
      const std::vector<double> gp = rows_at(fn, xp), gm = rows_at(fn, xm);
      for (int k = 0; k < n; ++k) {
        const double fd = (gp[k] - gm[k]) / (2.0 * h);
        EXPECT_NEAR(gd[k].v(i), fd, 1e-6 * std::fabs(fd) + 1e-13) << "row " << k << " input " << i;
      }
    }
  }
}

TEST(OrbitTarget, DegenerateAndOverdeterminedTargetsAreRejected) {
  const EarthModel earth = EarthModel::paper();
  OrbitTarget t;
  EXPECT_THROW(t.validate(earth), InputError);  // nothing requested
  t.eccentricity = 0.0;
  EXPECT_THROW(t.validate(earth), InputError);  // e = 0: circular form needed
  t = {};
  t.perigee_altitude_m = t.apogee_altitude_m = 400e3;
  EXPECT_THROW(t.validate(earth), InputError);
  t = {};
  t.circular_altitude_m = 400e3;
  t.eccentricity = 0.01;
  EXPECT_THROW(t.validate(earth), InputError);
  t = {};
  t.circular_altitude_m = 400e3;
  t.inclination_deg = 40.0;
  EXPECT_NO_THROW(t.validate(earth));
}

// The simulator's per-stage coast (StagingPlan::coast_before_s): stage 3 ignites the
// given time after stage 2 separates, with the mass unchanged in between; the
// vector is validated.
TEST(OrbitTarget, SimulatorCoastsBeforeAnIgnition) {
  const CaseFile c = load_default_case();
  SimOptions o = c.sim;
  o.propagate_stages = false;
  Mission m = c.mission;
  m.staging.coast_before_s = {0.0, 0.0, 40.0};
  const SimulationResult r = simulate(m, o);
  const FlightEvent* sep = r.find(EventKind::kSeparation, 0, 2);
  const FlightEvent* ign = r.find(EventKind::kIgnition, 0, 3);
  ASSERT_TRUE(sep && ign);
  EXPECT_NEAR(ign->at.t_s - sep->at.t_s, 40.0, 1e-9);
  EXPECT_NEAR(ign->at.mass_kg, sep->at.mass_kg - m.vehicle.stages[1].structure_kg, 1e-9);
  const SimulationResult r0 = simulate(c.mission, o);
  EXPECT_NEAR(r.injection->t_s, r0.injection->t_s + 40.0, 1e-9);
  m.staging.coast_before_s = {5.0, 0.0, 0.0};
  EXPECT_THROW(simulate(m, o), InputError);
  m.staging.coast_before_s = {0.0, 1.0};
  EXPECT_THROW(simulate(m, o), InputError);
}

// A circular orbit of the paper's rocket as a request: the case's integrator, 20
// segments per burn, the fits of data/.
OptimizeRequest circular_request(const CaseFile& c, double altitude_m, AscentObjective objective) {
  OptimizeRequest rq;
  rq.orbit.circular_altitude_m = altitude_m;
  rq.objective = objective;
  rq.sim = c.sim;
  rq.program.segments_per_burn = 20;
  rq.fits_dir = fits_dir();
  return rq;
}

struct Capability {
  double altitude_km;
  OptimizeReport run;
};

Capability max_payload(double altitude_km, int segments, const SolverOptions& so = {}) {
  const CaseFile c = load_default_case();
  OptimizeRequest rq = circular_request(c, altitude_km * 1e3, AscentObjective::kMaximumPayload);
  rq.program.segments_per_burn = segments;
  rq.solver = so;
  return {altitude_km, optimize(c.mission, rq)};
}

// The maximum payload into a circular orbit, re-flown with CVODE: the re-flown
// orbit lies on the target (altitude 1 km, e 1e-3) and in the plane of the
// no-yaw collocation (0.02°); the payload falls as the orbit rises.
TEST(OrbitTarget, MaximumPayloadFallsWithAltitudeAndReflies) {
  const EarthModel earth = EarthModel::paper();
  std::vector<Capability> caps;
  for (double h : {300.0, 400.0, 500.0}) caps.push_back(max_payload(h, 20));
  for (const Capability& c : caps) {
    const OptimizeReport& run = c.run;
    std::printf("%.0f km: %s, payload %.3f kg, %d solves, %.2f s\n", c.altitude_km,
                run.result.brief_report().c_str(), run.solution.payload_kg, run.solves,
                run.solve_wall_s);
    ASSERT_TRUE(run.result.solved()) << run.result.ipopt_status;
    ASSERT_TRUE(run.resimulated.has_value());
    EXPECT_EQ(run.status, "solved");
    const OrbitalElements& col = run.solution.orbit;
    const OrbitalElements& re = run.resimulated->orbit;
    EXPECT_NEAR(col.a_m - earth.radius_m, c.altitude_km * 1e3, 1.0);
    EXPECT_LT(col.e, 1e-6);
    const double alt = 0.5 * (re.perigee_radius_m() + re.apogee_radius_m()) - earth.radius_m;
    std::printf("  re-flown: a-Re %.3f km, e %.2e, i %.4f deg (collocation %.4f)\n", alt / 1e3, re.e,
                rad_to_deg(re.i_rad), rad_to_deg(col.i_rad));
    EXPECT_NEAR(re.perigee_radius_m() - earth.radius_m, c.altitude_km * 1e3, 1e3);
    EXPECT_NEAR(re.apogee_radius_m() - earth.radius_m, c.altitude_km * 1e3, 1e3);
    EXPECT_LT(re.e, 1e-3);
    EXPECT_NEAR(rad_to_deg(re.i_rad), rad_to_deg(col.i_rad), 0.02);
    // The re-flown vehicle carries the optimised payload.
    EXPECT_NEAR(run.mission.vehicle.payload_kg, run.solution.payload_kg, 1e-9);
  }
  for (std::size_t k = 1; k < caps.size(); ++k)
    EXPECT_LT(caps[k].run.solution.payload_kg, caps[k - 1].run.solution.payload_kg);
}

// A free coast before stage 3 (the solid third stage waits to circularise): more
// payload than the direct ascent, a coast inside its bound, and the CVODE re-flight
// with the solved coast (StagingPlan::coast_before_s) on the target.
TEST(OrbitTarget, CoastBeforeTheLastStageRaisesThePayloadAndReflies) {
  const EarthModel earth = EarthModel::paper();
  const CaseFile c = load_default_case();
  OptimizeRequest rq = circular_request(c, 500e3, AscentObjective::kMaximumPayload);
  rq.program.coast_max_s = {0.0, 0.0, 1500.0};
  const OptimizeReport run = optimize(c.mission, rq);
  const SolveResult& r = run.result;
  std::printf("%s, payload %.3f kg, coast %.3f s\n", r.brief_report().c_str(), run.solution.payload_kg,
              run.solution.coast_s[2]);
  ASSERT_TRUE(r.solved()) << r.ipopt_status;
  ASSERT_EQ(r.phases.size(), 4u);  // burn 1, burn 2, coast, burn 3
  EXPECT_GT(run.solution.coast_s[2], 10.0);
  EXPECT_LT(run.solution.coast_s[2], 1499.0);
  EXPECT_EQ(run.solution.coast_s[1], 0.0);
  // The coast is unpowered: the mass does not change along it.
  const PhaseTrajectory& coast = r.phases[2];
  EXPECT_NEAR(coast.state.front()(6), coast.state.back()(6), 1e-9);
  EXPECT_NEAR(coast.end_time_s() - coast.start_time_s(), run.solution.coast_s[2], 1e-9);
  ASSERT_TRUE(run.resimulated.has_value());
  EXPECT_NEAR(run.mission.staging.coast_before_s[2], run.solution.coast_s[2], 1e-12);
  const OrbitalElements& re = run.resimulated->orbit;
  EXPECT_NEAR(re.perigee_radius_m() - earth.radius_m, 500e3, 1e3);
  EXPECT_NEAR(re.apogee_radius_m() - earth.radius_m, 500e3, 1e3);
  EXPECT_LT(re.e, 1e-3);
  EXPECT_NEAR(rad_to_deg(re.i_rad), rad_to_deg(run.solution.orbit.i_rad), 0.02);
  // The direct ascent to 500 km carries less (docs/reproduction.md: 126.6 kg).
  EXPECT_GT(run.solution.payload_kg, max_payload(500.0, 20).run.solution.payload_kg + 10.0);
}

// A q·α limit (150 kPa·deg, about a sixth of the unconstrained peak) holds at every
// collocation point and on the re-flight, costs payload, and the re-flown orbit stays
// on the target.
TEST(OrbitTarget, QAlphaLimitHoldsAndCostsPayload) {
  const EarthModel earth = EarthModel::paper();
  const CaseFile c = load_default_case();
  OptimizeRequest rq = circular_request(c, 400e3, AscentObjective::kMaximumPayload);
  const OptimizeReport free_run = optimize(c.mission, rq);
  const double limit = 150e3 * kRadPerDeg;  // Pa·rad
  rq.limits.max_q_alpha_pa_rad = limit;
  const OptimizeReport run = optimize(c.mission, rq);
  ASSERT_TRUE(free_run.result.solved());
  ASSERT_TRUE(run.result.solved()) << run.result.ipopt_status;
  EXPECT_GT(free_run.solution.path.max_q_alpha_pa_rad, 3.0 * limit);  // the limit binds
  // The collocation holds the bound it was given, the requested one or, after a
  // back-off, a tighter one; the re-flight holds the requested one within 0.2 %.
  const double imposed = run.backoff.imposed.back().max_q_alpha_pa_rad;
  EXPECT_LE(imposed, limit);
  EXPECT_LT(run.solution.path.max_q_alpha_pa_rad, imposed * (1.0 + 1e-6));
  EXPECT_GT(run.solution.path.max_q_alpha_pa_rad, imposed * (1.0 - 1e-3));  // and is active
  EXPECT_LT(run.resimulated->path.max_q_alpha_pa_rad, limit * (1.0 + rq.tolerances.path_relative));
  EXPECT_EQ(run.status, "solved");
  EXPECT_LT(run.solution.payload_kg, free_run.solution.payload_kg);
  EXPECT_GT(run.solution.payload_kg, 0.9 * free_run.solution.payload_kg);
  ASSERT_TRUE(run.resimulated.has_value());
  const OrbitalElements& re = run.resimulated->orbit;
  EXPECT_NEAR(re.perigee_radius_m() - earth.radius_m, 400e3, 1e3);
  EXPECT_NEAR(re.apogee_radius_m() - earth.radius_m, 400e3, 1e3);
  EXPECT_LT(re.e, 1e-3);
}

// A last stage that may cut off early (liquid), with the paper's 200 kg and the
// final mass maximised: it stops before its burn time into the 271.56 km circular
// orbit, the final mass is the payload, the structure and the unburnt propellant,
// and the vehicle re-flown with the shortened burn reaches the target.
TEST(OrbitTarget, EarlyCutOffMaximisesFinalMass) {
  const EarthModel earth = EarthModel::paper();
  const CaseFile c = load_default_case();
  OptimizeRequest rq = circular_request(c, 271.56e3, AscentObjective::kMaximumFinalMass);
  rq.program.cutoff_min_s = {0.0, 0.0, 50.0};
  const OptimizeReport run = optimize(c.mission, rq);
  const SolveResult& r = run.result;
  ASSERT_TRUE(r.solved()) << r.ipopt_status;
  const Stage& s3 = c.mission.vehicle.stages.back();
  std::printf("last burn %.3f s of %.3f, final mass %.3f kg\n", run.solution.last_burn_s, s3.burn_time_s,
              run.solution.final_mass_kg);
  EXPECT_EQ(run.solution.payload_kg, c.mission.vehicle.payload_kg);  // fixed
  EXPECT_LT(run.solution.last_burn_s, s3.burn_time_s - 1.0);
  EXPECT_GT(run.solution.last_burn_s, 50.0);
  EXPECT_NEAR(run.solution.final_mass_kg,
              c.mission.vehicle.payload_kg + s3.structure_kg + s3.mdot_kgps() * (s3.burn_time_s - run.solution.last_burn_s),
              1e-6);
  ASSERT_TRUE(run.resimulated.has_value());
  EXPECT_NEAR(run.resimulated->injection.mass_kg, run.solution.final_mass_kg, 1e-6);
  const OrbitalElements& re = run.resimulated->orbit;
  EXPECT_NEAR(re.perigee_radius_m() - earth.radius_m, 271.56e3, 1e3);
  EXPECT_NEAR(re.apogee_radius_m() - earth.radius_m, 271.56e3, 1e3);
  EXPECT_LT(re.e, 1e-3);
}

// Stage 2 allowed to cut off early (a liquid stage in the middle of the stack), the
// paper's 200 kg fixed and the steering minimised into the 271.56 km circular
// orbit, which the full burns overshoot (the vehicle lifts 286 kg there): the
// optimiser shortens burn 2, the unburnt propellant separates with stage 2 (the
// mass jump at the staging is structure + ṁ × the time cut), and the vehicle
// re-flown with the shortened burn reaches the orbit and drops a stage 2 of that
// mass. (The steering cost is not compared with the all-burns-fixed solve: the
// problem is not convex, and from the same gravity-turn guess Ipopt ends in a
// different local minimum, 0.622 against 0.594 rad² s.)
TEST(OrbitTarget, MiddleStageCutOffSeparatesItsUnburntPropellant) {
  const EarthModel earth = EarthModel::paper();
  const CaseFile c = load_default_case();
  OptimizeRequest rq = circular_request(c, 271.56e3, AscentObjective::kMinimumSteering);
  const OptimizeReport fixed = optimize(c.mission, rq);
  rq.program.cutoff_min_s = {0.0, 20.0, 0.0};
  const OptimizeReport run = optimize(c.mission, rq);
  ASSERT_TRUE(fixed.result.solved()) << fixed.result.ipopt_status;
  const SolveResult& r = run.result;
  ASSERT_TRUE(r.solved()) << r.ipopt_status;
  const Stage& s2 = c.mission.vehicle.stages[1];
  const double burn2 = run.solution.stage_burn_s.at(1);
  std::printf("stage 2 burns %.3f s of %.3f; steering %.6g rad^2 s (all burns fixed: %.6g)\n", burn2,
              s2.burn_time_s, r.objective, fixed.result.objective);
  EXPECT_LT(burn2, s2.burn_time_s - 1.0);
  EXPECT_GT(burn2, 20.0);
  EXPECT_NEAR(run.solution.stage_burn_s.at(2), c.mission.vehicle.stages[2].burn_time_s, 1e-9);
  EXPECT_EQ(run.solution.payload_kg, c.mission.vehicle.payload_kg);
  // The mass jump between burns 2 and 3 (no coasts, so phases 1 and 2).
  ASSERT_EQ(r.phases.size(), 3u);
  const double unburnt = s2.mdot_kgps() * (s2.burn_time_s - burn2);
  EXPECT_NEAR(r.phases[1].state.back()(6) - r.phases[2].state.front()(6), s2.structure_kg + unburnt, 1e-6);
  ASSERT_TRUE(run.resimulated.has_value());
  const OrbitalElements& re = run.resimulated->orbit;
  EXPECT_NEAR(re.perigee_radius_m() - earth.radius_m, 271.56e3, 1e3);
  EXPECT_NEAR(re.apogee_radius_m() - earth.radius_m, 271.56e3, 1e3);
  EXPECT_LT(re.e, 1e-3);
  const BodyTrajectory* stage2 = nullptr;
  for (const BodyTrajectory& b : run.resimulated->simulation.bodies)
    if (b.stage == 2) stage2 = &b;
  ASSERT_NE(stage2, nullptr);
  ASSERT_FALSE(stage2->samples.empty());
  EXPECT_NEAR(stage2->samples.front().mass_kg, s2.structure_kg + unburnt, 1e-6);
}

// The other two shapes of a cut-off: stage 1 (its burn counted from lift-off, the
// optimisation starting after the rise and kick), and stage 2 followed by a free
// coast (the unburnt propellant leaves before the coast, whose mass is constant).
TEST(OrbitTarget, FirstStageAndCoastedCutOffsDropTheirUnburntPropellant) {
  const EarthModel earth = EarthModel::paper();
  const CaseFile c = load_default_case();
  for (const int stage : {1, 2}) {
    OptimizeRequest rq = circular_request(c, 271.56e3, AscentObjective::kMinimumSteering);
    rq.program.cutoff_min_s.assign(3, 0.0);
    rq.program.cutoff_min_s[static_cast<std::size_t>(stage - 1)] = 60.0;
    if (stage == 2) rq.program.coast_max_s = {0.0, 0.0, 200.0};
    const OptimizeReport run = optimize(c.mission, rq);
    const SolveResult& r = run.result;
    ASSERT_TRUE(r.solved()) << "stage " << stage << ": " << r.ipopt_status;
    const Stage& st = c.mission.vehicle.stages[static_cast<std::size_t>(stage - 1)];
    const double burn = run.solution.stage_burn_s.at(static_cast<std::size_t>(stage - 1));
    const double unburnt = st.mdot_kgps() * (st.burn_time_s - burn);
    std::printf("stage %d burns %.3f s of %.3f, %.1f kg unburnt\n", stage, burn, st.burn_time_s, unburnt);
    EXPECT_LT(burn, st.burn_time_s - 1.0);
    // Phases: burn 1, burn 2, [coast], burn 3; the drop follows the cut burn.
    const std::size_t cut = static_cast<std::size_t>(stage - 1);
    ASSERT_EQ(r.phases.size(), stage == 2 ? 4u : 3u);
    EXPECT_NEAR(r.phases[cut].state.back()(6) - r.phases[cut + 1].state.front()(6), st.structure_kg + unburnt,
                1e-6);
    if (stage == 2) {
      EXPECT_GT(run.solution.coast_s.at(2), 1.0);
      EXPECT_NEAR(r.phases[2].state.front()(6), r.phases[2].state.back()(6), 1e-9);  // coast
    }
    ASSERT_TRUE(run.resimulated.has_value());
    const OrbitalElements& re = run.resimulated->orbit;
    EXPECT_NEAR(re.perigee_radius_m() - earth.radius_m, 271.56e3, 1e3);
    EXPECT_NEAR(re.apogee_radius_m() - earth.radius_m, 271.56e3, 1e3);
    EXPECT_LT(re.e, 1e-3);
    int dropped = 0;
    for (const BodyTrajectory& b : run.resimulated->simulation.bodies)
      if (b.stage == stage) {
        ++dropped;
        ASSERT_FALSE(b.samples.empty());
        EXPECT_NEAR(b.samples.front().mass_kg, st.structure_kg + unburnt, 1e-6);
      }
    EXPECT_EQ(dropped, 1);
  }
}

// A cut-off is refused, with the key named, for a stage with strap-on boosters (it
// burns in several phases), for sizes that are not one per stage, for a minimum burn
// not within the stage's burn or ending before the optimisation starts; a coast
// before stage 1 is refused. ProgramOptions::validate is where the program checks
// them, and OptimizeRequest::validate passes them on before any work.
std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(OrbitTarget, CutOffNeedsAStageBurningAlone) {
  const CaseFile c = load_default_case();
  ProgramOptions o;
  o.cutoff_min_s = {0.0, 20.0, 0.0};
  EXPECT_NO_THROW(o.validate(c.mission));
  o.cutoff_min_s = {0.0, 20.0, 10.0};  // several stages may cut off
  EXPECT_NO_THROW(o.validate(c.mission));
  o.cutoff_min_s = {0.0, 20.0};  // one value per stage
  EXPECT_NE(input_error_of([&] { o.validate(c.mission); }).find("cutoff_min_s: one value per stage"),
            std::string::npos);
  o.cutoff_min_s = {0.0, 0.0, c.mission.vehicle.stages[2].burn_time_s};  // not within the burn
  EXPECT_NE(input_error_of([&] { o.validate(c.mission); }).find("cutoff_min_s[2]"), std::string::npos);
  o.cutoff_min_s = {0.0, -1.0, 0.0};
  EXPECT_NE(input_error_of([&] { o.validate(c.mission); }).find("cutoff_min_s[1]"), std::string::npos);
  // Stage 1's shortest burn counts from lift-off: 10 s ends before the kick (15 s).
  o.cutoff_min_s = {10.0, 0.0, 0.0};
  EXPECT_NO_THROW(o.validate(c.mission));
  const double t_kick = c.mission.pitch.rise_duration_s + c.mission.pitch.kick_duration_s;
  EXPECT_NE(input_error_of([&] { program_burns(c.mission, o, t_kick); }).find("cutoff_min_s[0]"),
            std::string::npos);
  EXPECT_NO_THROW(program_burns(c.mission, o, 0.0));  // from lift-off it is a burn of 10 s
  // A coast before stage 1 does not exist.
  o.cutoff_min_s.clear();
  o.coast_max_s = {10.0, 0.0, 0.0};
  EXPECT_NE(input_error_of([&] { o.validate(c.mission); }).find("coast_max_s[0]"), std::string::npos);
  o.coast_max_s = {0.0, 0.0};
  EXPECT_NE(input_error_of([&] { o.validate(c.mission); }).find("coast_max_s: one value per stage"),
            std::string::npos);
  // Stage 1 of the Andøya vehicle burns beside strap-on boosters, in three phases.
  const CaseFile b = load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/boosters_andoya.toml");
  ASSERT_GT(b.mission.vehicle.burn_phases().size(), b.mission.vehicle.stages.size());
  OptimizeRequest rq = circular_request(b, 300e3, AscentObjective::kMinimumSteering);
  rq.program.cutoff_min_s = {20.0, 0.0, 0.0};
  EXPECT_NE(input_error_of([&] { rq.program.validate(b.mission); }).find("vehicle.boosters"), std::string::npos);
  EXPECT_NE(input_error_of([&] { rq.validate(b.mission); }).find("vehicle.boosters"), std::string::npos);
  EXPECT_NE(input_error_of([&] { optimize(b.mission, rq); }).find("vehicle.boosters"), std::string::npos);
  rq.program.cutoff_min_s = {100.0, 0.0, 0.0};  // within stage 1's burn, still refused
  EXPECT_NE(input_error_of([&] { rq.validate(b.mission); }).find("vehicle.boosters"), std::string::npos);
  rq.program.cutoff_min_s = {0.0, 20.0, 0.0};  // stage 2 burns alone
  EXPECT_NO_THROW(rq.validate(b.mission));
  rq.program.cutoff_min_s = {0.0, 20.0};
  EXPECT_NE(input_error_of([&] { rq.validate(b.mission); }).find("cutoff_min_s: one value per stage"),
            std::string::npos);
}

// An orbit beyond the vehicle's energy ends with Ipopt's infeasibility status, and
// nothing is re-flown.
TEST(OrbitTarget, UnreachableOrbitIsReportedInfeasible) {
  // Even without payload the vehicle tops out near 750 km (docs/reproduction.md).
  const Capability c = max_payload(1000.0, 20);
  const SolveResult& r = c.run.result;
  std::printf("%s\n", r.brief_report().c_str());
  EXPECT_FALSE(r.solved());
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.ipopt_status;
  EXPECT_FALSE(c.run.resimulated.has_value());
  EXPECT_FALSE(c.run.verification.has_value());
  EXPECT_EQ(c.run.status, to_string(SolveStatus::kInfeasible));
}

}  // namespace
