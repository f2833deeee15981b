// Frames at headings and places other than the paper's (azimuth 45°, where east and
// north components are equal and a swapped pair goes unnoticed): analytic headings,
// round trips over the whole compass, and great-circle angles against the angle
// between the two position vectors.
#include <gtest/gtest.h>

#include <cmath>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/frames.hpp"

namespace {

using ascendo::deg_to_rad;
using ascendo::PosVel;
using ascendo::Vec3;
using ascendo::Vec7;

// Earth-fixed velocity due east / due north at latitude 0, longitude 0 (x axis):
// east is +y, north is +z, so the headings are exactly 90° and 0°.
TEST(Frames, HeadingOfPureEastAndNorthMotion) {
  const Vec3<double> r(6378140.0, 0.0, 0.0);
  const Vec7<double> east = ascendo::ecef_to_spherical(PosVel<double>{r, Vec3<double>(0.0, 100.0, 0.0)}, 1.0);
  const Vec7<double> north = ascendo::ecef_to_spherical(PosVel<double>{r, Vec3<double>(0.0, 0.0, 100.0)}, 1.0);
  EXPECT_NEAR(east(5), ascendo::kPi / 2, 1e-15);
  EXPECT_NEAR(north(5), 0.0, 1e-15);
  // Horizontal flight: 90° from the local vertical.
  EXPECT_NEAR(east(4), ascendo::kPi / 2, 1e-15);
  // 30° north of east, climbing: heading 60°, flight angle from the vertical atan2(vh, vu).
  const double vh = 200.0, vu = 50.0;
  const Vec3<double> v(vu, vh * std::cos(deg_to_rad(30.0)), vh * std::sin(deg_to_rad(30.0)));
  const Vec7<double> s = ascendo::ecef_to_spherical(PosVel<double>{r, v}, 1.0);
  EXPECT_NEAR(s(5), deg_to_rad(60.0), 1e-14);
  EXPECT_NEAR(s(4), std::atan2(vh, vu), 1e-14);
}

// Spherical -> ECI -> spherical at headings round the compass, at northern and
// southern, eastern and western sites, at several times.
TEST(Frames, SphericalRoundTripAtEveryHeading) {
  const ascendo::EarthModel earth = ascendo::EarthModel::paper();
  for (double lat : {-52.0, -3.0, 11.6, 69.3})
    for (double lon : {-140.0, -72.9, 16.0, 175.0})
      for (double az : {0.0, 10.0, 80.0, 135.0, 200.0, 290.0, 350.0})
        for (double t : {0.0, 600.0}) {
          Vec7<double> s0;
          s0 << 6578140.0, deg_to_rad(lat), deg_to_rad(lon), 2500.0, deg_to_rad(70.0), deg_to_rad(az), 900.0;
          const Vec7<double> x = ascendo::spherical_to_cartesian_eci(earth, t, s0);
          const Vec7<double> s1 = ascendo::cartesian_eci_to_spherical(earth, t, x);
          EXPECT_NEAR(s1(0), s0(0), 1e-8);
          EXPECT_NEAR(s1(1), s0(1), 1e-13);
          EXPECT_NEAR(ascendo::wrap_pi(s1(2) - s0(2)), 0.0, 1e-13);
          EXPECT_NEAR(s1(3), s0(3), 1e-9);
          EXPECT_NEAR(s1(4), s0(4), 1e-12);
          EXPECT_NEAR(ascendo::wrap_pi(s1(5) - s0(5)), 0.0, 1e-12) << lat << " " << lon << " " << az;
        }
}

// The haversine central angle against acos(u1 · u2) of the two unit position vectors
// (well conditioned away from 0 and 180°), and two exact cases.
TEST(Frames, CentralAngleIsTheAngleBetweenPositions) {
  auto unit = [](double lat, double lon) {
    return Vec3<double>(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  };
  EXPECT_NEAR(ascendo::central_angle_rad(0.0, 0.0, 0.0, ascendo::kPi / 2), ascendo::kPi / 2, 1e-15);
  EXPECT_NEAR(ascendo::central_angle_rad(0.0, 0.3, ascendo::kPi / 2, 2.0), ascendo::kPi / 2, 1e-15);
  const double pts[][2] = {{11.6, -72.9}, {-33.9, 151.2}, {69.3, 16.0}, {0.0, 179.0}, {-60.0, -20.0}};
  for (const auto& a : pts)
    for (const auto& b : pts) {
      const double la = deg_to_rad(a[0]), oa = deg_to_rad(a[1]), lb = deg_to_rad(b[0]), ob = deg_to_rad(b[1]);
      const double want = std::acos(std::fmin(1.0, unit(la, oa).dot(unit(lb, ob))));
      if (want < 1e-3) continue;  // acos loses accuracy near 0
      EXPECT_NEAR(ascendo::central_angle_rad(la, oa, lb, ob), want, 1e-12) << a[0] << " " << b[0];
    }
}

}  // namespace
