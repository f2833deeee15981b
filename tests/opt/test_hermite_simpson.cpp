// The Hermite–Simpson defects and the Simpson cost quadrature against closed-form
// integrals. On a segment of length h the Hermite row is the error of the cubic
// Hermite interpolant at the midpoint, x(m) − H(m) = h⁴ x''''(ξ)/384, and the Simpson
// row the error of Simpson's rule, x(b) − x(a) − h/6 (f_a + 4 f_m + f_b) =
// −h⁵ f''''(ξ)/2880 (f = x'). So the defects of an exact trajectory vanish to
// rounding when x is cubic, the Hermite defect of a quartic is exactly h⁴ x''''/384,
// and for an exponential both defects shrink by 2⁴ and 2⁵ per halving of h. A weight
// changed consistently in the value, Jacobian and Hessian (which the
// finite-difference tests cannot see) breaks each of these.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ascendo/opt/problem.hpp"

namespace {

using namespace ascendo::opt;

constexpr double kT0 = 2.0;  // phase start, s (non-zero, so that t = t0 + tau D matters)

/// x0 = c3 t³ + c1 t + c0 (cubic), x1 = ∫ x0 dt (quartic), x2 from ẋ2 = u (control).
struct PolynomialDynamics {
  static constexpr int kStates = 3, kControls = 1, kParams = 0;
  static constexpr double c3 = 0.7, c1 = -1.3, c0 = 0.4;
  template <class T>
  void operator()(const T& t, const T* x, const T* u, const T*, T* dx) const {
    dx[0] = 3.0 * c3 * t * t + c1;
    dx[1] = x[0];
    dx[2] = u[0];
  }
  static double x0(double t) { return c3 * t * t * t + c1 * t + c0; }
  static double x1(double t) { return c3 * t * t * t * t / 4.0 + c1 * t * t / 2.0 + c0 * t; }
  static double x1_fourth_derivative() { return 6.0 * c3; }
};

/// x' = λ x, x = e^{λ (t − t0)}.
struct ExponentialDynamics {
  static constexpr int kStates = 1, kControls = 1, kParams = 0;
  static constexpr double lambda = 1.5;
  template <class T>
  void operator()(const T&, const T* x, const T*, const T*, T* dx) const {
    dx[0] = lambda * x[0];
  }
};

PhaseSpec spec(int nx, int segments, double duration) {
  PhaseSpec s;
  s.segments = segments;
  s.start_time_lower_s = s.start_time_upper_s = kT0;
  s.duration_lower_s = s.duration_upper_s = duration;
  s.state_lower.assign(nx, -kInf);
  s.state_upper.assign(nx, kInf);
  s.state_scale.assign(nx, 1.0);
  s.control_lower = {-kInf};
  s.control_upper = {kInf};
  s.control_scale = {1.0};
  return s;
}

/// The decision vector with t0, D and every point set from the exact solution.
template <class State, class Control>
std::vector<double> exact_point_values(const Problem& p, double duration, State state,
                                       Control control) {
  std::vector<double> z = p.guess();
  const PhaseLayout& L = p.phases().front();
  z[L.start_time] = kT0;
  z[L.duration] = duration;
  for (int j = 0; j < L.points(); ++j) {
    const double t = kT0 + L.tau(j) * duration;
    for (int i = 0; i < L.nx; ++i) z[L.state(j)[i]] = state(t, i);
    z[L.control(j)[0]] = control(t);
  }
  return z;
}

std::vector<double> defects(const Problem& p, const std::vector<double>& z) {
  const ConstraintSet& c = *p.constraints().front();
  std::vector<double> g(c.size());
  EXPECT_TRUE(c.evaluate(z.data(), g.data()));
  return g;
}

TEST(HermiteSimpson, DefectsOfPolynomialSolutionsAreTheInterpolationErrors) {
  const double duration = 3.0;
  for (int n : {1, 3, 8}) {
    Problem p;
    p.add_phase(spec(3, n, duration), PolynomialDynamics{});
    // x2' = u with u = sin t: x2 = −cos t is not polynomial, so that row's defects
    // are what the Hermite/Simpson errors of a smooth function make; the rows of
    // x0 and x1 are exact.
    const auto z = exact_point_values(
        p, duration,
        [](double t, int i) {
          return i == 0 ? PolynomialDynamics::x0(t) : i == 1 ? PolynomialDynamics::x1(t) : -std::cos(t);
        },
        [](double t) { return std::sin(t); });
    const auto g = defects(p, z);
    const double h = duration / n;
    const double hermite_quartic = h * h * h * h * PolynomialDynamics::x1_fourth_derivative() / 384.0;
    for (int k = 0; k < n; ++k) {
      const double* hermite = &g[6 * k];
      const double* simpson = &g[6 * k + 3];
      // Cubic state: both rows vanish (scale of the terms: |x0| ≲ 30 on [2, 5]).
      EXPECT_NEAR(hermite[0], 0.0, 1e-13 * 30) << "n " << n << " segment " << k;
      EXPECT_NEAR(simpson[0], 0.0, 1e-13 * 30) << "n " << n << " segment " << k;
      // Quartic state with cubic rate: Simpson exact, Hermite exactly h⁴ x''''/384.
      EXPECT_NEAR(hermite[1], hermite_quartic, 1e-13 * 150) << "n " << n << " segment " << k;
      EXPECT_NEAR(simpson[1], 0.0, 1e-13 * 150) << "n " << n << " segment " << k;
      // x2 = −cos t: Hermite h⁴ x''''(ξ)/384 with x'''' = −cos, so within h⁴/384
      // in size; Simpson −h⁵ f''''(ξ)/2880 with f'''' = sin.
      EXPECT_LE(std::fabs(hermite[2]), h * h * h * h / 384.0 * (1.0 + 1e-9));
      EXPECT_LE(std::fabs(simpson[2]), std::pow(h, 5) / 2880.0 * (1.0 + 1e-9));
    }
  }
}

TEST(HermiteSimpson, DefectsOfAnExponentialShrinkAtTheirOrder) {
  const double lambda = ExponentialDynamics::lambda, duration = 2.0;
  double previous_hermite = 0.0, previous_simpson = 0.0;
  for (int n : {8, 16, 32, 64}) {
    Problem p;
    p.add_phase(spec(1, n, duration), ExponentialDynamics{});
    const auto z = exact_point_values(
        p, duration, [&](double t, int) { return std::exp(lambda * (t - kT0)); },
        [](double) { return 0.0; });
    const auto g = defects(p, z);
    const double h = duration / n;
    double max_hermite = 0.0, max_simpson = 0.0;
    for (int k = 0; k < n; ++k) {
      // The leading terms at the segment midpoint m: Hermite h⁴ λ⁴ x(m)/384, Simpson
      // −h⁵ λ⁵ x(m)/2880; the next terms are O(h λ) smaller (h λ ≤ 0.375 here), so
      // the ratio to the leading term is within 1 − 2 h λ and 1 + 2 h λ.
      const double xm = std::exp(lambda * (k + 0.5) * h);
      const double hermite_lead = std::pow(h * lambda, 4) * xm / 384.0;
      const double simpson_lead = -std::pow(h * lambda, 5) * xm / 2880.0;
      EXPECT_NEAR(g[2 * k] / hermite_lead, 1.0, 2.0 * h * lambda) << "n " << n << " segment " << k;
      EXPECT_NEAR(g[2 * k + 1] / simpson_lead, 1.0, 2.0 * h * lambda) << "n " << n << " segment " << k;
      // Per unit of x(m), where the leading terms are the same on every segment.
      max_hermite = std::fmax(max_hermite, std::fabs(g[2 * k]) / xm);
      max_simpson = std::fmax(max_simpson, std::fabs(g[2 * k + 1]) / xm);
    }
    if (previous_hermite > 0.0) {
      // Halving h: the largest defect per unit x(m) falls by 2⁴ (Hermite) and 2⁵
      // (Simpson), up to the O(h λ) terms.
      EXPECT_NEAR(std::log2(previous_hermite / max_hermite), 4.0, 0.1) << "n " << n;
      EXPECT_NEAR(std::log2(previous_simpson / max_simpson), 5.0, 0.1) << "n " << n;
    }
    previous_hermite = max_hermite;
    previous_simpson = max_simpson;
  }
}

TEST(HermiteSimpson, LagrangeCostIsSimpsonsRule) {
  // ∫ (t³ + x0) dt over [t0, t0 + D] with x0 = e^{t − t0} at the points: Simpson is
  // exact for the cubic and within D h⁴ e^D / 2880 for the exponential.
  const double duration = 1.7;
  const int n = 5;
  Problem p;
  const auto ph = p.add_phase(spec(1, n, duration), ExponentialDynamics{});
  p.add_lagrange_cost(ph, "integral", [](const auto& t, const auto* x, const auto*, const auto*) {
    return t * t * t + x[0];
  });
  const auto z = exact_point_values(
      p, duration, [](double t, int) { return std::exp(t - kT0); }, [](double) { return 0.0; });
  double value = 0.0;
  ASSERT_TRUE(p.costs().front()->evaluate(z.data(), value));
  const double t1 = kT0 + duration, h = duration / n;
  const double exact = (std::pow(t1, 4) - std::pow(kT0, 4)) / 4.0 + std::expm1(duration);
  EXPECT_NEAR(value, exact, duration * std::pow(h, 4) * std::exp(duration) / 2880.0 + 1e-12 * exact);
}

}  // namespace
