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
///                a Dual of Duals.
///  - `Taped<N>`: forward-over-reverse second derivatives. Each operation records
///                on a per-thread tape its first and second local partials and its
///                gradient (forward mode); one second-order adjoint sweep seeded with
///                weights w then yields the gradient and the Hessian of Σ w_i f_i
///                (`weighted_hessian`). A product costs O(N) forward and O(N)
///                backward instead of Hyper's O(N²), which makes it the faster choice
///                for the optimiser's Lagrangian Hessian (N about ten, few weighted
///                outputs).
///  - `Structural<N>`: value and the structural sparsity of the gradient and the
///                Hessian (dependency sets); evaluated once at the problem's guess,
///                it tells the transcription which derivatives are exactly zero.
///
/// Both expose the value as the member `a` (like ceres::Jet), so
/// `ascendo::value_of` unwraps them and every templated ascendo model accepts them.
/// Elementary functions are found by argument-dependent lookup: write
/// `using std::sin; sin(x)` in templated code. Comparisons look at values only.

#include <array>
#include <bitset>
#include <cmath>
#include <vector>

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

// ---- forward-over-reverse ------------------------------------------------------

/// The record of one evaluation with `Taped<N>` scalars. Node c = f(x, y) keeps its
/// parents x, y (-1: none), the first partials f_x, f_y and the second partials
/// f_xx, f_xy, f_yy, and the tape keeps every node's gradient with respect to the N
/// inputs (forward mode). Nodes are numbered in creation order, so a parent always
/// precedes its children. One tape per thread and per N; `weighted_hessian` clears
/// it, so a recording cannot nest inside another of the same N.
template <int N>
class Tape {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  struct Node {
    int p, q;
    double px, py, hxx, hxy, hyy;
  };

  static Tape& local() {
    thread_local Tape t;
    return t;
  }
  void clear() {
    nodes_.clear();
    grad_.clear();
  }
  int size() const { return static_cast<int>(nodes_.size()); }
  /// Input k: a node without parents whose gradient is the k-th unit vector.
  int input(int k) {
    const int id = open(Node{-1, -1, 0.0, 0.0, 0.0, 0.0, 0.0});  // gradient zeroed by open()
    grad(id)(k) = 1.0;
    return id;
  }
  /// c = f(x), x a node.
  int push(int x, double fx, double fxx) {
    const int id = open(Node{x, -1, fx, 0.0, fxx, 0.0, 0.0});
    grad(id) = fx * grad(x);
    return id;
  }
  /// c = f(x, y); either may be -1 (a constant operand: no node, no gradient).
  int push(int x, double fx, int y, double fy, double fxx, double fxy, double fyy) {
    if (x < 0) return y < 0 ? -1 : push(y, fy, fyy);
    if (y < 0) return push(x, fx, fxx);
    const int id = open(Node{x, y, fx, fy, fxx, fxy, fyy});
    grad(id) = fx * grad(x) + fy * grad(y);
    return id;
  }

  /// Second-order adjoint sweep. On entry `a` (size() values) holds the seeds w of
  /// φ = Σ w · nodes; on exit a[k] = ∂φ/∂node_k and rows k of `h` (size() × N)
  /// hold the gradient of a[k] with respect to the inputs; for input k, that is
  /// row k of ∇²φ.
  void sweep(std::vector<double>& a, std::vector<double>& h) const {
    h.assign(static_cast<std::size_t>(size()) * N, 0.0);
    for (int k = size() - 1; k >= 0; --k) {
      const Node& n = nodes_[k];
      if (n.p < 0) continue;
      const double A = a[k];
      const Eigen::Map<const Vec> Av(&h[static_cast<std::size_t>(k) * N]);
      if (A == 0.0 && Av.isZero(0.0)) continue;
      Eigen::Map<Vec> Bx(&h[static_cast<std::size_t>(n.p) * N]);
      a[n.p] += A * n.px;
      Bx += n.px * Av;
      if (n.q < 0) {
        if (n.hxx != 0.0) Bx += (A * n.hxx) * cgrad(n.p);
        continue;
      }
      Eigen::Map<Vec> By(&h[static_cast<std::size_t>(n.q) * N]);
      a[n.q] += A * n.py;
      By += n.py * Av;
      if (A == 0.0) continue;
      if (n.hxx != 0.0) Bx += (A * n.hxx) * cgrad(n.p);
      if (n.hxy != 0.0) {
        Bx += (A * n.hxy) * cgrad(n.q);
        By += (A * n.hxy) * cgrad(n.p);
      }
      if (n.hyy != 0.0) By += (A * n.hyy) * cgrad(n.q);
    }
  }

 private:
  Tape() {
    nodes_.reserve(1024);
    grad_.reserve(1024 * N);
  }
  int open(const Node& n) {
    nodes_.push_back(n);
    grad_.resize(grad_.size() + N);
    return size() - 1;
  }
  Eigen::Map<Vec> grad(int id) { return Eigen::Map<Vec>(&grad_[static_cast<std::size_t>(id) * N]); }
  Eigen::Map<const Vec> cgrad(int id) const {
    return Eigen::Map<const Vec>(&grad_[static_cast<std::size_t>(id) * N]);
  }

  std::vector<Node> nodes_;
  std::vector<double> grad_;  // N per node
};

/// A scalar recorded on `Tape<N>::local()`: its value `a` and its node `id`
/// (-1: a constant). Its derivatives live on the tape.
template <int N>
struct Taped {
  double a = 0.0;
  int id = -1;

  Taped() = default;
  Taped(double x) : a(x) {}  // NOLINT: implicit, see Dual

  Taped& operator+=(const Taped& b) {
    id = Tape<N>::local().push(id, 1.0, b.id, 1.0, 0.0, 0.0, 0.0);
    a += b.a;
    return *this;
  }
  Taped& operator-=(const Taped& b) {
    id = Tape<N>::local().push(id, 1.0, b.id, -1.0, 0.0, 0.0, 0.0);
    a -= b.a;
    return *this;
  }
  Taped& operator*=(const Taped& b) {
    id = Tape<N>::local().push(id, b.a, b.id, a, 0.0, 1.0, 0.0);
    a *= b.a;
    return *this;
  }
  Taped& operator/=(const Taped& b) {
    const double ib = 1.0 / b.a, q = a * ib;
    id = Tape<N>::local().push(id, ib, b.id, -q * ib, 0.0, -ib * ib, 2.0 * q * ib * ib);
    a = q;
    return *this;
  }
  // Adding a constant changes no derivative: the node stays the same.
  Taped& operator+=(double b) { a += b; return *this; }
  Taped& operator-=(double b) { a -= b; return *this; }
  Taped& operator*=(double b) {
    if (id >= 0) id = Tape<N>::local().push(id, b, 0.0);
    a *= b;
    return *this;
  }
  Taped& operator/=(double b) { return *this *= (1.0 / b); }
};

template <int N>
Taped<N> chain(const Taped<N>& x, double f, double df, double d2f) {
  Taped<N> r(f);
  if (x.id >= 0) r.id = Tape<N>::local().push(x.id, df, d2f);
  return r;
}
template <int N>
Taped<N> chain2(const Taped<N>& x, const Taped<N>& y, double f, double fx, double fy,
                double fxx, double fxy, double fyy) {
  Taped<N> r(f);
  r.id = Tape<N>::local().push(x.id, fx, y.id, fy, fxx, fxy, fyy);
  return r;
}

// ---- structural sparsity ---------------------------------------------------------

/// A scalar that carries, besides its value `a`, which of the N inputs it depends on
/// (`d`) and which pairs of inputs its second derivatives may involve (`h`, a
/// symmetric pattern, row i = the columns j). The propagation is the classic one of
/// index domains and nonlinear interaction domains: sums and products by constants
/// are linear, a product x·y couples every input of x with every input of y, a
/// quotient x/y also couples y with itself, and any other elementary function f(x)
/// couples all inputs of x. Structural zeros are exact; a value that happens to be
/// zero (x·0.0) still counts, so the pattern holds on every iterate that takes the
/// same branches.
template <int N>
struct Structural {
  using Set = std::bitset<N>;
  double a = 0.0;
  Set d;
  std::array<Set, N> h{};

  Structural() = default;
  Structural(double x) : a(x) {}  // NOLINT: implicit, see Dual
  static Structural variable(double x, int k) {
    Structural s(x);
    s.d.set(static_cast<std::size_t>(k));
    return s;
  }
  /// Value v with the union of both operands' patterns (a choice between them).
  static Structural either(double v, const Structural& x, const Structural& y) {
    Structural r(v);
    r.d = x.d | y.d;
    for (int i = 0; i < N; ++i) r.h[i] = x.h[i] | y.h[i];
    return r;
  }
  /// h gains p × q and q × p.
  void couple(const Set& p, const Set& q) {
    for (int i = 0; i < N; ++i) {
      if (p.test(static_cast<std::size_t>(i))) h[i] |= q;
      if (q.test(static_cast<std::size_t>(i))) h[i] |= p;
    }
  }
  void merge(const Structural& b) {
    d |= b.d;
    for (int i = 0; i < N; ++i) h[i] |= b.h[i];
  }

  Structural& operator+=(const Structural& b) { a += b.a; merge(b); return *this; }
  Structural& operator-=(const Structural& b) { a -= b.a; merge(b); return *this; }
  Structural& operator*=(const Structural& b) {
    couple(d, b.d);
    merge(b);
    a *= b.a;
    return *this;
  }
  Structural& operator/=(const Structural& b) {
    couple(d, b.d);
    couple(b.d, b.d);
    merge(b);
    a /= b.a;
    return *this;
  }
  Structural& operator+=(double b) { a += b; return *this; }
  Structural& operator-=(double b) { a -= b; return *this; }
  Structural& operator*=(double b) { a *= b; return *this; }
  Structural& operator/=(double b) { a /= b; return *this; }
};

template <int N>
Structural<N> chain(const Structural<N>& x, double f, double, double) {
  Structural<N> r = x;
  r.a = f;
  r.couple(x.d, x.d);
  return r;
}
template <int N>
Structural<N> chain2(const Structural<N>& x, const Structural<N>& y, double f, double, double,
                     double, double, double) {
  Structural<N> r = Structural<N>::either(f, x, y);
  r.couple(r.d, r.d);
  return r;
}

// ---- arithmetic (all types) ----------------------------------------------------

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
  template <int N> bool isfinite(const AD<N>& x) { return std::isfinite(x.a); }

// fmax and fmin pick an operand by value; the structural type keeps both (below).
#define ASCENDO_OPT_AD_MINMAX(AD)                                                      \
  template <int N> AD<N> fmax(const AD<N>& x, const AD<N>& y) { return x.a >= y.a ? x : y; } \
  template <int N> AD<N> fmin(const AD<N>& x, const AD<N>& y) { return x.a <= y.a ? x : y; }

ASCENDO_OPT_AD_ARITHMETIC(Dual)
ASCENDO_OPT_AD_ARITHMETIC(Hyper)
ASCENDO_OPT_AD_ARITHMETIC(Taped)
ASCENDO_OPT_AD_ARITHMETIC(Structural)
ASCENDO_OPT_AD_MINMAX(Dual)
ASCENDO_OPT_AD_MINMAX(Hyper)
ASCENDO_OPT_AD_MINMAX(Taped)
#undef ASCENDO_OPT_AD_MINMAX
#undef ASCENDO_OPT_AD_ARITHMETIC

template <int N>
Structural<N> fmax(const Structural<N>& x, const Structural<N>& y) {
  return Structural<N>::either(x.a >= y.a ? x.a : y.a, x, y);
}
template <int N>
Structural<N> fmin(const Structural<N>& x, const Structural<N>& y) {
  return Structural<N>::either(x.a <= y.a ? x.a : y.a, x, y);
}

/// Structural sparsity of a function f: R^N -> R^NOUT: which inputs each output
/// depends on, and which pairs of inputs may have a non-zero second derivative in
/// some output (the pattern of ∇²(Σ λ_o f_o) for any multipliers λ).
template <int N, int NOUT>
struct LocalSparsity {
  std::array<std::bitset<N>, NOUT> jacobian{};  ///< row o: the inputs of output o
  std::array<std::bitset<N>, N> hessian{};      ///< symmetric: row i, column j
  void merge(const LocalSparsity& o) {
    for (int k = 0; k < NOUT; ++k) jacobian[k] |= o.jacobian[k];
    for (int i = 0; i < N; ++i) hessian[i] |= o.hessian[i];
  }
  /// Every entry (the pattern of a dense block).
  static LocalSparsity dense() {
    LocalSparsity s;
    for (auto& r : s.jacobian) r.set();
    for (auto& r : s.hessian) r.set();
    return s;
  }
};

/// Adds to `s` the structural sparsity of `f(const Structural<N>* y,
/// Structural<N>* out)` evaluated at y: branches follow the values at y, every
/// operation on the path taken counts as structurally non-zero (a product by the
/// constant 0.0 included). Call it at several points and merge to cover branches.
template <int N, int NOUT, class F>
void add_structural_sparsity(const double* y, const F& f, LocalSparsity<N, NOUT>& s) {
  Structural<N> in[N], out[NOUT];
  for (int k = 0; k < N; ++k) in[k] = Structural<N>::variable(y[k], k);
  f(static_cast<const Structural<N>*>(in), static_cast<Structural<N>*>(out));
  for (int o = 0; o < NOUT; ++o) {
    s.jacobian[o] |= out[o].d;
    for (int i = 0; i < N; ++i) s.hessian[i] |= out[o].h[i];
  }
}

/// Gradient and Hessian of φ(y) = Σ_i w_i f_i(y) by forward-over-reverse, where
/// `f(const Taped<N>* y, Taped<N>* out)` writes NOUT outputs. `grad` gets N values,
/// `hess` the packed lower triangle (Hyper's order, N(N+1)/2 values). Outputs that
/// are constants or the inputs themselves are fine.
template <int N, int NOUT, class F>
void weighted_hessian(const double* y, const double* w, const F& f, double* grad,
                      double* hess) {
  Tape<N>& tape = Tape<N>::local();
  tape.clear();
  Taped<N> in[N], out[NOUT];
  for (int k = 0; k < N; ++k) {
    in[k].a = y[k];
    in[k].id = tape.input(k);
  }
  f(static_cast<const Taped<N>*>(in), static_cast<Taped<N>*>(out));
  thread_local std::vector<double> a, h;
  a.assign(static_cast<std::size_t>(tape.size()), 0.0);
  for (int i = 0; i < NOUT; ++i)
    if (out[i].id >= 0) a[out[i].id] += w[i];
  tape.sweep(a, h);
  int k = 0;
  for (int i = 0; i < N; ++i) {
    grad[i] = a[i];
    for (int j = 0; j <= i; ++j, ++k) hess[k] = 0.5 * (h[i * N + j] + h[j * N + i]);
  }
}

}  // namespace ascendo::opt

namespace Eigen {
namespace internal_ascendo {
/// Eigen's description of an AD scalar S: real, signed, with the given costs.
template <class S, int Add, int Mul>
struct AdNumTraits : NumTraits<double> {
  using Real = S;
  using NonInteger = S;
  using Nested = S;
  using Literal = S;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 1, AddCost = Add, MulCost = Mul };
};
}  // namespace internal_ascendo
/// Lets Eigen matrices hold the optimiser's AD scalars (norms, dot products, ...).
template <int N>
struct NumTraits<ascendo::opt::Dual<N>>
    : internal_ascendo::AdNumTraits<ascendo::opt::Dual<N>, 1 + N, 1 + 2 * N> {};
template <int N>
struct NumTraits<ascendo::opt::Taped<N>>
    : internal_ascendo::AdNumTraits<ascendo::opt::Taped<N>, 2 + N, 2 + 2 * N> {};
template <int N>
struct NumTraits<ascendo::opt::Structural<N>>
    : internal_ascendo::AdNumTraits<ascendo::opt::Structural<N>, 1 + N, 1 + N * N> {};
template <int N>
struct NumTraits<ascendo::opt::Hyper<N>>
    : internal_ascendo::AdNumTraits<ascendo::opt::Hyper<N>, 1 + N + N * (N + 1) / 2,
                                    1 + N * (N + 1) * 2> {};
}  // namespace Eigen
