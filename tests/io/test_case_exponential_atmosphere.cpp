// The exponential atmosphere's parameters as case keys ([models] exponential_*): the
// simulator flies the density law rho0 exp(-z/H) and the speed of sound sqrt(gamma R T)
// of the case's own numbers, the keys are refused with any other atmosphere, and
// each has a physical range.
#include "ascendo/io/case_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>

#include "ascendo/core/constants.hpp"
#include "core/input_error_of.hpp"

namespace {

using namespace ascendo;
using ascendo_test::input_error_of;

const std::string kCases = std::string(ASCENDO_SOURCE_DIR) + "/data/cases";

// The paper's case with its [models] line replaced by `models`.
std::string paper_with_models(const std::string& models) {
  std::ifstream in(kCases + "/paper_guajira.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string line = "\natmosphere = \"ardc1959\"";
  const std::size_t at = text.find(line);
  EXPECT_NE(at, std::string::npos);
  const std::size_t end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + models + text.substr(end);
}

CaseFile parse(const std::string& models) {
  return parse_case_text(paper_with_models(models), "exp.toml", kCases);
}

std::string parse_error(const std::string& models) {
  return input_error_of([&] { parse(models); });
}

constexpr double kRho0 = 1.6, kScaleHeight = 6300.0, kTemperature = 240.0;

const char* kModels =
    "atmosphere = \"exponential\"\n"
    "exponential_rho0_kgpm3 = 1.6\n"
    "exponential_scale_height_m = 6300\n"
    "exponential_temperature_K = 240.0";

TEST(CaseExponentialAtmosphere, KeysSetTheModel) {
  const CaseFile c = parse(kModels);
  const auto* e = std::get_if<ExponentialAtmosphere>(&c.mission.atmosphere_model());
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->rho0_kgpm3(), kRho0);
  EXPECT_EQ(e->scale_height_m(), kScaleHeight);
  EXPECT_EQ(e->temperature_K(), kTemperature);
}

TEST(CaseExponentialAtmosphere, AbsentKeysKeepTheDefaults) {
  const CaseFile c = parse("atmosphere = \"exponential\"\nexponential_scale_height_m = 8000");
  const auto& e = std::get<ExponentialAtmosphere>(c.mission.atmosphere_model());
  const ExponentialAtmosphere d;
  EXPECT_EQ(e.rho0_kgpm3(), d.rho0_kgpm3());
  EXPECT_EQ(e.scale_height_m(), 8000.0);
  EXPECT_EQ(e.temperature_K(), d.temperature_K());
}

// Along the flown trajectory the dynamic pressure and Mach number are those of
// rho = rho0 exp(-z/H) and a = sqrt(gamma R T) with the case's numbers: q = rho V^2 / 2
// and M = V / a with V the speed relative to the (co-rotating) air.
TEST(CaseExponentialAtmosphere, SimulationFliesThatDensityLaw) {
  const CaseFile c = parse(kModels);
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_FALSE(r.bodies.empty());
  const double sound = std::sqrt(kAirHeatCapacityRatio * ExponentialAtmosphere::kGasConstant_JpkgK * kTemperature);
  int checked = 0;
  for (const FlightPoint& p : r.bodies[0].samples) {
    if (!(p.altitude_m > 0.0 && p.altitude_m < 150e3 && p.speed_mps > 10.0)) continue;
    const double rho = kRho0 * std::exp(-p.altitude_m / kScaleHeight);
    EXPECT_NEAR(p.dynamic_pressure_pa, 0.5 * rho * p.speed_mps * p.speed_mps,
                1e-11 * p.dynamic_pressure_pa + 1e-300)
        << "t = " << p.t_s << " s, z = " << p.altitude_m << " m";
    EXPECT_NEAR(p.mach, p.speed_mps / sound, 1e-12 * p.mach) << "t = " << p.t_s << " s";
    ++checked;
  }
  EXPECT_GT(checked, 50);
  // And the parameters matter: the default exponential atmosphere gives another max q.
  const CaseFile d = parse("atmosphere = \"exponential\"");
  const SimulationResult rd = simulate(d.mission, d.sim);
  ASSERT_NE(r.max_q(), nullptr);
  ASSERT_NE(rd.max_q(), nullptr);
  EXPECT_GT(std::abs(r.max_q()->at.dynamic_pressure_pa - rd.max_q()->at.dynamic_pressure_pa), 100.0);
}

TEST(CaseExponentialAtmosphere, KeysNeedTheExponentialModel) {
  EXPECT_EQ(parse_error("atmosphere = \"us1976\"\nexponential_scale_height_m = 6300"),
            "exp.toml: models.exponential_scale_height_m: only with atmosphere = \"exponential\" "
            "(this case's atmosphere is \"us1976\")");
  EXPECT_EQ(parse_error("exponential_rho0_kgpm3 = 1.0"),
            "exp.toml: models.exponential_rho0_kgpm3: only with atmosphere = \"exponential\" "
            "(this case's atmosphere is \"ardc1959\")");
  EXPECT_EQ(parse_error("atmosphere_fit = \"../fits/atmosphere_ardc1959.json\"\nexponential_temperature_K = 250"),
            "exp.toml: models.exponential_temperature_K: only with atmosphere = \"exponential\" "
            "(this case's atmosphere is the fit of atmosphere_fit)");
}

TEST(CaseExponentialAtmosphere, KeysHavePhysicalRanges) {
  const std::pair<const char*, const char*> bad[] = {
      {"exponential_rho0_kgpm3 = 0", "models.exponential_rho0_kgpm3: must lie in"},
      {"exponential_rho0_kgpm3 = 2e3", "models.exponential_rho0_kgpm3: must lie in"},
      {"exponential_scale_height_m = 50", "models.exponential_scale_height_m: must lie in"},
      {"exponential_scale_height_m = 1e300", "models.exponential_scale_height_m: must lie in"},
      {"exponential_temperature_K = -10", "models.exponential_temperature_K: must lie in"},
      {"exponential_temperature_K = \"hot\"", "models.exponential_temperature_K: expected a number"},
  };
  for (const auto& [line, message] : bad) {
    const std::string e = parse_error(std::string("atmosphere = \"exponential\"\n") + line);
    EXPECT_NE(e.find(message), std::string::npos) << line << ": " << e;
  }
  // The ends of each range are accepted.
  EXPECT_EQ(parse_error("atmosphere = \"exponential\"\nexponential_rho0_kgpm3 = 1e-6\n"
                        "exponential_scale_height_m = 1e6\nexponential_temperature_K = 1"),
            "");
}

}  // namespace
