// The JSON documents of include/ascendo/io/simulation_json.hpp: unit conversions
// (metres to km, radians to degrees) against hand-made inputs, and the document of
// real flights against quantities recomputed independently from the raw ECI
// injection state (vis-viva, angular momentum) and from the case file's timeline.
#include "ascendo/io/simulation_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "ascendo/core/constants.hpp"
#include "ascendo/io/case_file.hpp"

namespace {

using nlohmann::json;
using namespace ascendo;

const std::string kCases = std::string(ASCENDO_SOURCE_DIR) + "/data/cases";
constexpr double kPi = 3.14159265358979323846;

double rel(double a, double b) { return std::fabs(a - b) / std::fmax(std::fabs(b), 1e-300); }

TEST(FlightPointJson, ConvertsMetresToKilometresAndKeepsTheOtherUnits) {
  FlightPoint p;
  p.t_s = 612.5;
  p.r_m = 6649700.0;
  p.altitude_m = 271560.0;
  p.speed_mps = 7337.25;
  p.inertial_speed_mps = 7789.5;
  p.flight_angle_deg = 89.75;
  p.inertial_flight_angle_deg = 89.5;
  p.latitude_deg = -3.25;
  p.longitude_deg = 101.0;
  p.mass_kg = 1378.75;
  const json j = flight_point_json(p);
  EXPECT_EQ(j.size(), 10u);
  EXPECT_EQ(j["t_s"].get<double>(), 612.5);
  EXPECT_EQ(j["r_km"].get<double>(), 6649.7);
  EXPECT_EQ(j["altitude_km"].get<double>(), 271.56);
  EXPECT_EQ(j["speed_mps"].get<double>(), 7337.25);
  EXPECT_EQ(j["inertial_speed_mps"].get<double>(), 7789.5);
  EXPECT_EQ(j["flight_angle_deg"].get<double>(), 89.75);
  EXPECT_EQ(j["inertial_flight_angle_deg"].get<double>(), 89.5);
  EXPECT_EQ(j["latitude_deg"].get<double>(), -3.25);
  EXPECT_EQ(j["longitude_deg"].get<double>(), 101.0);
  EXPECT_EQ(j["mass_kg"].get<double>(), 1378.75);
}

TEST(FlightPointJson, WritesATimeThatIsNotFiniteAsZero) {
  FlightPoint p;
  p.t_s = std::numeric_limits<double>::infinity();
  EXPECT_EQ(flight_point_json(p)["t_s"].get<double>(), 0.0);
  p.t_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(flight_point_json(p)["t_s"].get<double>(), 0.0);
}

TEST(OrbitalElementsJson, ConvertsRadiansToDegreesAndRadiiToAltitudes) {
  const EarthModel earth = EarthModel::paper();
  OrbitalElements el;
  el.a_m = 7.0e6;
  el.e = 0.01;
  el.i_rad = kPi / 4;
  el.raan_rad = kPi / 2;
  el.arg_perigee_rad = kPi;
  el.true_anomaly_rad = kPi / 6;
  const json j = orbital_elements_json(earth, el);
  EXPECT_EQ(j.size(), 9u);
  EXPECT_EQ(j["a_km"].get<double>(), 7000.0);
  EXPECT_EQ(j["e"].get<double>(), 0.01);
  EXPECT_NEAR(j["inclination_deg"].get<double>(), 45.0, 1e-12);
  EXPECT_NEAR(j["raan_deg"].get<double>(), 90.0, 1e-12);
  EXPECT_NEAR(j["arg_perigee_deg"].get<double>(), 180.0, 1e-12);
  EXPECT_NEAR(j["true_anomaly_deg"].get<double>(), 30.0, 1e-12);
  // 6930 km and 7070 km from the centre, above a 6378.14 km Earth.
  EXPECT_NEAR(j["perigee_alt_km"].get<double>(), 6930.0 - 6378.14, 1e-9);
  EXPECT_NEAR(j["apogee_alt_km"].get<double>(), 7070.0 - 6378.14, 1e-9);
  // Kepler's third law: T = 2 pi sqrt(a^3 / mu), in minutes (about 97 min here).
  const double period_min = 2 * kPi * std::sqrt(7.0e6 * 7.0e6 * 7.0e6 / earth.mu_m3ps2) / 60.0;
  EXPECT_LT(rel(j["period_min"].get<double>(), period_min), 1e-14);
  EXPECT_GT(period_min, 96.0);
  EXPECT_LT(period_min, 98.0);
}

TEST(OrbitalElementsJson, GivesAnUnboundOrbitNoPeriodAndNoApogee) {
  OrbitalElements el;
  el.a_m = -2.0e7;
  el.e = 1.5;
  const json j = orbital_elements_json(EarthModel::paper(), el);
  EXPECT_TRUE(j["period_min"].is_null());
  EXPECT_TRUE(j["apogee_alt_km"].is_null());
  // The perigee of a hyperbola: a (1 - e) = 1e7 m from the centre.
  EXPECT_NEAR(j["perigee_alt_km"].get<double>(), 1.0e4 - 6378.14, 1e-9);
}

// An escape: no orbit in the document, the hyperbola under "escape" with its C3
// from the injection state (v^2 - 2 mu / r, here 11 km/s at 7000 km).
TEST(SimulationJson, EscapeHasNoOrbitAndItsHyperbola) {
  const CaseFile c = load_default_case();
  const double mu = c.mission.earth.mu_m3ps2;
  SimulationResult r;
  r.outcome = FlightOutcome::kEscape;
  FlightPoint p;
  p.x_eci << 7.0e6, 0.0, 0.0, 0.0, 11000.0, 0.0, 100.0;
  p.r_m = 7.0e6;
  r.injection = p;
  r.orbit = elements_from_state(mu, Vec3<double>(7.0e6, 0.0, 0.0), Vec3<double>(0.0, 11000.0, 0.0));
  r.bodies.push_back({"vehicle", 0, {p}});
  const json j = simulation_json(c.mission, r);
  EXPECT_EQ(j["outcome"].get<std::string>(), "escape");
  EXPECT_FALSE(j["reached_orbit"].get<bool>());
  EXPECT_TRUE(j["orbit"].is_null());
  EXPECT_TRUE(j["impact"].is_null());
  const double c3 = 11000.0 * 11000.0 - 2.0 * mu / 7.0e6;
  EXPECT_LT(rel(j["escape"]["c3_km2ps2"].get<double>(), c3 / 1e6), 1e-14);
  EXPECT_LT(rel(j["escape"]["v_infinity_mps"].get<double>(), std::sqrt(c3)), 1e-14);
  EXPECT_LT(rel(j["escape"]["a_km"].get<double>(), -mu / c3 / 1e3), 1e-12);
  EXPECT_GT(j["escape"]["e"].get<double>(), 1.0);
  EXPECT_EQ(j["end"]["r_km"].get<double>(), 7000.0);
}

// The paper's flight: every injection and orbit figure of the document against the
// two-body values recomputed from the injection's ECI position and velocity.
TEST(SimulationJson, PaperFlightAgreesWithTheInjectionState) {
  const CaseFile c = load_default_case();
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_TRUE(r.reached_orbit()) << r.termination;
  ASSERT_TRUE(r.injection.has_value());
  const json j = simulation_json(c.mission, r);

  EXPECT_EQ(j["case"].get<std::string>(), c.mission.name);
  EXPECT_EQ(j["azimuth_deg"].get<double>(), c.mission.azimuth_deg);
  EXPECT_TRUE(j["reached_orbit"].get<bool>());
  EXPECT_EQ(j["outcome"].get<std::string>(), "orbit");
  EXPECT_TRUE(j["impact"].is_null());
  EXPECT_TRUE(j["escape"].is_null());
  EXPECT_EQ(j["end"]["t_s"].get<double>(), r.injection->t_s);
  EXPECT_EQ(j["termination"].get<std::string>(), r.termination);

  const auto& x = r.injection->x_eci;
  const double mu = c.mission.earth.mu_m3ps2;
  const double R = c.mission.earth.radius_m;
  const double rx = x(0), ry = x(1), rz = x(2), vx = x(3), vy = x(4), vz = x(5);
  const double rn = std::sqrt(rx * rx + ry * ry + rz * rz);
  const double v2 = vx * vx + vy * vy + vz * vz;
  const json& inj = j["injection"];
  EXPECT_LT(rel(inj["r_km"].get<double>(), rn / 1e3), 1e-13);
  EXPECT_LT(rel(inj["inertial_speed_mps"].get<double>(), std::sqrt(v2)), 1e-12);
  EXPECT_EQ(inj["mass_kg"].get<double>(), x(6));
  EXPECT_EQ(inj["t_s"].get<double>(), r.injection->t_s);

  // Vis-viva: a = 1 / (2/r - v^2/mu); h = r x v gives e and i.
  const double a = 1.0 / (2.0 / rn - v2 / mu);
  const double hx = ry * vz - rz * vy, hy = rz * vx - rx * vz, hz = rx * vy - ry * vx;
  const double h = std::sqrt(hx * hx + hy * hy + hz * hz);
  const double e = std::sqrt(std::fmax(0.0, 1.0 - h * h / (mu * a)));
  const json& orb = j["orbit"];
  EXPECT_LT(rel(orb["a_km"].get<double>(), a / 1e3), 1e-10);
  EXPECT_NEAR(orb["e"].get<double>(), e, 1e-9);
  EXPECT_NEAR(orb["inclination_deg"].get<double>(), std::acos(hz / h) * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(orb["perigee_alt_km"].get<double>(), (a * (1 - e) - R) / 1e3, 1e-5);
  EXPECT_NEAR(orb["apogee_alt_km"].get<double>(), (a * (1 + e) - R) / 1e3, 1e-5);
  EXPECT_LT(rel(orb["period_min"].get<double>(), 2 * kPi * std::sqrt(a * a * a / mu) / 60.0), 1e-9);
  // The paper's formula, cos i = sin(azimuth) cos(latitude).
  const double d2r = kPi / 180.0;
  EXPECT_NEAR(orb["paper_inclination_deg"].get<double>(),
              std::acos(std::sin(c.mission.azimuth_deg * d2r) * std::cos(c.mission.site.latitude_deg * d2r)) / d2r,
              1e-12);
  // Injection altitude: the radius above the spherical Earth, in km.
  EXPECT_NEAR(inj["altitude_km"].get<double>(), (rn - R) / 1e3, 1e-9);

  // One entry per core stage, numbered from 1, burning out in order, and the
  // spent lower stages falling back (an impact with a downrange distance).
  const json& st = j["stages"];
  ASSERT_EQ(st.size(), c.mission.vehicle.stages.size());
  for (std::size_t k = 0; k < st.size(); ++k) {
    EXPECT_EQ(st[k]["stage"].get<int>(), static_cast<int>(k) + 1);
    ASSERT_TRUE(st[k]["burnout"].is_object()) << k;
    if (k > 0) {
      EXPECT_GT(st[k]["burnout"]["t_s"].get<double>(), st[k - 1]["burnout"]["t_s"].get<double>());
    }
  }
  for (std::size_t k = 0; k + 1 < st.size(); ++k) {
    ASSERT_TRUE(st[k]["impact"].is_object()) << k;
    EXPECT_GT(st[k]["impact"]["downrange_km"].get<double>(), 0.0);
    EXPECT_GT(st[k]["impact"]["t_s"].get<double>(), st[k]["burnout"]["t_s"].get<double>());
  }
  // Stage 1 burns out at its burn time after lift-off (no boosters on this case).
  EXPECT_NEAR(st[0]["burnout"]["t_s"].get<double>(), c.mission.vehicle.stages[0].burn_time_s, 1e-9);
  EXPECT_TRUE(j["boosters"].is_array());
  EXPECT_TRUE(j["boosters"].empty());
  ASSERT_TRUE(j["max_q"].is_object());
  const FlightEvent* q = r.max_q();
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(j["max_q"]["q_pa"].get<double>(), q->at.dynamic_pressure_pa);
  EXPECT_EQ(j["max_q"]["altitude_km"].get<double>(), q->at.altitude_m / 1e3);
  EXPECT_GT(j["max_q"]["altitude_km"].get<double>(), 1.0);  // in the low atmosphere, not metres
  EXPECT_LT(j["max_q"]["altitude_km"].get<double>(), 30.0);
  EXPECT_EQ(j["integrator"]["steps"].get<long long>(), static_cast<long long>(r.stats.steps));
}

// Strap-on boosters: each group's entry names it and times it as the case file does.
TEST(SimulationJson, BoosterGroupsAreTimedByTheCaseFile) {
  const CaseFile c = load_case_file(kCases + "/boosters_andoya.toml");
  const SimulationResult r = simulate(c.mission, c.sim);
  ASSERT_TRUE(r.reached_orbit()) << r.termination;
  const json j = simulation_json(c.mission, r);
  const json& b = j["boosters"];
  ASSERT_EQ(b.size(), c.mission.vehicle.boosters.size());
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t g = 0; g < b.size(); ++g) {
    const BoosterGroup& bg = c.mission.vehicle.boosters[g];
    EXPECT_EQ(b[g]["booster"].get<int>(), static_cast<int>(g) + 1);
    EXPECT_EQ(b[g]["name"].get<std::string>(), bg.name);
    EXPECT_EQ(b[g]["count"].get<int>(), bg.count);
    EXPECT_EQ(b[g]["stage"].get<int>(), 1);
    // Stage 1 ignites at lift-off (t = 0): the groups light at their delay and burn
    // out a burn time later.
    EXPECT_NEAR(b[g]["ignition_t_s"].get<double>(), bg.ignition_delay_s, 1e-9) << bg.name;
    EXPECT_NEAR(b[g]["burnout"]["t_s"].get<double>(), bg.ignition_delay_s + bg.burn_time_s, 1e-9) << bg.name;
    ASSERT_TRUE(b[g]["impact"].is_object()) << bg.name;
    EXPECT_GT(b[g]["impact"]["t_s"].get<double>(), b[g]["burnout"]["t_s"].get<double>());
  }
}

// A flight that never gets anywhere: every part it lacks is null, not zero.
TEST(SimulationJson, WritesNullForWhatTheFlightDidNotReach) {
  const CaseFile c = load_default_case();
  SimulationResult r;
  r.outcome = FlightOutcome::kSuborbital;
  r.termination = "crashed";
  const json j = simulation_json(c.mission, r);
  EXPECT_FALSE(j["reached_orbit"].get<bool>());
  EXPECT_EQ(j["outcome"].get<std::string>(), "suborbital");
  EXPECT_TRUE(j["end"].is_null());
  EXPECT_TRUE(j["impact"].is_null());
  EXPECT_TRUE(j["max_q"].is_null());
  EXPECT_TRUE(j["injection"].is_null());
  EXPECT_TRUE(j["orbit"].is_null());
  ASSERT_EQ(j["stages"].size(), c.mission.vehicle.stages.size());
  for (const json& s : j["stages"]) {
    EXPECT_TRUE(s["burnout"].is_null());
    EXPECT_TRUE(s["apogee"].is_null());
    EXPECT_TRUE(s["impact"].is_null());
  }
}

TEST(CalibrationJson, CarriesTheCalibrationAndItsInjection) {
  KickCalibration cal;
  cal.kick_angle_deg = 0.5;
  cal.target = CalibrationTarget::perigee(6.5e6);
  cal.achieved_m = 6.5e6 - 0.25;
  cal.error_m = -0.25;
  cal.simulations = 9;
  cal.converged = false;
  cal.failure = "the root find stopped";
  cal.injection.r_m = 6.6497e6;
  const json j = calibration_json(cal);
  EXPECT_EQ(j.size(), 8u);
  EXPECT_EQ(j["kick_angle_deg"].get<double>(), 0.5);
  EXPECT_EQ(j["target"]["kind"].get<std::string>(), "perigee");
  EXPECT_EQ(j["target"]["value_km"].get<double>(), 6500.0);
  EXPECT_NEAR(j["achieved_km"].get<double>(), 6499.99975, 1e-9);
  EXPECT_EQ(j["error_m"].get<double>(), -0.25);
  EXPECT_EQ(j["simulations"].get<int>(), 9);
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_EQ(j["failure"].get<std::string>(), cal.failure);
  EXPECT_EQ(j["injection"]["r_km"].get<double>(), 6649.7);
}

}  // namespace
