// The simulator built with ASCENDO_FIXED_NVECTOR=0, as for a SUNDIALS release the
// fixed-size N_Vector was not checked against: CVODE Adams then integrates on
// SUNDIALS' own serial vector. The paper case must fly as recorded in
// tests/golden/simulate_paper.json (made with the fixed-size vector, whose kernels
// round as the serial vector's do): injection state to 1e-12 relative, the same
// number of steps and right-hand-side evaluations.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/simulator.hpp"
#include "sim/ode_integrator.hpp"

namespace {

using namespace ascendo;

nlohmann::json golden() {
  std::ifstream in(std::string(ASCENDO_SOURCE_DIR) + "/tests/golden/simulate_paper.json");
  return nlohmann::json::parse(in);
}

TEST(SerialFallback, ThisBuildIntegratesOnTheSerialVector) {
  EXPECT_FALSE(detail::fixed_vector7_compiled());
}

TEST(SerialFallback, PaperCaseFliesAsRecorded) {
  const CaseFile c = load_default_case();
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_TRUE(r.reached_orbit()) << r.termination;
  ASSERT_TRUE(r.injection.has_value());
  const nlohmann::json g = golden();
  const FlightPoint& p = *r.injection;
  const std::pair<const char*, double> got[] = {
      {"injection.r_km", p.r_m / 1e3},
      {"injection.altitude_km", p.altitude_m / 1e3},
      {"injection.inertial_speed_mps", p.inertial_speed_mps},
      {"injection.inertial_flight_angle_deg", p.inertial_flight_angle_deg},
      {"injection.speed_mps", p.speed_mps},
      {"injection.flight_angle_deg", p.flight_angle_deg},
      {"injection.latitude_deg", p.latitude_deg},
      {"injection.longitude_deg", p.longitude_deg},
      {"injection.mass_kg", p.mass_kg},
      {"injection.t_s", p.t_s},
  };
  for (const auto& [key, value] : got) {
    ASSERT_TRUE(g.contains(key)) << key;
    const double want = g.at(key).get<double>();
    EXPECT_NEAR(value, want, 1e-12 * std::abs(want)) << key;
  }
  EXPECT_EQ(r.stats.steps, g.at("integrator.steps").get<long>());
  EXPECT_EQ(r.stats.rhs_evaluations, g.at("integrator.rhs_evaluations").get<long>());
}

}  // namespace
