// Geodesy by GeographicLib; its headers stay in this file.
#include "ascendo/sim/geodesy.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Geodesic.hpp>

#include <vector>

namespace ascendo {
namespace {

// GeographicLib's local rotation M (row-major, ENU → ECEF): its columns are east,
// north and up in ECEF components.
EnuBasis<double> axes_of(const std::vector<double>& M) {
  return {Vec3<double>(M[0], M[3], M[6]), Vec3<double>(M[1], M[4], M[7]), Vec3<double>(M[2], M[5], M[8])};
}

}  // namespace

Vec3<double> geodetic_to_ecef(const EarthModel& earth, const GeodeticPoint& g, EnuBasis<double>& axes) {
  const GeographicLib::Geocentric shape(earth.radius_m, earth.flattening);
  Vec3<double> r;
  std::vector<double> M(9);
  shape.Forward(g.latitude_deg, g.longitude_deg, g.height_m, r(0), r(1), r(2), M);
  axes = axes_of(M);
  return r;
}

Vec3<double> geodetic_to_ecef(const EarthModel& earth, const GeodeticPoint& g) {
  EnuBasis<double> axes;
  return geodetic_to_ecef(earth, g, axes);
}

GeodeticPoint ecef_to_geodetic(const EarthModel& earth, const Vec3<double>& r_ecef, EnuBasis<double>& axes) {
  const GeographicLib::Geocentric shape(earth.radius_m, earth.flattening);
  GeodeticPoint g;
  std::vector<double> M(9);
  shape.Reverse(r_ecef(0), r_ecef(1), r_ecef(2), g.latitude_deg, g.longitude_deg, g.height_m, M);
  axes = axes_of(M);
  return g;
}

GeodeticPoint ecef_to_geodetic(const EarthModel& earth, const Vec3<double>& r_ecef) {
  EnuBasis<double> axes;
  return ecef_to_geodetic(earth, r_ecef, axes);
}

double surface_distance_m(const EarthModel& earth, double lat1_deg, double lon1_deg, double lat2_deg,
                          double lon2_deg) {
  const GeographicLib::Geodesic geodesic(earth.radius_m, earth.flattening);
  double s12 = 0.0;
  geodesic.Inverse(lat1_deg, lon1_deg, lat2_deg, lon2_deg, s12);
  return s12;
}

}  // namespace ascendo
