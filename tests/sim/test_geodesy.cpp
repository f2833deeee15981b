// Geodesy on the Earth's shape: the GeographicLib-backed conversions of
// sim/geodesy.hpp against GeographicLib's published examples, the templated height
// and vertical of core/geodetic.hpp against GeographicLib at thousands of points, the
// WGS 84 constants against GeographicLib's, and the J3/J4 field against an
// independent spherical-harmonic evaluation.
#include <gtest/gtest.h>

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <GeographicLib/SphericalHarmonic.hpp>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/geodetic.hpp"
#include "ascendo/dynamics/ascent.hpp"
#include "ascendo/environment/gravity.hpp"
#include "ascendo/sim/geodesy.hpp"

namespace {

using ascendo::EarthModel;
using ascendo::GeodeticPoint;
using ascendo::Vec3;

const EarthModel kWgs84 = EarthModel::wgs84();

// CartConvert(1) manual, "EXAMPLES": `echo 33.3 44.4 6000 | CartConvert` prints
// 3816209.60 3737108.55 3485109.57 (GeographicLib documentation, WGS 84).
TEST(Geodesy, CartConvertManualExample) {
  const Vec3<double> r = ascendo::geodetic_to_ecef(kWgs84, {33.3, 44.4, 6000.0});
  EXPECT_NEAR(r(0), 3816209.60, 0.006);
  EXPECT_NEAR(r(1), 3737108.55, 0.006);
  EXPECT_NEAR(r(2), 3485109.57, 0.006);
  const GeodeticPoint g = ascendo::ecef_to_geodetic(kWgs84, Vec3<double>(3816209.60, 3737108.55, 3485109.57));
  EXPECT_NEAR(g.latitude_deg, 33.3, 1e-7);  // the printed position is rounded to 5 mm
  EXPECT_NEAR(g.longitude_deg, 44.4, 1e-7);
  EXPECT_NEAR(g.height_m, 6000.0, 0.01);
}

// The Geocentric class documentation's example (examples/example-Geocentric.cpp):
// Mt Everest 27.99 N 86.93 E 8820 m is "302 5636 2980" km, and the reverse of
// (302, 5636, 2980) km prints "27.9924 86.9328 9027.03".
TEST(Geodesy, GeocentricClassExample) {
  const Vec3<double> r = ascendo::geodetic_to_ecef(kWgs84, {27.99, 86.93, 8820.0});
  EXPECT_EQ(std::floor(r(0) / 1000 + 0.5), 302.0);
  EXPECT_EQ(std::floor(r(1) / 1000 + 0.5), 5636.0);
  EXPECT_EQ(std::floor(r(2) / 1000 + 0.5), 2980.0);
  const GeodeticPoint g = ascendo::ecef_to_geodetic(kWgs84, Vec3<double>(302e3, 5636e3, 2980e3));
  EXPECT_NEAR(g.latitude_deg, 27.9924, 5e-5);
  EXPECT_NEAR(g.longitude_deg, 86.9328, 5e-5);
  EXPECT_NEAR(g.height_m, 9027.03, 5e-3);
}

// GeodSolve(1) manual, "EXAMPLES": JFK (40:38:23N 073:46:44W) to Singapore Changi
// (01:21:33N 103:59:22E) is 15347628 m (printed to the metre).
TEST(Geodesy, GeodSolveManualExample) {
  const auto dms = [](double d, double m, double s) { return d + m / 60.0 + s / 3600.0; };
  const double s12 = ascendo::surface_distance_m(kWgs84, dms(40, 38, 23), -dms(73, 46, 44), dms(1, 21, 33),
                                                 dms(103, 59, 22));
  EXPECT_NEAR(s12, 15347628.0, 0.5);
}

TEST(Geodesy, Wgs84ConstantsAreGeographicLibs) {
  EXPECT_EQ(kWgs84.radius_m, GeographicLib::Constants::WGS84_a());
  EXPECT_DOUBLE_EQ(kWgs84.flattening, GeographicLib::Constants::WGS84_f());
  EXPECT_EQ(kWgs84.mu_m3ps2, GeographicLib::Constants::WGS84_GM());
  EXPECT_EQ(kWgs84.omega_radps, GeographicLib::Constants::WGS84_omega());
  // J2 of the WGS 84 normal field, from the defining a, f, GM and omega.
  EXPECT_NEAR(kWgs84.j2 / GeographicLib::NormalGravity::WGS84().DynamicalFormFactor(2), 1.0, 1e-12);
}

// The sphere: the height is |r| - Re bit for bit, the latitude geocentric, and
// GeographicLib with f = 0 agrees.
TEST(Geodesy, SphereIsRadial) {
  const EarthModel e = EarthModel::paper();
  for (double lat = -89.0; lat <= 89.0; lat += 7.0) {
    const double h = 1234.5;
    const double phi = ascendo::deg_to_rad(lat);
    const Vec3<double> r((e.radius_m + h) * std::cos(phi) * 0.6, (e.radius_m + h) * std::cos(phi) * 0.8,
                         (e.radius_m + h) * std::sin(phi));
    EXPECT_EQ(ascendo::surface_height_m(e, r), std::sqrt(r.squaredNorm()) - e.radius_m);
    const auto s = ascendo::surface_position(e, r);
    EXPECT_NEAR(std::atan2(s.sin_lat, s.cos_lat), phi, 1e-15);
    const GeodeticPoint g = ascendo::ecef_to_geodetic(e, r);
    EXPECT_NEAR(g.height_m, h, 1e-8);
    EXPECT_NEAR(g.latitude_deg, lat, 1e-12);
  }
}

// The templated height and latitude against GeographicLib::Geocentric::Reverse at
// 34 x 13 x 9 points from 10 km below the surface to 1000 km above it, and at
// heights up to geostationary for the record.
TEST(Geodesy, TemplatedHeightAgreesWithGeographicLib) {
  const GeographicLib::Geocentric& ref = GeographicLib::Geocentric::WGS84();
  double worst_h = 0.0, worst_lat = 0.0, worst_high = 0.0;
  int n = 0;
  const std::vector<double> heights = {-1e4, -1.0, 0.0, 1.0, 1e3, 1e4, 8e4, 3e5, 1e6};
  for (double lat = -90.0; lat <= 90.0; lat += 180.0 / 33.0) {
    for (double lon = -180.0; lon < 180.0; lon += 360.0 / 13.0) {
      for (double h0 : heights) {
        double x, y, z;
        ref.Forward(std::clamp(lat + 0.123 * std::sin(lon), -90.0, 90.0), lon, h0, x, y, z);
        double lat_ref, lon_ref, h_ref;
        ref.Reverse(x, y, z, lat_ref, lon_ref, h_ref);
        const auto s = ascendo::surface_position(kWgs84, Vec3<double>(x, y, z));
        worst_h = std::max(worst_h, std::fabs(s.height_m - h_ref));
        worst_lat = std::max(worst_lat, std::fabs(ascendo::rad_to_deg(std::atan2(s.sin_lat, s.cos_lat)) - lat_ref));
        ++n;
      }
      for (double h0 : {5e6, 2e7, 3.6e7}) {
        double x, y, z, lat_ref, lon_ref, h_ref;
        ref.Forward(lat, lon, h0, x, y, z);
        ref.Reverse(x, y, z, lat_ref, lon_ref, h_ref);
        worst_high = std::max(worst_high, std::fabs(ascendo::surface_height_m(kWgs84, Vec3<double>(x, y, z)) - h_ref));
      }
    }
  }
  EXPECT_GE(n, 3900);
  EXPECT_LT(worst_h, 1e-6) << "metres, below 1000 km";
  EXPECT_LT(worst_lat, 1e-10) << "degrees";
  EXPECT_LT(worst_high, 1e-4) << "metres, up to 36000 km";
  std::printf("templated geodetic height vs GeographicLib: %d points, worst %.3g m (<= 1000 km), %.3g m (<= 36000 km), "
              "latitude %.3g deg\n", n, worst_h, worst_high, worst_lat);
}

// The gradient of the geodetic height is the ellipsoid's unit normal (the up vector
// GeographicLib returns), which the AD types must reproduce through the iteration.
TEST(Geodesy, HeightGradientIsTheNormal) {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector3d>;
  for (double lat : {-80.0, -39.26, 0.0, 5.2, 45.0, 69.29, 89.5}) {
    for (double h : {0.0, 5e4, 4e5}) {
      ascendo::EnuBasis<double> b;
      const Vec3<double> r = ascendo::geodetic_to_ecef(kWgs84, {lat, 33.0, h}, b);
      const Vec3<AD> ra(AD(r(0), 3, 0), AD(r(1), 3, 1), AD(r(2), 3, 2));
      const AD ha = ascendo::surface_height_m(kWgs84, ra);
      EXPECT_NEAR(ha.value(), h, 1e-6);
      EXPECT_NEAR((ha.derivatives() - b.up).norm(), 0.0, 1e-9) << lat << " " << h;
      Vec3<double> up, east, north;
      ascendo::local_axes_eci(kWgs84, r, up, east, north);
      EXPECT_NEAR((up - b.up).norm(), 0.0, 1e-12);
      EXPECT_NEAR((east - b.east).norm(), 0.0, 1e-12);
      EXPECT_NEAR((north - b.north).norm(), 0.0, 1e-12);
    }
  }
}

// The zonal field up to J4 against GeographicLib::SphericalHarmonic with the fully
// normalised zonal coefficients C̄n0 = -Jn / sqrt(2n + 1).
TEST(Geodesy, ZonalGravityAgreesWithSphericalHarmonic) {
  const int N = 4;
  std::vector<double> C((N + 1) * (N + 2) / 2, 0.0), S(C.size(), 0.0);
  C[0] = 1.0;
  C[2] = -kWgs84.j2 / std::sqrt(5.0);
  C[3] = -kWgs84.j3 / std::sqrt(7.0);
  C[4] = -kWgs84.j4 / 3.0;
  const GeographicLib::SphericalHarmonic sh(C, S, N, kWgs84.radius_m, GeographicLib::SphericalHarmonic::FULL);
  const double k = kWgs84.mu_m3ps2 / kWgs84.radius_m;
  for (double lat : {-70.0, -20.0, 0.0, 35.0, 80.0}) {
    for (double h : {0.0, 3e5, 2e6}) {
      const Vec3<double> r = ascendo::geodetic_to_ecef(kWgs84, {lat, -60.0, h});
      double gx, gy, gz;
      const double V = k * sh(r(0), r(1), r(2), gx, gy, gz);
      const Vec3<double> g_ref = k * Vec3<double>(gx, gy, gz);
      const Vec3<double> g = ascendo::gravity_cartesian(kWgs84, r);
      EXPECT_NEAR((g - g_ref).norm() / g_ref.norm(), 0.0, 1e-13) << lat << " " << h;
      EXPECT_NEAR(ascendo::gravity_potential_cartesian(kWgs84, r) / V, 1.0, 1e-14);
    }
  }
}

// J2 consistent with the shape: gravity plus the centrifugal acceleration of the
// rotation (the plumb line) against GeographicLib's WGS 84 normal gravity, the field
// whose level surface is the ellipsoid. With the normal field's own J4 the two agree
// to its neglected J6 and beyond (4e-8); with EGM2008's J3 and J4 (EarthModel::wgs84()) to their
// difference from it (1e-5), while the plumb line still follows the ellipsoid's normal
// to 1e-5 rad, against the 3.4e-3 rad between that normal and the radius at 45°.
TEST(Geodesy, PlumbLineFollowsTheEllipsoidsNormal) {
  const GeographicLib::NormalGravity& normal = GeographicLib::NormalGravity::WGS84();
  EarthModel level = kWgs84;
  level.j3 = 0.0;
  level.j4 = normal.DynamicalFormFactor(4);
  const double w2 = kWgs84.omega_radps * kWgs84.omega_radps;
  double worst_level = 0.0, worst_egm = 0.0, worst_angle = 0.0;
  for (double lat = -89.0; lat <= 89.0; lat += 4.0) {
    for (double h : {0.0, 1e4, 1e5}) {
      ascendo::EnuBasis<double> b;
      const Vec3<double> r = ascendo::geodetic_to_ecef(kWgs84, {lat, 20.0, h}, b);
      double gx, gy, gz;
      normal.U(r(0), r(1), r(2), gx, gy, gz);
      const Vec3<double> gamma(gx, gy, gz);
      const Vec3<double> centrifugal(w2 * r(0), w2 * r(1), 0.0);
      const Vec3<double> g_level = ascendo::gravity_cartesian(level, r) + centrifugal;
      const Vec3<double> g_egm = ascendo::gravity_cartesian(kWgs84, r) + centrifugal;
      worst_level = std::max(worst_level, (g_level - gamma).norm() / gamma.norm());
      worst_egm = std::max(worst_egm, (g_egm - gamma).norm() / gamma.norm());
      if (h == 0.0) worst_angle = std::max(worst_angle, std::acos(std::min(1.0, -g_egm.normalized().dot(b.up))));
    }
  }
  EXPECT_LT(worst_level, 1e-7);
  EXPECT_LT(worst_egm, 2e-5);
  EXPECT_LT(worst_angle, 1e-5);
  std::printf("plumb line vs WGS 84 normal gravity: %.3g (normal J4), %.3g (EGM2008 J3, J4); angle to the normal %.3g rad\n",
              worst_level, worst_egm, worst_angle);
}

}  // namespace
