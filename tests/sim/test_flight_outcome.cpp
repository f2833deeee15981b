// How a flight ends (FlightOutcome): an orbit, a fall back to the ground, an escape,
// or a limit of the integration; each checked against a separate computation of the
// same physics.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/runge_kutta.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

using namespace ascendo;

CaseFile test_case(const char* name) {
  return load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/tests/data/cases/" + name);
}

CaseFile suborbital() { return test_case("suborbital_payload.toml"); }

int count(const SimulationResult& r, EventKind k, int body) {
  int n = 0;
  for (const FlightEvent& e : r.events) n += e.kind == k && e.body == body;
  return n;
}

// The paper's launcher with 500 kg instead of 200 kg: the last stage burns out on a
// bound path through the Earth, and the payload falls back with it. The fall is
// flown again here from the burnout state by fixed-step RK4 (sim/runge_kutta.hpp) on
// the same force model, and its crossing of the impact altitude (1 cm below the
// surface) located by bisection of the last step. CVODE flies at tight tolerances,
// so that both integrators' errors are far below the bounds.
TEST(FlightOutcome, SuborbitalPayloadFallsWhereAnIndependentFallLands) {
  CaseFile c = suborbital();
  c.sim.rtol = 1e-13;
  c.sim.atol_position_m = 1e-8;
  c.sim.atol_velocity_mps = 1e-11;
  c.sim.atol_mass_kg = 1e-10;
  const Mission& m = c.mission;
  const SimulationResult r = simulate(m, c.sim);
  ASSERT_EQ(r.outcome, FlightOutcome::kSuborbital) << r.termination;
  EXPECT_FALSE(r.reached_orbit());
  EXPECT_STREQ(to_string(r.outcome), "suborbital");
  ASSERT_TRUE(r.injection && r.orbit);
  EXPECT_LT(r.orbit->e, 1.0);
  EXPECT_LT(r.orbit->perigee_radius_m(), m.earth.radius_m);
  const FlightPoint* hit = r.impact();
  ASSERT_NE(hit, nullptr);
  EXPECT_GT(hit->t_s, r.injection->t_s);
  EXPECT_NEAR(hit->altitude_m, -0.01, 1e-6);  // the impact root, 1 cm below the sphere
  EXPECT_EQ(&r.last_state(), &r.bodies[0].samples.back());
  EXPECT_EQ(r.last_state().t_s, hit->t_s);
  EXPECT_EQ(hit->mass_kg, r.injection->mass_kg);  // nothing burns on the way down
  EXPECT_EQ(count(r, EventKind::kImpact, 0), 1);
  EXPECT_NE(r.termination.find("payload hit the ground"), std::string::npos) << r.termination;

  const auto f = [&](double, const Vec7<double>& x) {
    return flight_rate(m, x, Vec3<double>::Zero(), 0.0, 0.0);
  };
  const double r_hit = m.earth.radius_m - 0.01;
  const double h = 0.01;
  double t = r.injection->t_s;
  Vec7<double> x = r.injection->x_eci;
  Vec7<double> next = rk4_step(f, t, x, h);
  while (next.head<3>().norm() > r_hit) {
    x = next;
    t += h;
    next = rk4_step(f, t, x, h);
    ASSERT_LT(t, r.injection->t_s + c.sim.max_coast_s);
  }
  double lo = 0.0, hi = h;  // the crossing lies within one step from (t, x)
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (rk4_step(f, t, x, mid).head<3>().norm() > r_hit ? lo : hi) = mid;
  }
  const FlightPoint rk = describe_state(m, t + hi, rk4_step(f, t, x, hi));
  // Measured (RK4 at h = 0.02 / 0.01 / 0.005 s): 2.8e-8 / 5.0e-9 / -1.7e-9 s apart in
  // time, 3.6e-10 / 5.7e-11 / 1.1e-11 deg in latitude, 7.0e-10 / 1.1e-10 / 2.0e-11 deg
  // in longitude, 8.1e-8 / 1.3e-8 / 2.3e-9 km downrange: RK4's own error, shrinking
  // with h. Bounds: 10 x the h = 0.01 s difference. (At the case's rtol 1e-9 CVODE's
  // fall is 7.2e-6 s, 5.8e-7 deg and 6.6 cm from RK4's.)
  EXPECT_NEAR(hit->t_s, rk.t_s, 5e-8);
  EXPECT_NEAR(hit->latitude_deg, rk.latitude_deg, 6e-10);
  EXPECT_NEAR(hit->longitude_deg, rk.longitude_deg, 1.2e-9);
  EXPECT_NEAR(hit->downrange_km, rk.downrange_km, 1.3e-7);
}

// A pitch-over far too steep: the vehicle comes down while stage 1 still burns. It
// hits the ground before any burnout: no injection, no orbit, an impact.
TEST(FlightOutcome, VehicleThatHitsTheGroundDuringTheAscentIsSuborbital) {
  CaseFile c = load_default_case();
  c.mission.pitch.kick_angle_deg = 60.0;
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_EQ(r.outcome, FlightOutcome::kSuborbital) << r.termination;
  EXPECT_FALSE(r.injection.has_value());
  EXPECT_FALSE(r.orbit.has_value());
  const FlightPoint* hit = r.impact();
  ASSERT_NE(hit, nullptr);
  EXPECT_LT(hit->t_s, c.mission.vehicle.stages[0].burn_time_s);
  EXPECT_NEAR(hit->altitude_m, -0.01, 1e-6);
  // Still burning: the mass is the lift-off mass less the propellant burnt so far.
  const Stage& s1 = c.mission.vehicle.stages[0];
  EXPECT_NEAR(hit->mass_kg, c.mission.vehicle.liftoff_mass_kg() - s1.mdot_kgps() * hit->t_s, 1e-6);
  EXPECT_NE(r.termination.find("during the burn of stage 1"), std::string::npos) << r.termination;
}

// A last stage of exhaust velocity 4500 m/s instead of 2160 m/s and no payload
// (tests/data/cases/escape_light_payload.toml): the vehicle leaves the Earth. The
// eccentricity (from the eccentricity vector) agrees with e^2 = 1 + 2 E h^2 / mu^2
// from the energy and the angular momentum.
TEST(FlightOutcome, EscapeIsAHyperbolaAtTheLastBurnout) {
  CaseFile c = test_case("escape_light_payload.toml");
  const Mission& m = c.mission;
  c.sim.propagate_stages = false;
  const SimulationResult r = simulate(m, c.sim);
  ASSERT_EQ(r.outcome, FlightOutcome::kEscape) << r.termination;
  ASSERT_TRUE(r.injection && r.orbit);
  EXPECT_GT(r.orbit->e, 1.0);
  EXPECT_LT(r.orbit->a_m, 0.0);
  const Vec3<double> rv = r.injection->x_eci.head<3>(), vv = r.injection->x_eci.segment<3>(3);
  const double mu = m.earth.mu_m3ps2;
  const double energy = 0.5 * vv.squaredNorm() - mu / rv.norm();
  EXPECT_GT(energy, 0.0);
  const double hn = rv.cross(vv).norm();
  EXPECT_NEAR(r.orbit->e, std::sqrt(1.0 + 2.0 * energy * hn * hn / (mu * mu)), 1e-12 * r.orbit->e);
  EXPECT_EQ(r.impact(), nullptr);
  EXPECT_EQ(r.last_state().t_s, r.injection->t_s);  // not followed beyond the burnout
}

// The step limit stops the vehicle in its first segment (the vertical rise): the
// result ends there, with a step_limit event and the state it had reached.
TEST(FlightOutcome, StepLimitEndsTheFlightWithItsLastState) {
  CaseFile c = load_default_case();
  c.sim.max_steps = 10;  // every segment of the paper flight needs more
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_EQ(r.outcome, FlightOutcome::kMaxSteps) << r.termination;
  EXPECT_FALSE(r.injection.has_value());
  EXPECT_EQ(r.impact(), nullptr);
  const FlightEvent* stop = r.find(EventKind::kStepLimit, 0);
  ASSERT_NE(stop, nullptr);
  EXPECT_EQ(r.last_state().t_s, stop->at.t_s);
  EXPECT_GT(stop->at.t_s, 0.0);
  EXPECT_LT(stop->at.t_s, c.mission.pitch.rise_duration_s);
  EXPECT_GT(stop->at.altitude_m, 0.0);
  const Stage& s1 = c.mission.vehicle.stages[0];
  EXPECT_NEAR(stop->at.mass_kg, c.mission.vehicle.liftoff_mass_kg() - s1.mdot_kgps() * stop->at.t_s, 1e-6);
  EXPECT_NE(r.termination.find("simulation.max_steps"), std::string::npos) << r.termination;
}

// A fall cut short by simulation.max_coast_s: the vehicle is still in the air,
// max_coast_s after the last burnout.
TEST(FlightOutcome, FallLongerThanTheCoastLimitEndsAtTheLimit) {
  CaseFile c = suborbital();
  c.sim.max_coast_s = 30.0;
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_EQ(r.outcome, FlightOutcome::kMaxCoast) << r.termination;
  ASSERT_TRUE(r.injection.has_value());
  EXPECT_EQ(r.impact(), nullptr);
  const FlightEvent* end = r.find(EventKind::kEndOfCoast, 0);
  ASSERT_NE(end, nullptr);
  EXPECT_NEAR(end->at.t_s, r.injection->t_s + 30.0, 1e-9);
  EXPECT_GT(end->at.altitude_m, 0.0);
  EXPECT_EQ(r.last_state().t_s, end->at.t_s);
}

}  // namespace
