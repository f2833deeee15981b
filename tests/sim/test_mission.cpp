// A Mission has no built-in ascent: its Earth, site, azimuth and atmosphere are required. The
// simulator names the first one left unset (include/ascendo/sim/mission.hpp), and a
// mission assembled in code from EarthModel::paper() and the paper's published
// site and azimuth flies exactly as the embedded paper case does.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/mission.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

using namespace ascendo;

// The InputError simulate() throws for `m`, as "key: problem" ("" when it flies).
std::string refusal(const Mission& m, const SimOptions& o) {
  try {
    simulate(m, o);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), m.source);
    return e.key() + ": " + e.problem();
  }
  return "";
}

TEST(Mission, DefaultConstructedHasNoEarthSiteAzimuthOrAtmosphere) {
  const Mission m;
  EXPECT_FALSE(m.earth.is_valid());
  EXPECT_TRUE(std::isnan(m.site.latitude_deg));
  EXPECT_TRUE(std::isnan(m.site.longitude_deg));
  EXPECT_TRUE(std::isnan(m.azimuth_deg));
  EXPECT_FALSE(m.atmosphere.has_value());
  EXPECT_TRUE(m.vehicle.stages.empty());
}

TEST(Mission, SimulatorNamesEachUnsetField) {
  const CaseFile paper = load_default_case();
  struct Case {
    const char* key;
    void (*unset)(Mission&);
  } const cases[] = {
      {"earth.radius_m", [](Mission& m) { m.earth = EarthModel{}; }},
      {"earth.mu_m3ps2", [](Mission& m) { m.earth.mu_m3ps2 = EarthModel::kUnset; }},
      {"earth.j2", [](Mission& m) { m.earth.j2 = EarthModel::kUnset; }},
      {"earth.omega_radps", [](Mission& m) { m.earth.omega_radps = EarthModel::kUnset; }},
      {"site.latitude_deg", [](Mission& m) { m.site = LaunchSite{}; }},
      {"site.longitude_deg", [](Mission& m) { m.site.longitude_deg = EarthModel::kUnset; }},
      {"flight.azimuth_deg", [](Mission& m) { m.azimuth_deg = EarthModel::kUnset; }},
      {"models.atmosphere", [](Mission& m) { m.atmosphere.reset(); }},
  };
  for (const Case& c : cases) {
    Mission m = paper.mission;
    c.unset(m);
    const std::string why = refusal(m, paper.sim);
    EXPECT_EQ(why.substr(0, why.find(':')), c.key) << why;
    EXPECT_NE(why.find("is not set"), std::string::npos) << why;
  }
  // A Mission{} with only a vehicle is refused at its Earth, not flown as the paper's.
  Mission bare;
  bare.vehicle = paper.mission.vehicle;
  EXPECT_EQ(refusal(bare, paper.sim).substr(0, 15), "earth.radius_m:");
  // An Earth out of range is reported with its value.
  Mission m = paper.mission;
  m.earth.radius_m = -1.0;
  EXPECT_EQ(refusal(m, paper.sim), "earth.radius_m: must be positive and finite, m, got -1");
}

TEST(Mission, AssembledInCodeFliesAsThePaperCase) {
  // Murcia-Piñeros & Portilla (2013), Sect. 5: La Guajira, 12°3'20" N, 72°9'35" W,
  // azimuth 45°. The rest (vehicle, atmosphere, pitch program) is the case's.
  const CaseFile paper = load_default_case();
  Mission m;
  m.source = "assembled in code";
  m.earth = EarthModel::paper();
  m.site.latitude_deg = dms_to_deg(12, 3, 20);
  m.site.longitude_deg = -dms_to_deg(72, 9, 35);
  m.azimuth_deg = 45.0;
  m.vehicle = paper.mission.vehicle;
  m.atmosphere = paper.mission.atmosphere;
  m.pitch = paper.mission.pitch;
  m.staging = paper.mission.staging;
  SimOptions o = paper.sim;
  o.propagate_stages = false;
  const SimulationResult a = simulate(m, o);
  const SimulationResult b = simulate(paper.mission, o);
  ASSERT_TRUE(a.injection && b.injection);
  // The case file's decimal degrees and dms_to_deg differ in the last bit at most
  // (1e-13 deg here); that moves the integrator's adaptive steps, not the physics: the
  // injection agrees far inside the integrator's own error, rtol 1e-9 x 6650 km = 7 mm.
  EXPECT_NEAR(m.site.latitude_deg, paper.mission.site.latitude_deg, 1e-13);
  EXPECT_NEAR(m.site.longitude_deg, paper.mission.site.longitude_deg, 1e-13);
  EXPECT_LT((a.injection->x_eci - b.injection->x_eci).head<3>().norm(), 1e-3);
  EXPECT_NEAR(a.injection->r_m, 6649.7e3, 1.0);  // the calibrated Table 3 radius
}

}  // namespace
