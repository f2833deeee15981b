#pragma once
/// \file
/// Height above the Earth's surface and the local vertical, templated on the scalar so
/// that the force model (simulator in double, optimiser in its AD types) measures
/// altitude the same way.
///
/// On the sphere (EarthModel::flattening = 0) the height is |r| − Re and the vertical
/// is radial, exactly the expressions the spherical Earth always used. On the
/// ellipsoid the height is geodetic: the distance along the ellipsoid's normal, with
/// the geodetic latitude φ found by Bowring's iteration (B. R. Bowring, "Transformation
/// from spatial to geographical coordinates", Survey Review 23 (181), 1976), written
/// with the parametric latitude β as a pair (cos, sin) so that only arithmetic and
/// square roots are differentiated:
///   tan β₀ = a z / (b p),                         p = √(x² + y²), b = a (1 − f)
///   tan φₖ = (z + e'² b sin³βₖ) / (p − e² a cos³βₖ), e² = f (2 − f), e'² = e²/(1 − e²)
///   tan βₖ₊₁ = (1 − f) tan φₖ
/// and, from the last φ, h = p cos φ + z sin φ − a √(1 − e² sin²φ) (first order in
/// the error of φ only through its square). Two iterations (φ₂) are used; against
/// GeographicLib::Geocentric::Reverse the height agrees to better than 1e-6 m from
/// 10 km below the surface to 1000 km above it at every latitude
/// (tests/core/test_geodesy.cpp measures it). The height and the latitude do not
/// depend on the longitude, so the position may be given in ECI or ECEF.

#include <cmath>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/scalar.hpp"
#include "ascendo/core/types.hpp"

namespace ascendo {

/// Height above the surface and the latitude of the surface normal at a position.
template <class T>
struct SurfacePosition {
  T height_m;  ///< geodetic height (the sphere: |r| − Re)
  T sin_lat;   ///< sine of the geodetic latitude (the sphere: geocentric)
  T cos_lat;   ///< cosine of it, ≥ 0
  T rho_m;     ///< distance from the spin axis, √(x² + y²)
};

/// The height and latitude of position `r` (z along the spin axis) above `earth`'s
/// surface: the sphere of radius Re, or the ellipsoid when earth.flattening > 0.
template <class T>
SurfacePosition<T> surface_position(const EarthModel& earth, const Vec3<T>& r) {
  using std::sqrt;
  SurfacePosition<T> s;
  const T rho2 = r(0) * r(0) + r(1) * r(1);
  // sqrt has an infinite derivative at 0: on the axis the distance is 0 without it.
  s.rho_m = value_of(rho2) > 0.0 ? T(sqrt(rho2)) : T(0.0 * rho2);
  if (earth.is_sphere()) {
    const T rn = sqrt(r.squaredNorm());
    s.height_m = rn - earth.radius_m;
    s.sin_lat = r(2) / rn;
    s.cos_lat = s.rho_m / rn;
    return s;
  }
  const double a = earth.radius_m, f = earth.flattening, b = a * (1.0 - f);
  const double e2 = f * (2.0 - f), ep2 = e2 / (1.0 - e2);
  const T& p = s.rho_m;
  const T& z = r(2);
  T cb = b * p, sb = a * z;  // (cos β, sin β) up to a common positive factor
  T n = sqrt(cb * cb + sb * sb);
  cb /= n;
  sb /= n;
  T num, den;
  for (int k = 0; k < 2; ++k) {
    num = z + ep2 * b * sb * sb * sb;
    den = p - e2 * a * cb * cb * cb;
    if (k == 1) break;
    cb = den;
    sb = (1.0 - f) * num;
    n = sqrt(cb * cb + sb * sb);
    cb /= n;
    sb /= n;
  }
  n = sqrt(num * num + den * den);
  s.sin_lat = num / n;
  s.cos_lat = den / n;
  s.height_m = p * s.cos_lat + z * s.sin_lat - a * sqrt(1.0 - e2 * s.sin_lat * s.sin_lat);
  return s;
}

/// Height above the surface (geodetic on the ellipsoid, |r| − Re on the sphere), m.
template <class T>
T surface_height_m(const EarthModel& earth, const Vec3<T>& r) {
  using std::sqrt;
  if (earth.is_sphere()) return sqrt(r.squaredNorm()) - earth.radius_m;
  return surface_position(earth, r).height_m;
}

/// Unit vectors up (the ellipsoid's normal through `r`), east and north at `r` on an
/// ellipsoidal Earth (flattening > 0). On the spin axis east is taken as y.
template <class T>
void geodetic_axes(const EarthModel& earth, const Vec3<T>& r, Vec3<T>& up, Vec3<T>& east, Vec3<T>& north) {
  const SurfacePosition<T> s = surface_position(earth, r);
  if (value_of(s.rho_m) > 0.0) {
    const T cl = r(0) / s.rho_m, sl = r(1) / s.rho_m;
    up = Vec3<T>(s.cos_lat * cl, s.cos_lat * sl, s.sin_lat);
    east = Vec3<T>(-sl, cl, T(0.0));
  } else {
    up = Vec3<T>(T(0.0), T(0.0), T(value_of(r(2)) >= 0.0 ? 1.0 : -1.0));
    east = Vec3<T>(T(0.0), T(1.0), T(0.0));
  }
  north = up.cross(east);
}

}  // namespace ascendo
