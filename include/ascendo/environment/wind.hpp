#pragma once
/// \file
/// A horizontal wind that depends on altitude: east and north components (the
/// velocity of the air over the ground, "towards", m/s) at tabulated altitudes.
///
/// Between two nodes each component follows the quintic smoothstep
///     w(h) = w_k + (w_{k+1} − w_k) s(τ),  s(τ) = τ³ (10 − 15 τ + 6 τ²),  τ = (h − h_k)/(h_{k+1} − h_k),
/// which passes through the nodes, stays between the two node values (no overshoot)
/// and has zero first and second derivatives at every node, so the profile is C2 in
/// altitude everywhere, also where it is held constant below the first and above the
/// last node. Ipopt's second derivatives are then continuous, and the simulator and
/// the optimiser evaluate this one function (the shear is zero at the nodes and
/// 15/8 of the secant half-way between them: tabulate a profile densely where its
/// shear matters).
///
/// `scale` multiplies the whole profile and `rotation_deg` turns it clockwise seen
/// from above (from north towards east: a wind blowing north turned by 90° blows
/// east), so dispersions can scale and rotate one measured profile. The components
/// are evaluated in T (intervals chosen from value_of(h)), so AD scalars get the
/// exact derivatives of the local polynomial.

#include <cmath>
#include <string>
#include <vector>

#include "ascendo/core/bspline.hpp"
#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/core/scalar.hpp"

namespace ascendo {

struct WindProfile {
  std::string source;                ///< where it came from, for messages
  std::vector<double> altitude_m;    ///< strictly increasing
  std::vector<double> east_mps;      ///< towards the east
  std::vector<double> north_mps;     ///< towards the north
  double scale = 1.0;                ///< multiplies both components
  double rotation_deg = 0.0;         ///< clockwise (north towards east) rotation of the wind vector

  /// Throws InputError(source, key, ...) for an empty profile, columns of different
  /// lengths, altitudes not finite or not strictly increasing, components that are
  /// not finite or faster than kMaxSpeedMps, a scale outside [0, 100] or a rotation
  /// outside [−360, 360] degrees.
  void validate() const {
    const std::size_t n = altitude_m.size();
    if (n == 0) throw InputError(source, "altitude_m", "a wind profile needs at least one altitude");
    if (east_mps.size() != n || north_mps.size() != n)
      throw InputError(source, east_mps.size() != n ? "east_mps" : "north_mps",
                       "needs one value per altitude (" + std::to_string(n) + ")");
    for (std::size_t k = 0; k < n; ++k) {
      const std::string i = "[" + std::to_string(k) + "]";
      if (!std::isfinite(altitude_m[k]) || std::fabs(altitude_m[k]) > 1e6)
        throw InputError(source, "altitude_m" + i, "must be finite and within 1000 km of the surface");
      if (k > 0 && !(altitude_m[k] > altitude_m[k - 1]))
        throw InputError(source, "altitude_m" + i, "altitudes must increase strictly, got " +
                                                        number_text(altitude_m[k]) + " after " +
                                                        number_text(altitude_m[k - 1]));
      if (!(std::fabs(east_mps[k]) <= kMaxSpeedMps))
        throw InputError(source, "east_mps" + i, "must be finite and at most " + number_text(kMaxSpeedMps) + " m/s in magnitude");
      if (!(std::fabs(north_mps[k]) <= kMaxSpeedMps))
        throw InputError(source, "north_mps" + i, "must be finite and at most " + number_text(kMaxSpeedMps) + " m/s in magnitude");
    }
    if (!(scale >= 0.0 && scale <= 100.0))
      throw InputError(source, "scale", "must lie in [0, 100], got " + number_text(scale));
    if (!(rotation_deg >= -360.0 && rotation_deg <= 360.0))
      throw InputError(source, "rotation_deg", "must lie in [-360, 360] deg, got " + number_text(rotation_deg));
  }

  /// No wind at any altitude: a zero scale or every component zero.
  bool calm() const {
    if (scale == 0.0) return true;
    for (std::size_t k = 0; k < east_mps.size() && k < north_mps.size(); ++k)
      if (east_mps[k] != 0.0 || north_mps[k] != 0.0) return false;
    return true;
  }

  /// East and north components at altitude h, after the scale and the rotation.
  template <class T>
  void east_north(const T& altitude_m_at, T& east, T& north) const {
    ASCENDO_CHECK(!altitude_m.empty(), "evaluating an empty wind profile");
    const T e = component(east_mps, altitude_m_at), n = component(north_mps, altitude_m_at);
    const double psi = rotation_deg * kRadPerDeg;
    const double c = scale * std::cos(psi), s = scale * std::sin(psi);
    using detail::lift;
    east = lift<T>(c) * e + lift<T>(s) * n;
    north = lift<T>(c) * n - lift<T>(s) * e;
  }

  /// Beyond this a "wind" is an input error (the jet stream peaks near 100 m/s).
  static constexpr double kMaxSpeedMps = 300.0;

 private:
  template <class T>
  T component(const std::vector<double>& w, const T& h) const {
    using detail::lift;
    const double hv = value_of(h);
    const std::size_t n = altitude_m.size();
    // The held ends: the value with zero derivatives shaped like h's.
    if (n == 1 || !(hv > altitude_m.front())) return h * lift<T>(0.0) + lift<T>(w.front());
    if (hv >= altitude_m.back()) return h * lift<T>(0.0) + lift<T>(w.back());
    std::size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (altitude_m[mid] <= hv) lo = mid; else hi = mid;
    }
    const T tau = (h - lift<T>(altitude_m[lo])) / lift<T>(altitude_m[lo + 1] - altitude_m[lo]);
    const T s = tau * tau * tau * (lift<T>(10.0) + tau * (lift<T>(-15.0) + lift<T>(6.0) * tau));
    return lift<T>(w[lo]) + lift<T>(w[lo + 1] - w[lo]) * s;
  }
};

}  // namespace ascendo
