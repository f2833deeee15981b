// Physical constants pinned by value to the documents they come from. Each expected
// value below is typed from the source named beside it, not from the header under
// test, so a constant edited by mistake (J2 a few per cent off, a rounded mu, a
// changed lapse rate) fails here even when every consistency test still passes.
// Tolerances: exact where the source prints the digits the header holds, 1e-12
// relative where the header derives a value (R*/M0).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

#include "ascendo/core/constants.hpp"
#include "ascendo/environment/ardc1959.hpp"
#include "ascendo/environment/atmosphere_state.hpp"
#include "ascendo/environment/geopotential.hpp"
#include "ascendo/environment/us1976.hpp"
#include "ascendo/io/case_file.hpp"

namespace {

using ascendo::EarthModel;

// Murcia-Piñeros & Portilla (2013), Sect. 2.2 "La fuerza gravitacional":
// "R_e = 1 R.T. = 6378.14 km", and "J_2 = 0.00108263" below its Eq. (5).
constexpr double kPaperRe_m = 6378.14e3;
constexpr double kPaperJ2 = 0.00108263;
// IERS Conventions (2010), IERS Technical Note 36, Table 1.1: GM_E = 3.986004418e14
// m^3 s^-2 (TT-compatible); WGS 84 (NIMA TR8350.2, 3rd ed.) Table 3.1 gives the same.
constexpr double kIersGM_m3ps2 = 3.986004418e14;
// WGS 84 (NIMA TR8350.2) Table 3.1 and IERS Conventions (2010) Table 1.2: nominal
// mean angular velocity of the Earth 7.292115e-5 rad/s.
constexpr double kWgs84Omega_radps = 7.292115e-5;
// 3rd CGPM (1901), standard acceleration of gravity: 980.665 cm/s^2.
constexpr double kCgpmG0_mps2 = 9.80665;

void expect_paper_earth(const EarthModel& e, const char* what) {
  EXPECT_EQ(e.radius_m, kPaperRe_m) << what;
  EXPECT_EQ(e.j2, kPaperJ2) << what;
  EXPECT_EQ(e.mu_m3ps2, kIersGM_m3ps2) << what;
  EXPECT_EQ(e.omega_radps, kWgs84Omega_radps) << what;
}

TEST(Constants, EarthModelHoldsThePublishedValues) {
  expect_paper_earth(EarthModel::paper(), "EarthModel::paper()");
  EXPECT_TRUE(EarthModel::paper().is_valid());
  const EarthModel pm = EarthModel::point_mass_non_rotating();
  EXPECT_EQ(pm.radius_m, kPaperRe_m);
  EXPECT_EQ(pm.mu_m3ps2, kIersGM_m3ps2);
  EXPECT_EQ(pm.j2, 0.0);
  EXPECT_EQ(pm.omega_radps, 0.0);
}

TEST(Constants, EarthModelHasNoDefaultEarth) {
  // A default-constructed Earth is no Earth: every field unset, refused by name.
  const EarthModel none{};
  EXPECT_FALSE(none.is_valid());
  EXPECT_TRUE(std::isnan(none.radius_m) && std::isnan(none.mu_m3ps2) && std::isnan(none.j2) &&
              std::isnan(none.omega_radps));
  const char* fields[] = {"radius_m", "mu_m3ps2", "j2", "omega_radps"};
  for (int unset = 0; unset < 4; ++unset) {
    EarthModel e = EarthModel::paper();
    double* field[] = {&e.radius_m, &e.mu_m3ps2, &e.j2, &e.omega_radps};
    *field[unset] = EarthModel::kUnset;
    EXPECT_FALSE(e.is_valid()) << fields[unset];
    try {
      e.validate("my.toml");
      ADD_FAILURE() << fields[unset] << " unset was accepted";
    } catch (const ascendo::InputError& err) {
      EXPECT_EQ(err.file(), "my.toml");
      EXPECT_EQ(err.key(), std::string("earth.") + fields[unset]);
      EXPECT_NE(err.problem().find("is not set"), std::string::npos) << err.problem();
    }
  }
  // Out of range: the value is named, not "not set".
  EarthModel e = EarthModel::paper();
  e.j2 = 0.5;
  try {
    e.validate("my.toml", "mission.earth");
    ADD_FAILURE() << "j2 = 0.5 was accepted";
  } catch (const ascendo::InputError& err) {
    EXPECT_EQ(err.key(), "mission.earth.j2");
    EXPECT_NE(err.problem().find("got 0.5"), std::string::npos) << err.problem();
  }
  EXPECT_NO_THROW(EarthModel::paper().validate("my.toml"));
  EXPECT_NO_THROW(EarthModel::point_mass_non_rotating().validate("my.toml"));
}

TEST(Constants, J2OffByThreePercentIsNotThePaperValue) {
  // The pin above is exact; this states what it guards: a J2 3 % off (or off in the
  // sixth figure) is a different Earth.
  const double j2 = EarthModel::paper().j2;
  EXPECT_GT(std::fabs(1.03 * kPaperJ2 - j2), 1e-5);
  EXPECT_NEAR(j2 / kPaperJ2, 1.0, 1e-15);
}

TEST(Constants, CaseFilesFlyThePublishedEarth) {
  // The embedded default case and the boosters case carry an [earth] table of their
  // own; both must hold the same published values, not a copy that drifted.
  expect_paper_earth(ascendo::load_default_case().mission.earth, "default case");
  expect_paper_earth(
      ascendo::load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/boosters_andoya.toml")
          .mission.earth,
      "boosters_andoya.toml");
}

TEST(Constants, DefaultCaseHoldsThePapersVehicleAndSite) {
  // Murcia-Piñeros & Portilla (2013): launch site 12°3'20" N, 72°9'35" W (Sect. 5),
  // Table 1 masses (stage III structure 117.87 kg instead of the printed 117.85, see
  // docs/reproduction.md item 2), payload 200 kg, ve = 2160 m/s, Table 2 thrusts.
  const ascendo::Mission m = ascendo::load_default_case().mission;
  EXPECT_NEAR(m.site.latitude_deg, 12.0 + 3.0 / 60.0 + 20.0 / 3600.0, 1e-13);
  EXPECT_NEAR(m.site.longitude_deg, -(72.0 + 9.0 / 60.0 + 35.0 / 3600.0), 1e-13);
  EXPECT_EQ(m.azimuth_deg, 45.0);
  EXPECT_EQ(m.vehicle.payload_kg, 200.0);
  const double propellant[] = {50416.36, 7313.36, 1060.87};
  const double structure[] = {5601.81, 812.60, 117.87};
  const double thrust[] = {834761.0, 83831.0, 15271.0};
  ASSERT_EQ(m.vehicle.stages.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const ascendo::Stage& st = m.vehicle.stages[k];
    EXPECT_EQ(st.propellant_kg, propellant[k]) << "stage " << k + 1;
    EXPECT_EQ(st.structure_kg, structure[k]) << "stage " << k + 1;
    EXPECT_EQ(st.exhaust_velocity_mps, 2160.0) << "stage " << k + 1;
    // The burn times are ve m_prop / T rounded to the microsecond: thrust to 0.01 N.
    EXPECT_NEAR(st.thrust_N(), thrust[k], 0.01) << "stage " << k + 1;
  }
}

TEST(Constants, StandardGravityAndAngles) {
  EXPECT_EQ(ascendo::kG0_mps2, kCgpmG0_mps2);
  EXPECT_EQ(ascendo::kPi, M_PI);
  EXPECT_NEAR(ascendo::kDegPerRad * ascendo::kRadPerDeg, 1.0, 1e-15);
  EXPECT_NEAR(ascendo::kDegPerRad, 57.29577951308232, 1e-13);
}

// The paper's Gaussian-style constant k = sqrt(G Me) = 107.10085 RT^1.5/day (Sect. 5,
// Table 4) is 0.023 % above the IERS GM (docs/reproduction.md, "The 2 km in a");
// this is the arithmetic behind that statement, with the two constants above.
TEST(Constants, PaperGaussianConstantAgainstIersGM) {
  const double k = 107.10085;
  const double mu_paper = k * k * std::pow(kPaperRe_m, 3) / (86400.0 * 86400.0);
  EXPECT_NEAR(mu_paper, 3.98695e14, 0.00001e14);
  EXPECT_NEAR(mu_paper / kIersGM_m3ps2 - 1.0, 2.37e-4, 0.005e-4);
}

// ---- Atmospheres ---------------------------------------------------------------

struct PublishedLayer {
  double base_km;      // geopotential km'
  double lapse_Kpkm;   // K per km'
  double base_T_K;     // molecular-scale temperature at the base
};

template <std::size_t N>
void expect_layers(const ascendo::detail::LinearLayer (&layers)[N], const PublishedLayer (&pub)[N],
                   const char* model) {
  for (std::size_t i = 0; i < N; ++i) {
    EXPECT_EQ(layers[i].base_geopotential_m, pub[i].base_km * 1e3) << model << " layer " << i;
    EXPECT_NEAR(layers[i].gradient_Kpm, pub[i].lapse_Kpkm * 1e-3, 1e-15) << model << " layer " << i;
    EXPECT_EQ(layers[i].base_temperature_K, pub[i].base_T_K) << model << " layer " << i;
  }
}

// ARDC Model Atmosphere 1959, Minzner, Champion & Pond, AFCRC-TR-59-267, the defining
// layers of molecular-scale temperature (their Table I of defining constants):
// T0 = 288.16 K, P0 = 1013.25 mb, M0 = 28.966, R* = 8.31436 J/(mol K), r0 = 6356.766 km.
constexpr PublishedLayer kArdcPublished[] = {
    {0.0, -6.5, 288.16},  {11.0, 0.0, 216.66}, {25.0, 3.0, 216.66}, {47.0, 0.0, 282.66},
    {53.0, -4.5, 282.66}, {79.0, 0.0, 165.66}, {90.0, 4.0, 165.66},
};

// U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, NASA-TM-X-74335), Table 4: the
// defined reference levels H_b, gradients L_M,b and temperatures T_M,b of the linearly
// segmented profile below 86 km. (The base pressures follow from these and Table 2;
// test_atmosphere.cpp recomputes them and meets Table I at the bases.)
constexpr PublishedLayer kUs76Published[] = {
    {0.0, -6.5, 288.15},  {11.0, 0.0, 216.65},  {20.0, 1.0, 216.65}, {32.0, 2.8, 228.65},
    {47.0, 0.0, 270.65},  {51.0, -2.8, 270.65}, {71.0, -2.0, 214.65},
};

/// Sea-level T_M and P, M0 and R* of a model, and the pressure of its first layer base.
template <class Model, std::size_t N>
void expect_adopted(const ascendo::detail::LinearLayer (&layers)[N], double t0, double m0,
                    double r_star) {
  EXPECT_EQ(Model::kSeaLevelTemperature_K, t0) << Model::name();
  EXPECT_EQ(Model::kSeaLevelPressure_Pa, 101325.0) << Model::name();
  EXPECT_EQ(Model::kMolecularWeight_kgpkmol, m0) << Model::name();
  EXPECT_EQ(Model::kUniversalGasConstant_JpkmolK, r_star) << Model::name();
  EXPECT_EQ(layers[0].base_pressure_Pa, 101325.0) << Model::name();
}

TEST(Constants, Ardc1959DefiningConstants) {
  using ascendo::Ardc1959;
  expect_layers(ascendo::detail::kArdc1959Layers, kArdcPublished, "ARDC 1959");
  expect_adopted<Ardc1959>(ascendo::detail::kArdc1959Layers, 288.16, 28.966, 8314.36);
  EXPECT_EQ(Ardc1959::kLayerTopGeopotential_m, 105000.0);
  // R = 287.04 J/(kg K) is R*/M0 = 287.0386 rounded to five figures (the value that
  // reproduces the published tables, docs/model-atmosphere.md): within 5 ppm of it.
  EXPECT_EQ(Ardc1959::kGasConstant_JpkgK, 287.04);
  EXPECT_NEAR(Ardc1959::kGasConstant_JpkgK / (8314.36 / 28.966) - 1.0, 4.9e-6, 0.1e-6);
}

TEST(Constants, Us1976DefiningConstants) {
  using ascendo::UsStandard1976;
  expect_layers(ascendo::detail::kUs1976Layers, kUs76Published, "US 1976");
  // Table 2 of the standard (adopted constants): T0, P0, M0, R*.
  expect_adopted<UsStandard1976>(ascendo::detail::kUs1976Layers, 288.15, 28.9644, 8314.32);
  EXPECT_NEAR(UsStandard1976::kGasConstant_JpkgK / (8314.32 / 28.9644), 1.0, 1e-12);
  EXPECT_EQ(UsStandard1976::kUpperBaseAltitude_m, 86000.0);
  // Table 8: M/M0 at 80 and 86 km.
  EXPECT_EQ(ascendo::detail::kUs1976MolecularWeightRatio[0], 1.0);
  EXPECT_EQ(ascendo::detail::kUs1976MolecularWeightRatio[12], 0.999579);
}

TEST(Constants, SharedAtmosphereConstants) {
  // r0 = 6356.766 km: the geopotential radius of US 1962/1976 (Table 2) and ARDC 1959.
  EXPECT_EQ(ascendo::kGeopotentialRadius_m, 6356766.0);
  // gamma = 1.4 (US 1976 Table 2, ratio of specific heats of air).
  EXPECT_EQ(ascendo::kAirHeatCapacityRatio, 1.4);
}

}  // namespace
