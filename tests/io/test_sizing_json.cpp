// The `ascendo size --json` document (include/ascendo/io/sizing_json.hpp) for the
// paper's Section 4 stack: its masses reproduce the requested Delta-V through
// Tsiolkovsky's equation, its motors the T/W they were sized for, and its Lagrange
// multiplier the finite-difference slope d ln(m0) / d(Delta-V).
#include "ascendo/io/sizing_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ascendo/core/error.hpp"

namespace {

using nlohmann::json;
using namespace ascendo;

StagingRequest paper_request(double delta_v_mps) {
  StagingRequest req;
  req.delta_v_mps = delta_v_mps;  // paper, Section 4
  req.payload_kg = 200.0;
  req.stages = {{2160.0, 0.1}, {2160.0, 0.1}, {2160.0, 0.1}};
  return req;
}

const std::vector<double> kTw{1.3, 0.9, 1.1};
constexpr double kG0 = 9.80665;

TEST(SizingJson, MassesAndMotorsAreConsistentWithTheRocketEquation) {
  const StagingResult r = size_stages(paper_request(9700.0));
  const PropulsionSizing p = size_propulsion(r.vehicle(), kTw, kG0);
  const json j = sizing_json(r, p, 2.5);
  EXPECT_EQ(j["diameter_m"].get<double>(), 2.5);
  EXPECT_EQ(j["g0_mps2"].get<double>(), kG0);
  EXPECT_EQ(j["payload_kg"].get<double>(), 200.0);
  EXPECT_EQ(j["requested_delta_v_mps"].get<double>(), 9700.0);
  const json& st = j["stages"];
  ASSERT_EQ(st.size(), 3u);
  // From the top: each stage's ignition mass is its own mass plus all above it.
  double above = j["payload_kg"].get<double>();
  double dv_sum = 0.0;
  for (std::size_t k = st.size(); k-- > 0;) {
    const json& s = st[k];
    EXPECT_EQ(s["name"].get<std::string>(), std::to_string(k + 1));
    const double prop = s["propellant_kg"].get<double>(), structure = s["structure_kg"].get<double>();
    const double total = s["total_kg"].get<double>(), ve = s["exhaust_velocity_mps"].get<double>();
    EXPECT_NEAR(total, above + prop + structure, 1e-9 * total);
    EXPECT_NEAR(s["structural_ratio"].get<double>(), structure / (structure + prop), 1e-12);
    EXPECT_NEAR(s["payload_ratio"].get<double>(), above / total, 1e-12);
    const double dv = ve * std::log(total / (total - prop));
    EXPECT_NEAR(s["delta_v_mps"].get<double>(), dv, 1e-9 * dv);
    dv_sum += dv;
    // T = (T/W) g0 m0, mdot = T / ve, burn = propellant / mdot.
    const double thrust = s["thrust_to_weight"].get<double>() * kG0 * total;
    EXPECT_EQ(s["thrust_to_weight"].get<double>(), kTw[k]);
    EXPECT_NEAR(s["thrust_n"].get<double>(), thrust, 1e-12 * thrust);
    EXPECT_NEAR(s["mdot_kgps"].get<double>(), thrust / ve, 1e-12 * thrust / ve);
    EXPECT_NEAR(s["burn_time_s"].get<double>(), prop * ve / thrust, 1e-9);
    above = total;
  }
  EXPECT_NEAR(dv_sum, 9700.0, 1e-6);
  EXPECT_NEAR(j["delta_v_mps"].get<double>(), 9700.0, 1e-6);
  EXPECT_EQ(j["liftoff_mass_kg"].get<double>(), st[0]["total_kg"].get<double>());
  // Equal stages share the Delta-V equally at the optimum.
  for (const json& s : st) EXPECT_NEAR(s["delta_v_mps"].get<double>(), 9700.0 / 3, 1e-6);
}

TEST(SizingJson, LagrangeMultiplierIsTheSlopeOfTheLogLiftoffMass) {
  const StagingResult r = size_stages(paper_request(9700.0));
  const PropulsionSizing p = size_propulsion(r.vehicle(), kTw, kG0);
  const double mu = sizing_json(r, p, 2.0)["lagrange_multiplier_spm"].get<double>();
  const double h = 1.0;  // m/s; the central difference errs by O(h^2)
  const double up = size_stages(paper_request(9700.0 + h)).liftoff_mass_kg;
  const double down = size_stages(paper_request(9700.0 - h)).liftoff_mass_kg;
  const double slope = (std::log(up) - std::log(down)) / (2 * h);
  EXPECT_NEAR(mu, slope, 1e-6 * slope);
}

TEST(SizingJson, RefusesMotorsForAnotherStack) {
  const StagingResult r = size_stages(paper_request(9700.0));
  PropulsionSizing p = size_propulsion(r.vehicle(), kTw, kG0);
  p.stages.pop_back();
  EXPECT_THROW(sizing_json(r, p, 2.0), InputError);
}

}  // namespace
