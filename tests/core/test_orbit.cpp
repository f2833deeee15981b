// Orbital elements: round trips, degenerate orbits, and the paper's Table 3.
#include <gtest/gtest.h>

#include <cmath>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/frames.hpp"
#include "ascendo/core/orbit.hpp"

namespace {

using ascendo::OrbitalElements;
using ascendo::Vec3;
constexpr double kMu = 3.986004418e14;

void expect_angle_near(double a, double b, double tol) {
  EXPECT_NEAR(ascendo::wrap_pi(a - b), 0.0, tol);
}

TEST(Orbit, ElementsRoundTripGeneralOrbits) {
  const double cases[][6] = {{7216.5e3, 0.08, 0.806, 1.1, 2.3, 0.4},
                             {26560e3, 0.01, 0.96, 5.0, 0.2, 3.5},
                             {42164e3, 0.7, 2.5, 0.3, 4.0, 6.0},
                             {6700e3, 0.001, 1.7, 3.3, 1.0, 2.0}};
  for (const auto& c : cases) {
    OrbitalElements el{c[0], c[1], c[2], c[3], c[4], c[5]};
    Vec3<double> r, v;
    ascendo::state_from_elements(kMu, el, r, v);
    const OrbitalElements back = ascendo::elements_from_state(kMu, r, v);
    EXPECT_NEAR(back.a_m / el.a_m, 1.0, 1e-10);
    EXPECT_NEAR(back.e, el.e, 1e-10);
    expect_angle_near(back.i_rad, el.i_rad, 1e-10);
    expect_angle_near(back.raan_rad, el.raan_rad, 1e-10);
    expect_angle_near(back.arg_perigee_rad, el.arg_perigee_rad, 1e-10 / el.e);
    expect_angle_near(back.true_anomaly_rad, el.true_anomaly_rad, 1e-10 / el.e);
    Vec3<double> r2, v2;
    ascendo::state_from_elements(kMu, back, r2, v2);
    EXPECT_LT((r2 - r).norm() / r.norm(), 1e-10);
    EXPECT_LT((v2 - v).norm() / v.norm(), 1e-10);
  }
}

TEST(Orbit, CircularAndEquatorialConventions) {
  // Circular inclined: omega = 0 and nu is the argument of latitude.
  OrbitalElements el{7000e3, 0.0, 0.9, 1.0, 0.0, 2.0};
  Vec3<double> r, v;
  ascendo::state_from_elements(kMu, el, r, v);
  OrbitalElements back = ascendo::elements_from_state(kMu, r, v);
  EXPECT_LT(back.e, 1e-12);
  EXPECT_EQ(back.arg_perigee_rad, 0.0);
  expect_angle_near(back.true_anomaly_rad, 2.0, 1e-12);
  // Equatorial elliptic: Omega = 0, omega is the longitude of perigee.
  el = OrbitalElements{8000e3, 0.2, 0.0, 0.0, 1.3, 0.5};
  ascendo::state_from_elements(kMu, el, r, v);
  back = ascendo::elements_from_state(kMu, r, v);
  EXPECT_EQ(back.raan_rad, 0.0);
  expect_angle_near(back.arg_perigee_rad, 1.3, 1e-12);
  expect_angle_near(back.true_anomaly_rad, 0.5, 1e-12);
  // Speeds for a circular orbit: v = sqrt(mu/r), period 2 pi sqrt(r^3/mu).
  EXPECT_NEAR(std::sqrt(kMu / 7000e3), 7546.05, 0.01);
  EXPECT_NEAR(OrbitalElements{7000e3}.period_s(kMu), 5828.5, 0.1);
}

TEST(Orbit, PaperTable3AsInertialState) {
  // Table 3: r = 6649.7 km, V = 8041.57 m/s, flight angle 90.94 deg from the
  // vertical. Taken as an inertial state: a = 1/(2/r - V^2/mu), e from p.
  const double r = 6649.7e3, V = 8041.57, th = ascendo::deg_to_rad(90.94);
  const double A = ascendo::deg_to_rad(45.0), lat = ascendo::deg_to_rad(12.0555);
  const auto b = ascendo::enu_basis(lat, 0.3);
  const Vec3<double> rv = r * b.up;
  const Vec3<double> vv =
      V * (std::cos(th) * b.up + std::sin(th) * (std::sin(A) * b.east + std::cos(A) * b.north));
  const OrbitalElements el = ascendo::elements_from_state(kMu, rv, vv);
  EXPECT_NEAR(el.a_m / 1e3, 7218.6, 0.1);  // Table 4 prints 7216.5 km: a ~2 km gap
  EXPECT_NEAR(el.e, 0.0805, 1e-4);
  EXPECT_NEAR((el.perigee_radius_m() - 6378140.0) / 1e3, 259.5, 0.5);
  // Descending at injection (flight angle > 90 deg) at 272 km, 11 km above the
  // 260 km perigee: the state lies shortly before perigee (nu ~ 347 deg).
  EXPECT_GT(el.true_anomaly_rad, ascendo::kTwoPi - 0.3);
  EXPECT_LT(el.true_anomaly_rad, ascendo::kTwoPi);
}

TEST(Orbit, PaperInclinationFormula) {
  // Table 4: i = 46.2 deg from cos i = sin A cos phi with A = 45 deg,
  // phi = 12 deg 3' 20".
  const double i = ascendo::inclination_from_azimuth_rad(
      ascendo::deg_to_rad(45.0), ascendo::deg_to_rad(ascendo::dms_to_deg(12, 3, 20)));
  EXPECT_NEAR(ascendo::rad_to_deg(i), 46.25009, 1e-5);  // printed as 46.2
}

TEST(Orbit, PaperInclinationFormulaIsThePlaneOfTheLaunchHeading) {
  // Independently: on a non-rotating Earth a horizontal velocity at heading A (from
  // north towards east) at latitude phi spans, with the radius, the orbit plane; its
  // inclination is that of the state (r, v) by elements_from_state. At A = 45 deg
  // sin A = cos A, so only other headings tell the formula from a swapped one.
  const double lon = 0.7;  // any longitude: the inclination does not depend on it
  for (double lat_deg : {0.0, 12.0555555555555556, 28.5, 45.0, 69.3, -33.0}) {
    for (double az_deg : {0.0, 10.0, 30.0, 45.0, 60.0, 90.0, 120.0, 150.0, 200.0, 270.0, 330.0}) {
      const double lat = ascendo::deg_to_rad(lat_deg), az = ascendo::deg_to_rad(az_deg);
      const Vec3<double> up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      const Vec3<double> east(-std::sin(lon), std::cos(lon), 0.0);
      const Vec3<double> north = up.cross(east);
      const Vec3<double> r = 6.4e6 * up;
      const Vec3<double> v = 7.6e3 * (std::sin(az) * east + std::cos(az) * north);
      const OrbitalElements el = ascendo::elements_from_state(kMu, r, v);
      EXPECT_NEAR(ascendo::inclination_from_azimuth_rad(az, lat), el.i_rad, 1e-8)
          << "latitude " << lat_deg << " deg, azimuth " << az_deg << " deg";
    }
  }
}

}  // namespace
