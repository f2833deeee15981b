#pragma once
/// \file
/// Gravity of an oblate Earth truncated at J2 (paper Eq. 5–7).
///
/// Potential (positive convention), with φ the geocentric latitude:
///   U(r, φ) = (μ/r) [1 − (J2/2)(Re/r)² (3 sin²φ − 1)]
/// Its gradient gives the paper's two components:
///   g_r = −∂U/∂r magnitude inward = (μ/r²)[1 − 1.5 J2 (Re/r)² (3 sin²φ − 1)]
///   g_N = (1/r) ∂U/∂φ             = −3 (μ/r²) J2 (Re/r)² sin φ cos φ
/// g_N is the signed northward component; it points towards the equator.
/// The Cartesian form is the same field written in a frame whose z axis is the
/// spin axis (Earth-fixed or inertial alike, since the field is axisymmetric).
/// Setting EarthModel::j2 = 0 gives the point-mass field.
///
/// EarthModel::j3 and j4 (0 unless set, e.g. by EarthModel::wgs84()) add the next
/// zonal terms to the Cartesian field only, with s = z/r and the Legendre polynomials
///   U3 = −(μ/r) J3 (Re/r)³ P3(s),  P3 = (5s³ − 3s)/2,
///   U4 = −(μ/r) J4 (Re/r)⁴ P4(s),  P4 = (35s⁴ − 30s² + 3)/8;
/// their gradient (Vallado, Fundamentals of Astrodynamics, 4th ed., Sect. 8.6.1) is
/// added after the J2 field, so an Earth without them computes exactly what it did.

#include <cmath>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/types.hpp"

namespace ascendo {

/// Gravity in the local spherical frame: inward radial and signed northward parts.
template <class T>
struct GravityLocal {
  T radial_inward_mps2;  ///< g_r, positive towards the centre
  T north_mps2;          ///< g_N, positive towards north
};

/// J2 gravity at geocentric radius r and latitude φ (paper Eq. 6–7).
template <class T>
GravityLocal<T> gravity_local(const EarthModel& earth, const T& r_m, const T& latitude_rad) {
  using std::cos;
  using std::sin;
  const T s = sin(latitude_rad);
  const T c = cos(latitude_rad);
  const T mu_r2 = earth.mu_m3ps2 / (r_m * r_m);
  const T k = earth.j2 * (earth.radius_m / r_m) * (earth.radius_m / r_m);
  return {mu_r2 * (1.0 - 1.5 * k * (3.0 * s * s - 1.0)), -3.0 * mu_r2 * k * s * c};
}

/// Gravity potential U (positive, so that g = ∇U) at radius r and latitude φ.
template <class T>
T gravity_potential(const EarthModel& earth, const T& r_m, const T& latitude_rad) {
  using std::sin;
  const T s = sin(latitude_rad);
  const T k = earth.j2 * (earth.radius_m / r_m) * (earth.radius_m / r_m);
  return earth.mu_m3ps2 / r_m * (1.0 - 0.5 * k * (3.0 * s * s - 1.0));
}

/// The J3 and J4 part of the gravitational acceleration at `p`, m/s².
template <class T>
Vec3<T> zonal_j3_j4_cartesian(const EarthModel& earth, const Vec3<T>& p) {
  using std::sqrt;
  const T r2 = p.squaredNorm();
  const T r = sqrt(r2);
  const T s = p(2) / r, s2 = s * s;
  const T mu_r2 = earth.mu_m3ps2 / r2;
  const T q = earth.radius_m / r;
  // Components along r̂ and along ẑ: g = A r̂ + B ẑ, from U = (μ/r) Σ −Jn qⁿ Pn(s).
  const T k3 = earth.j3 * q * q * q, k4 = earth.j4 * q * q * q * q;
  const T A = mu_r2 * (k3 * 2.5 * (7.0 * s2 * s - 3.0 * s) + k4 * (0.625 * (63.0 * s2 * s2 - 42.0 * s2 + 3.0)));
  const T B = -mu_r2 * (k3 * 1.5 * (5.0 * s2 - 1.0) + k4 * (2.5 * s * (7.0 * s2 - 3.0)));
  const Vec3<T> u = p / r;
  return Vec3<T>(A * u(0), A * u(1), A * u(2) + B);
}

/// J2 gravitational acceleration at position `p` (z along the spin axis), m/s².
template <class T>
Vec3<T> gravity_cartesian(const EarthModel& earth, const Vec3<T>& p) {
  using std::sqrt;
  const T r2 = p.squaredNorm();
  const T r = sqrt(r2);
  const T mu_r3 = earth.mu_m3ps2 / (r2 * r);
  const T z2_r2 = p(2) * p(2) / r2;
  const T k = 1.5 * earth.j2 * earth.radius_m * earth.radius_m / r2;
  const T fxy = -mu_r3 * (1.0 + k * (1.0 - 5.0 * z2_r2));
  const T fz = -mu_r3 * (1.0 + k * (3.0 - 5.0 * z2_r2));
  Vec3<T> g(fxy * p(0), fxy * p(1), fz * p(2));
  if (earth.j3 != 0.0 || earth.j4 != 0.0) g += zonal_j3_j4_cartesian(earth, p);
  return g;
}

/// Gravity potential U (positive) at Cartesian position `p`.
template <class T>
T gravity_potential_cartesian(const EarthModel& earth, const Vec3<T>& p) {
  using std::sqrt;
  const T r = sqrt(p.squaredNorm());
  const T s = p(2) / r;
  const T k = earth.j2 * (earth.radius_m / r) * (earth.radius_m / r);
  T u = earth.mu_m3ps2 / r * (1.0 - 0.5 * k * (3.0 * s * s - 1.0));
  if (earth.j3 != 0.0 || earth.j4 != 0.0) {
    const T q = earth.radius_m / r;
    const T p3 = 0.5 * (5.0 * s * s * s - 3.0 * s), p4 = 0.125 * (35.0 * s * s * s * s - 30.0 * s * s + 3.0);
    u -= earth.mu_m3ps2 / r * (earth.j3 * q * q * q * p3 + earth.j4 * q * q * q * q * p4);
  }
  return u;
}

}  // namespace ascendo
