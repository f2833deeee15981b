#pragma once
/// \file
/// Forward-mode automatic differentiation for the optimiser, header-only so that a
/// user's templated constraint or cost gets exact derivatives without touching the
/// library.
///
///  - `Dual<N>`:  value and gradient (N directions). Jacobians.
///  - `Hyper<N>`: value, gradient and Hessian (lower triangle, packed row by row:
///                entry (i, j), j <= i, at i(i+1)/2 + j). Exact second derivatives in
///                one forward sweep; a product costs O(N²/2) instead of the O(2N²) of
///                a Dual of Duals, which is why the optimiser carries its own type.
///
/// Both expose the value as the member `a` (like ceres::Jet), so
/// `ascendo::value_of` unwraps them and every templated ascendo model accepts them.
/// Elementary functions are found by argument-dependent lookup: write
/// `using std::sin; sin(x)` in templated code. Comparisons look at values only.

#include <cmath>

#include <Eigen/Core>

namespace ascendo::opt {

template <int N>
struct Dual {
  using Grad = Eigen::Matrix<double, N, 1>;
  double a = 0.0;
  Grad v = Grad::Zero();

  Dual() = default;
  Dual(double x) : a(x) {}  // NOLINT: implicit, so that T(0.0) and mixed arithmetic work
  Dual(double x, const Grad& g) : a(x), v(g) {}
  /// The independent variable number k with value x.
  static Dual variable(double x, int k) {
    Dual d(x);
    d.v(k) = 1.0;
    return d;
  }

  Dual& operator+=(const Dual& b) { a += b.a; v += b.v; return *this; }
  Dual& operator-=(const Dual& b) { a -= b.a; v -= b.v; return *this; }
  Dual& operator*=(const Dual& b) { v = b.a * v + a * b.v; a *= b.a; return *this; }
  Dual& operator/=(const Dual& b) {
    const double q = a / b.a;
    v = (v - q * b.v) / b.a;
    a = q;
    return *this;
  }
  Dual& operator+=(double b) { a += b; return *this; }
  Dual& operator-=(double b) { a -= b; return *this; }
  Dual& operator*=(double b) { a *= b; v *= b; return *this; }
  Dual& operator/=(double b) { a /= b; v /= b; return *this; }
};

template <int N>
struct Hyper {
  static constexpr int kPacked = N * (N + 1) / 2;
  using Grad = Eigen::Matrix<double, N, 1>;
  using Hess = Eigen::Matrix<double, kPacked, 1>;
  double a = 0.0;
  Grad g = Grad::Zero();
  Hess h = Hess::Zero();

  Hyper() = default;
  Hyper(double x) : a(x) {}  // NOLINT: implicit, see Dual
  static Hyper variable(double x, int k) {
    Hyper d(x);
    d.g(k) = 1.0;
    return d;
  }
  /// Second derivative ∂²/∂x_i∂x_j (any order of i, j).
  double hessian(int i, int j) const {
    return i >= j ? h(i * (i + 1) / 2 + j) : h(j * (j + 1) / 2 + i);
  }

  /// h += c (p qᵀ + q pᵀ) on the packed lower triangle.
  static void add_sym_outer(Hess& hh, double c, const Grad& p, const Grad& q) {
    int k = 0;
    for (int i = 0; i < N; ++i) {
      const double pi = c * p(i), qi = c * q(i);
      for (int j = 0; j <= i; ++j, ++k) hh(k) += pi * q(j) + qi * p(j);
    }
  }
  /// h += c p pᵀ on the packed lower triangle.
  static void add_outer(Hess& hh, double c, const Grad& p) {
    int k = 0;
    for (int i = 0; i < N; ++i) {
      const double pi = c * p(i);
      for (int j = 0; j <= i; ++j, ++k) hh(k) += pi * p(j);
    }
  }

  Hyper& operator+=(const Hyper& b) { a += b.a; g += b.g; h += b.h; return *this; }
  Hyper& operator-=(const Hyper& b) { a -= b.a; g -= b.g; h -= b.h; return *this; }
  Hyper& operator*=(const Hyper& b) {
    h = b.a * h + a * b.h;
    add_sym_outer(h, 1.0, g, b.g);
    g = b.a * g + a * b.g;
    a *= b.a;
    return *this;
  }
  Hyper& operator/=(const Hyper& b);
  Hyper& operator+=(double b) { a += b; return *this; }
  Hyper& operator-=(double b) { a -= b; return *this; }
  Hyper& operator*=(double b) { a *= b; g *= b; h *= b; return *this; }
  Hyper& operator/=(double b) { return *this *= (1.0 / b); }
};

// ---- chain rules -------------------------------------------------------------

/// f(x) from f(a), f'(a) (and f''(a) for Hyper).
template <int N>
Dual<N> chain(const Dual<N>& x, double f, double df, double /*d2f*/) {
  return Dual<N>(f, df * x.v);
}
template <int N>
Hyper<N> chain(const Hyper<N>& x, double f, double df, double d2f) {
  Hyper<N> r;
  r.a = f;
  r.g = df * x.g;
  r.h = df * x.h;
  Hyper<N>::add_outer(r.h, d2f, x.g);
  return r;
}
/// f(x, y) from its value, first and second partial derivatives.
template <int N>
Dual<N> chain2(const Dual<N>& x, const Dual<N>& y, double f, double fx, double fy, double,
               double, double) {
  return Dual<N>(f, fx * x.v + fy * y.v);
}
template <int N>
Hyper<N> chain2(const Hyper<N>& x, const Hyper<N>& y, double f, double fx, double fy,
                double fxx, double fxy, double fyy) {
  Hyper<N> r;
  r.a = f;
  r.g = fx * x.g + fy * y.g;
  r.h = fx * x.h + fy * y.h;
  Hyper<N>::add_outer(r.h, fxx, x.g);
  Hyper<N>::add_outer(r.h, fyy, y.g);
  Hyper<N>::add_sym_outer(r.h, fxy, x.g, y.g);
  return r;
}

template <int N>
Hyper<N>& Hyper<N>::operator/=(const Hyper<N>& b) {
  const double ib = 1.0 / b.a;
  return *this *= chain(b, ib, -ib * ib, 2.0 * ib * ib * ib);
}

// ---- arithmetic (both types) ---------------------------------------------------

#define ASCENDO_OPT_AD_ARITHMETIC(AD)                                                   \
  template <int N> AD<N> operator+(const AD<N>& x) { return x; }                        \
  template <int N> AD<N> operator-(AD<N> x) { x *= -1.0; return x; }                    \
  template <int N> AD<N> operator+(AD<N> x, const AD<N>& y) { return x += y; }          \
  template <int N> AD<N> operator-(AD<N> x, const AD<N>& y) { return x -= y; }          \
  template <int N> AD<N> operator*(AD<N> x, const AD<N>& y) { return x *= y; }          \
  template <int N> AD<N> operator/(AD<N> x, const AD<N>& y) { return x /= y; }          \
  template <int N> AD<N> operator+(AD<N> x, double y) { return x += y; }                \
  template <int N> AD<N> operator-(AD<N> x, double y) { return x -= y; }                \
  template <int N> AD<N> operator*(AD<N> x, double y) { return x *= y; }                \
  template <int N> AD<N> operator/(AD<N> x, double y) { return x /= y; }                \
  template <int N> AD<N> operator+(double y, AD<N> x) { return x += y; }                \
  template <int N> AD<N> operator-(double y, const AD<N>& x) { return (-x) += y; }      \
  template <int N> AD<N> operator*(double y, AD<N> x) { return x *= y; }                \
  template <int N> AD<N> operator/(double y, const AD<N>& x) {                          \
    const double ix = 1.0 / x.a;                                                        \
    return chain(x, y * ix, -y * ix * ix, 2.0 * y * ix * ix * ix);                      \
  }                                                                                     \
  template <int N> bool operator<(const AD<N>& x, const AD<N>& y) { return x.a < y.a; } \
  template <int N> bool operator>(const AD<N>& x, const AD<N>& y) { return x.a > y.a; } \
  template <int N> bool operator<=(const AD<N>& x, const AD<N>& y) { return x.a <= y.a; } \
  template <int N> bool operator>=(const AD<N>& x, const AD<N>& y) { return x.a >= y.a; } \
  template <int N> bool operator==(const AD<N>& x, const AD<N>& y) { return x.a == y.a; } \
  template <int N> bool operator!=(const AD<N>& x, const AD<N>& y) { return x.a != y.a; } \
  template <int N> bool operator<(const AD<N>& x, double y) { return x.a < y; }          \
  template <int N> bool operator>(const AD<N>& x, double y) { return x.a > y; }          \
  template <int N> bool operator<(double y, const AD<N>& x) { return y < x.a; }          \
  template <int N> bool operator>(double y, const AD<N>& x) { return y > x.a; }          \
                                                                                        \
  template <int N> AD<N> sqrt(const AD<N>& x) {                                         \
    const double s = std::sqrt(x.a);                                                    \
    return chain(x, s, 0.5 / s, -0.25 / (s * x.a));                                     \
  }                                                                                     \
  template <int N> AD<N> cbrt(const AD<N>& x) {                                         \
    const double c = std::cbrt(x.a);                                                    \
    const double d = c / (3.0 * x.a);                                                   \
    return chain(x, c, d, -2.0 * d / (3.0 * x.a));                                      \
  }                                                                                     \
  template <int N> AD<N> exp(const AD<N>& x) {                                          \
    const double e = std::exp(x.a);                                                     \
    return chain(x, e, e, e);                                                           \
  }                                                                                     \
  template <int N> AD<N> log(const AD<N>& x) {                                          \
    return chain(x, std::log(x.a), 1.0 / x.a, -1.0 / (x.a * x.a));                      \
  }                                                                                     \
  template <int N> AD<N> log10(const AD<N>& x) { return log(x) * (1.0 / std::log(10.0)); } \
  template <int N> AD<N> sin(const AD<N>& x) {                                          \
    const double s = std::sin(x.a);                                                     \
    return chain(x, s, std::cos(x.a), -s);                                              \
  }                                                                                     \
  template <int N> AD<N> cos(const AD<N>& x) {                                          \
    const double c = std::cos(x.a);                                                     \
    return chain(x, c, -std::sin(x.a), -c);                                             \
  }                                                                                     \
  template <int N> AD<N> tan(const AD<N>& x) {                                          \
    const double t = std::tan(x.a);                                                     \
    const double d = 1.0 + t * t;                                                       \
    return chain(x, t, d, 2.0 * t * d);                                                 \
  }                                                                                     \
  template <int N> AD<N> asin(const AD<N>& x) {                                         \
    const double q = 1.0 - x.a * x.a;                                                   \
    const double d = 1.0 / std::sqrt(q);                                                \
    return chain(x, std::asin(x.a), d, x.a * d / q);                                    \
  }                                                                                     \
  template <int N> AD<N> acos(const AD<N>& x) {                                         \
    const double q = 1.0 - x.a * x.a;                                                   \
    const double d = 1.0 / std::sqrt(q);                                                \
    return chain(x, std::acos(x.a), -d, -x.a * d / q);                                  \
  }                                                                                     \
  template <int N> AD<N> atan(const AD<N>& x) {                                         \
    const double d = 1.0 / (1.0 + x.a * x.a);                                           \
    return chain(x, std::atan(x.a), d, -2.0 * x.a * d * d);                             \
  }                                                                                     \
  template <int N> AD<N> sinh(const AD<N>& x) {                                         \
    const double s = std::sinh(x.a);                                                    \
    return chain(x, s, std::cosh(x.a), s);                                              \
  }                                                                                     \
  template <int N> AD<N> cosh(const AD<N>& x) {                                         \
    const double c = std::cosh(x.a);                                                    \
    return chain(x, c, std::sinh(x.a), c);                                              \
  }                                                                                     \
  template <int N> AD<N> tanh(const AD<N>& x) {                                         \
    const double t = std::tanh(x.a);                                                    \
    const double d = 1.0 - t * t;                                                       \
    return chain(x, t, d, -2.0 * t * d);                                                \
  }                                                                                     \
  template <int N> AD<N> abs(const AD<N>& x) { return x.a < 0.0 ? -x : x; }             \
  template <int N> AD<N> fabs(const AD<N>& x) { return abs(x); }                        \
  template <int N> AD<N> pow(const AD<N>& x, double p) {                                \
    const double f = std::pow(x.a, p);                                                  \
    const double d = p * std::pow(x.a, p - 1.0);                                        \
    const double d2 = p * (p - 1.0) * std::pow(x.a, p - 2.0);                           \
    return chain(x, f, d, d2);                                                          \
  }                                                                                     \
  template <int N> AD<N> pow(double b, const AD<N>& x) {                                \
    const double f = std::pow(b, x.a), l = std::log(b);                                 \
    return chain(x, f, f * l, f * l * l);                                               \
  }                                                                                     \
  template <int N> AD<N> pow(const AD<N>& x, const AD<N>& y) { return exp(y * log(x)); } \
  template <int N> AD<N> atan2(const AD<N>& y, const AD<N>& x) {                        \
    const double r2 = x.a * x.a + y.a * y.a, r4 = r2 * r2;                              \
    return chain2(y, x, std::atan2(y.a, x.a), x.a / r2, -y.a / r2,                      \
                  -2.0 * x.a * y.a / r4, (y.a * y.a - x.a * x.a) / r4,                  \
                  2.0 * x.a * y.a / r4);                                                \
  }                                                                                     \
  template <int N> AD<N> hypot(const AD<N>& x, const AD<N>& y) { return sqrt(x * x + y * y); } \
  template <int N> AD<N> fmax(const AD<N>& x, const AD<N>& y) { return x.a >= y.a ? x : y; } \
  template <int N> AD<N> fmin(const AD<N>& x, const AD<N>& y) { return x.a <= y.a ? x : y; } \
  template <int N> bool isfinite(const AD<N>& x) { return std::isfinite(x.a); }

ASCENDO_OPT_AD_ARITHMETIC(Dual)
ASCENDO_OPT_AD_ARITHMETIC(Hyper)
#undef ASCENDO_OPT_AD_ARITHMETIC

}  // namespace ascendo::opt

namespace Eigen {
/// Lets Eigen matrices hold the optimiser's AD scalars (norms, dot products, ...).
template <int N>
struct NumTraits<ascendo::opt::Dual<N>> : NumTraits<double> {
  using Real = ascendo::opt::Dual<N>;
  using NonInteger = ascendo::opt::Dual<N>;
  using Nested = ascendo::opt::Dual<N>;
  using Literal = ascendo::opt::Dual<N>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 1, AddCost = 1 + N, MulCost = 1 + 2 * N };
};
template <int N>
struct NumTraits<ascendo::opt::Hyper<N>> : NumTraits<double> {
  using Real = ascendo::opt::Hyper<N>;
  using NonInteger = ascendo::opt::Hyper<N>;
  using Nested = ascendo::opt::Hyper<N>;
  using Literal = ascendo::opt::Hyper<N>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 1, AddCost = 1 + N + N * (N + 1) / 2, MulCost = 1 + N * (N + 1) * 2 };
};
}  // namespace Eigen
