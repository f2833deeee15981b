#pragma once
/// \file
/// Clamped cubic B-spline, evaluated on any scalar type.
///
/// The spline is defined by strictly increasing breakpoints b_0 < ... < b_m and
/// n = m + 3 coefficients on the clamped knot vector
///     t = (b_0, b_0, b_0, b_0, b_1, ..., b_{m-1}, b_m, b_m, b_m, b_m),
/// so s(b_0) = c_0 and s(b_m) = c_{n-1}. Inside [b_0, b_m] it is a cubic polynomial on
/// each [b_k, b_{k+1}] and twice continuously differentiable across every interior
/// breakpoint (single knots), whatever the coefficients.
///
/// Evaluation picks the knot span from ascendo::value_of(x) and evaluates that span's
/// cubic in T, in the local power form s = a0 + a1 t + a2 t^2 + a3 t^3 with
/// t = x - b_k (a Horner scheme, no divisions): a ceres::Jet or Eigen::AutoDiffScalar
/// argument, nested or not, gets the exact derivatives of the local cubic, and
/// nothing is allocated. The power-form coefficients are computed once, at
/// construction, from the B-spline's value and derivatives at each span's left end.
///
/// Outside [b_0, b_m] the spline continues as the straight line tangent at the end
/// (value and first derivative continuous). That continuation is C2 exactly when the
/// spline's second derivative vanishes at that end; every spline that ascendo's fits
/// produce is built that way ("natural" or "flat" ends, see fit/spline_fit.hpp), so
/// the fitted models are C2 on the whole real line.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/core/scalar.hpp"

namespace ascendo {

namespace detail {
/// The double v as a constant of scalar type T, also for nested AD types such as
/// ceres::Jet<ceres::Jet<double, N>, M>, which do not mix with double directly
/// (second derivatives for an optimiser's Hessian). Templated code that must work on
/// nested Jets writes its constants as lift<T>(v) and does all arithmetic in T.
template <class T>
T lift(double v) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<T>(v);
  } else if constexpr (has_member_a<T>::value) {
    using Inner = std::decay_t<decltype(std::declval<const T&>().a)>;
    return T(lift<Inner>(v));
  } else {
    return T(v);
  }
}
}  // namespace detail

class CubicBSpline {
 public:
  static constexpr int kDegree = 3;

  /// An empty spline: only assignable; evaluating it is an internal error.
  CubicBSpline() = default;

  /// Validates the definition; `source` names where it came from for error messages.
  /// Throws InputError when the breakpoints are fewer than 2, not finite or not
  /// strictly increasing, or when the coefficient count is not breakpoints + 2 or a
  /// coefficient is not finite.
  CubicBSpline(std::vector<double> breakpoints, std::vector<double> coefficients,
               const std::string& source = "CubicBSpline")
      : breaks_(std::move(breakpoints)), coef_(std::move(coefficients)) {
    if (breaks_.size() < 2) {
      throw InputError(source, "breakpoints",
                       "a cubic B-spline needs at least 2 breakpoints, got " +
                           std::to_string(breaks_.size()));
    }
    for (std::size_t k = 0; k < breaks_.size(); ++k) {
      if (!std::isfinite(breaks_[k])) {
        throw InputError(source, "breakpoints[" + std::to_string(k) + "]",
                         "breakpoint is not finite");
      }
      if (k > 0 && !(breaks_[k] > breaks_[k - 1])) {
        throw InputError(source, "breakpoints[" + std::to_string(k) + "]",
                         "breakpoints must increase strictly");
      }
    }
    if (coef_.size() != breaks_.size() + 2) {
      throw InputError(source, "coefficients",
                       "expected " + std::to_string(breaks_.size() + 2) +
                           " coefficients (breakpoints + 2), got " +
                           std::to_string(coef_.size()));
    }
    for (std::size_t i = 0; i < coef_.size(); ++i) {
      if (!std::isfinite(coef_[i])) {
        throw InputError(source, "coefficients[" + std::to_string(i) + "]",
                         "coefficient is not finite");
      }
    }
    const std::size_t m = breaks_.size() - 1;
    knots_.assign(m + 7, 0.0);
    for (int i = 0; i < 3; ++i) {
      knots_[i] = breaks_.front();
      knots_[m + 4 + i] = breaks_.back();
    }
    for (std::size_t k = 0; k <= m; ++k) knots_[k + 3] = breaks_[k];
    const std::size_t n = coef_.size();
    slope_lo_ = 3.0 * (coef_[1] - coef_[0]) / (breaks_[1] - breaks_[0]);
    slope_hi_ = 3.0 * (coef_[n - 1] - coef_[n - 2]) / (breaks_[m] - breaks_[m - 1]);
    // Local power form of every span: value, slope, curvature at b_k from the span's
    // basis, and the (constant) third derivative from the curvature at both ends.
    poly_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      const int mu = static_cast<int>(k) + 3;
      std::array<std::array<double, 4>, 3> d0, d1;
      basis_derivatives(mu, breaks_[k], d0);
      basis_derivatives(mu, breaks_[k + 1], d1);
      double v = 0.0, s1 = 0.0, s2a = 0.0, s2b = 0.0;
      for (int j = 0; j < 4; ++j) {
        const double c = coef_[k + j];
        v += d0[0][j] * c;
        s1 += d0[1][j] * c;
        s2a += d0[2][j] * c;
        s2b += d1[2][j] * c;
      }
      const double h = breaks_[k + 1] - breaks_[k];
      poly_[k] = {v, s1, 0.5 * s2a, (s2b - s2a) / (6.0 * h)};
    }
  }

  bool empty() const { return coef_.empty(); }
  double lower() const { return breaks_.front(); }
  double upper() const { return breaks_.back(); }
  const std::vector<double>& breakpoints() const { return breaks_; }
  const std::vector<double>& coefficients() const { return coef_; }

  /// s(x); tangent-line continuation outside [lower(), upper()].
  template <class T>
  T operator()(const T& x) const {
    ASCENDO_CHECK(!coef_.empty(), "evaluating an empty CubicBSpline");
    const double xv = value_of(x);
    if (xv < breaks_.front() || xv > breaks_.back()) return outside(x);
    return in_span(interval(xv), x);
  }

  /// Index k of the breakpoint interval [b_k, b_{k+1}] that holds x (clamped to the
  /// first and last interval). Splines that share breakpoints can share it.
  std::size_t interval(double x) const { return static_cast<std::size_t>(span(x) - 3); }

  /// s(x) from interval k's cubic; the caller guarantees k == interval(value_of(x))
  /// and lower() <= value_of(x) <= upper().
  template <class T>
  T in_span(std::size_t k, const T& x) const {
    using detail::lift;
    const std::array<double, 4>& a = poly_[k];
    const T t = x - lift<T>(breaks_[k]);
    return ((lift<T>(a[3]) * t + lift<T>(a[2])) * t + lift<T>(a[1])) * t + lift<T>(a[0]);
  }

  /// The tangent-line continuation outside [lower(), upper()] (C2 for natural or flat
  /// ends); the caller guarantees value_of(x) lies outside.
  template <class T>
  T outside(const T& x) const {
    using detail::lift;
    if (value_of(x) < breaks_.front()) {
      return lift<T>(coef_.front()) + lift<T>(slope_lo_) * (x - lift<T>(breaks_.front()));
    }
    return lift<T>(coef_.back()) + lift<T>(slope_hi_) * (x - lift<T>(breaks_.back()));
  }

  /// Value, first and second derivative in double (tangent-line continuation outside).
  std::array<double, 3> derivatives(double x) const {
    ASCENDO_CHECK(!coef_.empty(), "evaluating an empty CubicBSpline");
    if (x < breaks_.front()) {
      return {coef_.front() + slope_lo_ * (x - breaks_.front()), slope_lo_, 0.0};
    }
    if (x > breaks_.back()) {
      return {coef_.back() + slope_hi_ * (x - breaks_.back()), slope_hi_, 0.0};
    }
    const int mu = span(x);
    std::array<std::array<double, 4>, 3> d;
    basis_derivatives(mu, x, d);
    std::array<double, 3> out{0.0, 0.0, 0.0};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 4; ++j) out[k] += d[k][j] * coef_[mu - 3 + j];
    return out;
  }

  /// One row of the collocation matrix at x in [lower(), upper()]: the index of the
  /// first non-zero basis function and the 4 values of the basis functions (order 0),
  /// their first (1) or second (2) derivatives. Used by the fitting code.
  struct BasisRow {
    int first = 0;
    std::array<double, 4> w{};
  };
  BasisRow basis_row(double x, int order) const {
    ASCENDO_CHECK(!coef_.empty(), "basis of an empty CubicBSpline");
    ASCENDO_CHECK(order >= 0 && order <= 2, "basis_row: order must be 0, 1 or 2");
    const double xc = std::clamp(x, breaks_.front(), breaks_.back());
    const int mu = span(xc);
    std::array<std::array<double, 4>, 3> d;
    basis_derivatives(mu, xc, d);
    return BasisRow{mu - 3, d[order]};
  }

 private:
  // Knot index mu with t[mu] <= x < t[mu+1] (the last span for x == upper()).
  int span(double x) const {
    const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), x);
    int k = static_cast<int>(it - breaks_.begin()) - 1;
    k = std::clamp(k, 0, static_cast<int>(breaks_.size()) - 2);
    return k + 3;
  }

  // Basis functions and their first two derivatives on span mu (double).
  void basis_derivatives(int mu, double x, std::array<std::array<double, 4>, 3>& ders) const {
    constexpr int p = kDegree;
    double ndu[p + 1][p + 1];
    double left[p + 1], right[p + 1];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
      left[j] = x - knots_[mu + 1 - j];
      right[j] = knots_[mu + j] - x;
      double saved = 0.0;
      for (int r = 0; r < j; ++r) {
        ndu[j][r] = right[r + 1] + left[j - r];  // knot differences (lower triangle)
        const double temp = ndu[r][j - 1] / ndu[j][r];
        ndu[r][j] = saved + right[r + 1] * temp;  // basis values (upper triangle)
        saved = left[j - r] * temp;
      }
      ndu[j][j] = saved;
    }
    for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
    // Derivatives of order 1 and 2 by the recurrence on the difference tables.
    for (int r = 0; r <= p; ++r) {
      double a[2][p + 1] = {};
      int s1 = 0, s2 = 1;
      a[0][0] = 1.0;
      for (int k = 1; k <= 2; ++k) {
        double d = 0.0;
        const int rk = r - k, pk = p - k;
        if (r >= k) {
          a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
          d = a[s2][0] * ndu[rk][pk];
        }
        const int j1 = (rk >= -1) ? 1 : -rk;
        const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
        for (int j = j1; j <= j2; ++j) {
          a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
          d += a[s2][j] * ndu[rk + j][pk];
        }
        if (r <= pk) {
          a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
          d += a[s2][k] * ndu[r][pk];
        }
        ders[k][r] = d;
        std::swap(s1, s2);
      }
    }
    for (int j = 0; j <= p; ++j) {
      ders[1][j] *= p;
      ders[2][j] *= p * (p - 1);
    }
  }

  std::vector<double> breaks_;
  std::vector<double> coef_;
  std::vector<double> knots_;
  std::vector<std::array<double, 4>> poly_;  // per span: a0..a3 in t = x - b_k
  double slope_lo_ = 0.0, slope_hi_ = 0.0;
};

}  // namespace ascendo
