// Winds in the simulator (Mission::wind, sim/simulator.hpp): a calm profile flies
// exactly as still air; a cross wind moves a falling stage's impact by the drift a
// first-order perturbation of its nominal fall predicts; over the whole flight a
// constant wind moves the stage-1 impact downwind; and the max-q event found with a
// wind is a maximum of q along the trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

using namespace ascendo;

WindProfile constant_wind(double heading_deg, double speed_mps) {
  WindProfile w;
  w.source = "test wind";
  w.altitude_m = {0.0};
  w.east_mps = {speed_mps * std::sin(deg_to_rad(heading_deg))};
  w.north_mps = {speed_mps * std::cos(deg_to_rad(heading_deg))};
  return w;
}

// East and north displacement (m) of b from a on the mission's sphere.
void east_north_m(const Mission& m, const FlightPoint& a, const FlightPoint& b, double& e, double& n) {
  const double R = m.earth.radius_m;
  n = R * deg_to_rad(b.latitude_deg - a.latitude_deg);
  e = R * std::cos(deg_to_rad(0.5 * (a.latitude_deg + b.latitude_deg))) * deg_to_rad(b.longitude_deg - a.longitude_deg);
}

const FlightPoint& impact_of(const SimulationResult& r, int body) {
  const FlightEvent* e = r.find(EventKind::kImpact, body);
  EXPECT_NE(e, nullptr);
  return e->at;
}

TEST(Winds, CalmProfileFliesExactlyAsStillAir) {
  const CaseFile c = load_default_case();
  Mission calm = c.mission;
  calm.wind = constant_wind(30.0, 25.0);
  calm.wind->scale = 0.0;
  const SimulationResult a = simulate(c.mission, c.sim), b = simulate(calm, c.sim);
  ASSERT_TRUE(a.injection && b.injection);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(a.injection->x_eci(i), b.injection->x_eci(i));
  EXPECT_EQ(impact_of(a, a.stage_body(1)).latitude_deg, impact_of(b, b.stage_body(1)).latitude_deg);
  EXPECT_EQ(a.events.size(), b.events.size());
}

// The spent first stage of the paper's rocket, from its separation state, falls with
// and without a constant wind W across its path. To first order in W the wind does
// not change the fall in its vertical plane; across it, the drag acceleration
// −(D/m) v̂_air gives the lateral ground speed u the equation
//     du/dt = −κ(t) (u − W),   κ = D / (m |v_rel|) = q Cd(M) A / (m |v_rel|),
// (the part of the air velocity across v is u − W; |v_air| changes only at second
// order), with u = 0 at separation. κ(t) is read from the calm fall's samples; the
// lateral drift at impact is ∫ u dt. Left out: Coriolis on u (2Ωu over the ~100 s in
// which u is large moves the point by under 1 %), the heading change of the path
// (cos of a few degrees), the sphere's curvature over a ~2 km offset: 2 % covers them.
TEST(Winds, CrossWindDriftOfAFallingStageMatchesFirstOrderEstimate) {
  const CaseFile c = load_default_case();
  SimOptions o = c.sim;
  o.output_step_s = 0.05;
  const SimulationResult nominal = simulate(c.mission, o);
  const int sb = nominal.stage_body(1);
  ASSERT_GT(sb, 0);
  const FlightPoint& sep = nominal.bodies[static_cast<std::size_t>(sb)].samples.front();
  const SimulationResult calm = simulate_coast(c.mission, o, sep.t_s, sep.x_eci);
  const FlightPoint& i0 = impact_of(calm, 0);
  // The calm coast is the simulator's own spent-stage flight.
  EXPECT_NEAR(i0.t_s, impact_of(nominal, sb).t_s, 1e-6);

  const double W = 20.0, heading = wrap_two_pi(deg_to_rad(sep.azimuth_deg - 90.0));  // from the left of the path
  Mission windy = c.mission;
  windy.wind = constant_wind(rad_to_deg(heading), W);
  const SimulationResult blown = simulate_coast(windy, o, sep.t_s, sep.x_eci);
  const FlightPoint& i1 = impact_of(blown, 0);

  double e, n;
  east_north_m(c.mission, i0, i1, e, n);
  const double across = e * std::sin(heading) + n * std::cos(heading);
  const double along = e * std::cos(heading) - n * std::sin(heading);

  // First-order estimate along the calm fall (trapezoidal in κ, exact exponential
  // relaxation over each sample interval).
  const auto& s = calm.bodies.front().samples;
  const AeroModel& aero = c.mission.vehicle.aero;
  auto kappa = [&](const FlightPoint& p) {
    return p.speed_mps > 0.0 ? p.dynamic_pressure_pa * aero.cd(p.mach) * aero.reference_area_m2 / (p.mass_kg * p.speed_mps)
                             : 0.0;
  };
  double u = 0.0, drift = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double dt = s[k].t_s - s[k - 1].t_s;
    if (!(dt > 0.0)) continue;
    const double kap = 0.5 * (kappa(s[k]) + kappa(s[k - 1]));
    const double decay = std::exp(-kap * dt);
    const double u_next = W + (u - W) * decay;
    // ∫ u dt over the interval of the exponential relaxation.
    drift += kap > 1e-12 ? W * dt + (u - W) * (1.0 - decay) / kap : 0.5 * (u + u_next) * dt;
    u = u_next;
  }
  std::printf("cross wind %.0f m/s: impact moved %.1f m across (estimate %.1f m), %.1f m along; fall %.1f s\n", W,
              across, drift, along, i0.t_s - sep.t_s);
  ASSERT_GT(drift, 20.0);
  EXPECT_NEAR(across, drift, 0.02 * drift);
  EXPECT_LT(std::fabs(along), 0.1 * drift);
}

TEST(Winds, ConstantWindMovesTheStageOneImpactDownwind) {
  const CaseFile c = load_default_case();
  const SimulationResult still = simulate(c.mission, c.sim);
  for (double heading : {0.0, 135.0, 270.0}) {
    Mission m = c.mission;
    m.wind = constant_wind(heading, 15.0);
    const SimulationResult r = simulate(m, c.sim);
    double e, n;
    east_north_m(m, impact_of(still, still.stage_body(1)), impact_of(r, r.stage_body(1)), e, n);
    const double downwind = e * std::sin(deg_to_rad(heading)) + n * std::cos(deg_to_rad(heading));
    std::printf("wind towards %.0f deg: stage-1 impact moved %.0f m downwind (%.0f m east, %.0f m north)\n", heading,
                downwind, e, n);
    EXPECT_GT(downwind, 0.0) << heading;
  }
}

TEST(Winds, MaxQEventWithWindIsAMaximumOfQ) {
  const CaseFile c = load_default_case();
  Mission m = c.mission;
  m.wind = WindProfile{};
  m.wind->source = "shear";
  m.wind->altitude_m = {0.0, 6000.0, 12000.0, 20000.0};
  m.wind->east_mps = {-5.0, -30.0, -60.0, -10.0};  // a head wind for the north-east launch
  m.wind->north_mps = {-5.0, -25.0, -50.0, -10.0};
  SimOptions o = c.sim;
  o.output_step_s = 0.1;
  const SimulationResult r = simulate(m, o);
  const FlightEvent* mq = r.max_q();
  ASSERT_NE(mq, nullptr);
  double best = 0.0;
  for (const FlightPoint& p : r.bodies.front().samples) best = std::max(best, p.dynamic_pressure_pa);
  EXPECT_GE(mq->at.dynamic_pressure_pa, best * (1.0 - 1e-6));
  // and the head wind raises max q above still air's
  const SimulationResult still = simulate(c.mission, o);
  EXPECT_GT(mq->at.dynamic_pressure_pa, still.max_q()->at.dynamic_pressure_pa);
}

}  // namespace
