// The Earth's shape in the simulator: earth.shape = "wgs84" puts the pad on the
// ellipsoid at its geodetic latitude and height, flies the vertical rise along the
// ellipsoid's normal, measures altitude geodetically (impacts at geodetic height 0),
// and reports geodetic positions; the sphere keeps its geocentric latitude and
// site.height_m raises the pad on it. Case-file errors name the key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/dynamics/cartesian.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/geodesy.hpp"
#include "ascendo/sim/simulator.hpp"
#include "core/input_error_of.hpp"

namespace {

using namespace ascendo;

std::string mahia_text() {
  std::ifstream in(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/mahia_two_stage.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The Mahia case with extra [earth] (and [site]) lines.
CaseFile mahia_with(const std::string& earth_lines, const std::string& site_lines = "") {
  std::string text = mahia_text();
  const std::string site = "[site]";
  const std::size_t at = text.find(site);
  EXPECT_NE(at, std::string::npos);
  std::string site_body;
  if (!site_lines.empty()) {
    const std::size_t eol = text.find('\n', at);
    text.insert(eol + 1, site_lines + "\n");
  }
  text.insert(at, "[earth]\n" + earth_lines + "\n\n");
  return parse_case_text(text, "mahia_wgs84.toml", std::string(ASCENDO_SOURCE_DIR) + "/data/cases");
}

// Geocentric radius of the ellipsoid's surface at geodetic latitude φ (closed form).
double ellipsoid_radius_m(const EarthModel& e, double lat_deg) {
  const double a = e.radius_m, b = e.polar_radius_m(), c = std::cos(deg_to_rad(lat_deg)), s = std::sin(deg_to_rad(lat_deg));
  return std::sqrt((std::pow(a * a * c, 2) + std::pow(b * b * s, 2)) / (std::pow(a * c, 2) + std::pow(b * s, 2)));
}

// The pad on the ellipsoid lies below the paper's sphere (Re = 6378.14 km) by the
// closed-form amount: 8.52 km at Mahia (39.26° S), 18.69 km at Andøya (69.29° N).
TEST(EarthShape, PadLiesOnTheEllipsoid) {
  const CaseFile sphere = load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/mahia_two_stage.toml");
  CaseFile wgs = mahia_with("shape = \"wgs84\"");
  EXPECT_FALSE(wgs.mission.earth.is_sphere());
  const double r_sphere = liftoff_state(sphere.mission).head<3>().norm();
  EXPECT_EQ(r_sphere, sphere.mission.earth.radius_m);
  for (const double lat : {-39.26, 69.29}) {
    wgs.mission.site.latitude_deg = lat;
    const double r_wgs = liftoff_state(wgs.mission).head<3>().norm();
    EXPECT_NEAR(r_wgs, ellipsoid_radius_m(wgs.mission.earth, lat), 1e-6);
    std::printf("pad at %.2f deg: sphere %.3f km above the ellipsoid\n", lat, (r_sphere - r_wgs) / 1e3);
  }
  wgs.mission.site.latitude_deg = -39.26;
  EXPECT_NEAR(r_sphere - liftoff_state(wgs.mission).head<3>().norm(), 8524.2, 0.1);
  wgs.mission.site.latitude_deg = 69.29;
  EXPECT_NEAR(r_sphere - liftoff_state(wgs.mission).head<3>().norm(), 18693.6, 0.1);
}

TEST(EarthShape, MahiaOnWgs84FliesWithGeodeticAltitudes) {
  const CaseFile c = mahia_with("shape = \"wgs84\"");
  const SimulationResult r = simulate(c.mission, c.sim);
  const EarthModel& e = c.mission.earth;
  const FlightPoint& pad = r.bodies.front().samples.front();
  EXPECT_NEAR(pad.altitude_m, 0.0, 1e-6);
  EXPECT_NEAR(pad.latitude_deg, -39.26, 1e-9);
  EXPECT_NEAR(pad.longitude_deg, 177.86, 1e-9);
  EXPECT_EQ(r.outcome, FlightOutcome::kOrbit) << r.termination;

  // The vertical rise follows the ellipsoid's normal: at its end the Earth-relative
  // velocity leans from the normal only by the Coriolis drift of a rise from rest at
  // constant acceleration, v_east/v_up = ω cos φ t (0.026° after 8 s; thrust along
  // the geocentric radius would lean it 0.19° more), and leans from the geocentric
  // radius by the difference of geodetic and geocentric latitude.
  const FlightEvent* rise = r.find(EventKind::kEndOfRise, 0);
  ASSERT_NE(rise, nullptr);
  const double coriolis_deg = rad_to_deg(e.omega_radps * std::cos(deg_to_rad(-39.26)) * rise->at.t_s);
  EXPECT_NEAR(rise->at.flight_angle_deg, coriolis_deg, 0.1 * coriolis_deg);
  const Vec3<double> rr = rise->at.x_eci.head<3>();
  const Vec3<double> vrel = relative_velocity(e, rr, Vec3<double>(rise->at.x_eci.segment<3>(3)));
  const double lean_deg = rad_to_deg(std::acos(rr.normalized().dot(vrel.normalized())));
  const double geocentric_lat = rad_to_deg(std::atan2(rr(2), std::hypot(rr(0), rr(1))));
  EXPECT_NEAR(lean_deg, std::fabs(rise->at.latitude_deg - geocentric_lat), 0.01);
  EXPECT_GT(lean_deg, 0.15);

  // Stage 1 falls to geodetic height 0 (the event is declared 1 cm below it), as
  // GeographicLib measures the impact state independently of the root function.
  const int s1 = r.stage_body(1);
  ASSERT_GE(s1, 0);
  const FlightEvent* hit = r.find(EventKind::kImpact, s1);
  ASSERT_NE(hit, nullptr);
  const Vec3<double> r_ecef = rotate_eci_to_ecef(e, hit->at.t_s, Vec3<double>(hit->at.x_eci.head<3>()));
  const GeodeticPoint g = ecef_to_geodetic(e, r_ecef);
  EXPECT_NEAR(g.height_m, -0.01, 1e-3);
  EXPECT_NEAR(hit->at.altitude_m, g.height_m, 1e-9);
  EXPECT_NEAR(hit->at.latitude_deg, g.latitude_deg, 1e-12);
  // Downrange along the ellipsoid (GeographicLib's geodesic), close to the sphere's
  // great circle of the same points.
  const double great_circle_km =
      e.radius_m / 1e3 * central_angle_rad(deg_to_rad(-39.26), deg_to_rad(177.86), deg_to_rad(g.latitude_deg),
                                           deg_to_rad(g.longitude_deg));
  EXPECT_NEAR(hit->at.downrange_km / great_circle_km, 1.0, 5e-3);

  // The same flight on the sphere ends elsewhere, but not far: the shape is a
  // correction, not a different mission.
  const CaseFile sphere = load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/mahia_two_stage.toml");
  const SimulationResult rs = simulate(sphere.mission, sphere.sim);
  ASSERT_TRUE(r.orbit && rs.orbit);
  std::printf("Mahia injection: wgs84 %.3f km (geodetic) / sphere %.3f km; perigee radius %.3f / %.3f km; stage-1 impact "
              "%.4f %.4f / %.4f %.4f\n",
              r.injection->altitude_m / 1e3, rs.injection->altitude_m / 1e3, r.orbit->perigee_radius_m() / 1e3,
              rs.orbit->perigee_radius_m() / 1e3, hit->at.latitude_deg, hit->at.longitude_deg,
              rs.find(EventKind::kImpact, rs.stage_body(1))->at.latitude_deg,
              rs.find(EventKind::kImpact, rs.stage_body(1))->at.longitude_deg);
  EXPECT_NE(r.orbit->perigee_radius_m(), rs.orbit->perigee_radius_m());
}

// On the sphere, site.height_m raises the pad radially.
TEST(EarthShape, SiteHeightOnTheSphere) {
  CaseFile c = mahia_with("shape = \"sphere\"", "height_m = 250.0");
  EXPECT_EQ(c.mission.site.height_m, 250.0);
  EXPECT_EQ(liftoff_state(c.mission).head<3>().norm(), c.mission.earth.radius_m + 250.0);
  const FlightPoint p = describe_state(c.mission, 0.0, liftoff_state(c.mission));
  EXPECT_NEAR(p.altitude_m, 250.0, 1e-8);
  EXPECT_NEAR(p.latitude_deg, -39.26, 1e-12);  // geocentric on the sphere
  CaseFile w = mahia_with("shape = \"wgs84\"", "height_m = 250.0");
  const FlightPoint q = describe_state(w.mission, 0.0, liftoff_state(w.mission));
  EXPECT_NEAR(q.altitude_m, 250.0, 1e-6);
  EXPECT_NEAR(q.latitude_deg, -39.26, 1e-10);  // geodetic on the ellipsoid
}

TEST(EarthShape, CaseFileErrorsNameTheKey) {
  using ascendo_test::input_error_of;
  EXPECT_NE(input_error_of([] { mahia_with("shape = \"oblate\""); }).find("earth.shape"), std::string::npos);
  const std::string fixed = input_error_of([] { mahia_with("shape = \"wgs84\"\nradius_m = 6378137.0"); });
  EXPECT_NE(fixed.find("earth.radius_m"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("wgs84"), std::string::npos) << fixed;
  EXPECT_NE(input_error_of([] { mahia_with("shape = \"wgs84\"", "height_m = 2e4"); }).find("site.height_m"),
            std::string::npos);
  CaseFile c = mahia_with("shape = \"wgs84\"");
  c.mission.site.height_m = NAN;
  EXPECT_NE(input_error_of([&] { simulate(c.mission, c.sim); }).find("site.height_m"), std::string::npos);
}

}  // namespace
