#pragma once
/// \file
/// Geodesy in double precision on the mission's Earth, by GeographicLib (C. F. F.
/// Karney; Debian libgeographiclib-dev): geodetic ↔ Earth-fixed coordinates
/// (GeographicLib::Geocentric) and distances along the surface
/// (GeographicLib::Geodesic). They serve the pad position, the reported latitudes,
/// longitudes and heights, the ground tracks and the impact points. The force model
/// measures altitude with the templated surface_height_m (core/geodetic.hpp), which
/// agrees with these to well under a millimetre.
///
/// Every function takes the EarthModel's surface: the ellipsoid of radius_m and
/// flattening, or the sphere (flattening 0, where the latitude is geocentric).

#include "ascendo/core/constants.hpp"
#include "ascendo/core/frames.hpp"
#include "ascendo/core/types.hpp"

namespace ascendo {

/// Latitude, longitude (east positive, in (−180, 180]) and height above the surface.
struct GeodeticPoint {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double height_m = 0.0;
};

/// Earth-fixed position of a point given by latitude, longitude and height.
Vec3<double> geodetic_to_ecef(const EarthModel& earth, const GeodeticPoint& g);

/// The same, with the local east, north and up unit vectors (ECEF) at the point.
Vec3<double> geodetic_to_ecef(const EarthModel& earth, const GeodeticPoint& g, EnuBasis<double>& axes);

/// Latitude, longitude and height of an Earth-fixed position.
GeodeticPoint ecef_to_geodetic(const EarthModel& earth, const Vec3<double>& r_ecef);

/// The same, with the local east, north and up unit vectors (ECEF) at the point.
GeodeticPoint ecef_to_geodetic(const EarthModel& earth, const Vec3<double>& r_ecef, EnuBasis<double>& axes);

/// Length of the shortest path along the surface between two points given by
/// latitude and longitude (degrees), m.
double surface_distance_m(const EarthModel& earth, double lat1_deg, double lon1_deg, double lat2_deg,
                          double lon2_deg);

}  // namespace ascendo
