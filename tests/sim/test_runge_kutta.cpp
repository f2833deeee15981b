// The classical fourth-order Runge-Kutta integrator of include/ascendo/sim/runge_kutta.hpp.
// Several tests use it as their reference integrator, so it is checked here against
// closed-form solutions: quadrature of polynomials (Simpson's rule, exact to cubics),
// the exponential's Taylor polynomial per step, the global order on a nonlinear
// problem, and the harmonic oscillator as a vector state.
#include "ascendo/sim/runge_kutta.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec2 = Eigen::Vector2d;

Vec1 one(double v) { return Vec1::Constant(v); }

// For x' = f(t) RK4 is Simpson's rule, exact for cubics in t; a quartic leaves the
// Simpson error -h^5/2880 f''''.
TEST(RungeKutta, QuadratureIsSimpsonsRule) {
  const auto cubic = [](double t, const Vec1&) { return one(4.0 * t * t * t - 3.0 * t * t + 2.0); };
  const Vec1 x = ascendo::rk4_step(cubic, 0.5, one(1.0), 1.5);
  // Integral of the cubic from 0.5 to 2: [t^4 - t^3 + 2t] = (16 - 8 + 4) - (1/16 - 1/8 + 1).
  EXPECT_NEAR(x(0), 1.0 + 12.0 - (0.0625 - 0.125 + 1.0), 1e-13);

  const auto quartic = [](double t, const Vec1&) { return one(5.0 * t * t * t * t); };
  const double h = 0.8;
  const Vec1 q = ascendo::rk4_step(quartic, 0.0, one(0.0), h);
  // Exact: h^5. Simpson: h^5 + h^5/2880 * 120 = h^5 (1 + 1/24).
  EXPECT_NEAR(q(0), std::pow(h, 5) * (1.0 + 1.0 / 24.0), 1e-14);
}

// For x' = lambda x one step multiplies by the degree-4 Taylor polynomial of exp(lambda h).
TEST(RungeKutta, LinearStepIsTheTaylorPolynomialOfTheExponential) {
  const double lambda = -1.7, h = 0.3;
  const auto f = [lambda](double, const Vec1& x) { return Vec1(lambda * x); };
  const double z = lambda * h;
  const double taylor = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
  EXPECT_NEAR(ascendo::rk4_step(f, 3.0, one(2.0), h)(0), 2.0 * taylor, 1e-15);
}

// x' = x^2, x(0) = 1 has x(t) = 1 / (1 - t). Halving the step divides the global error
// by 2^4 = 16 (the order of the method), and the integrator takes exactly `steps` steps
// from t0 to t1, so a backward integration returns to the start.
TEST(RungeKutta, GlobalErrorIsFourthOrder) {
  const auto f = [](double, const Vec1& x) { return Vec1(x.cwiseProduct(x)); };
  const double t1 = 0.5, exact = 1.0 / (1.0 - t1);
  double previous = 0.0;
  for (std::size_t steps : {20u, 40u, 80u, 160u}) {
    const double err = std::fabs(ascendo::rk4_integrate(f, 0.0, one(1.0), t1, steps)(0) - exact);
    if (previous > 0.0) {
      const double ratio = previous / err;
      EXPECT_GT(ratio, 15.0) << steps;
      EXPECT_LT(ratio, 17.0) << steps;
    }
    previous = err;
  }
  const Vec1 forward = ascendo::rk4_integrate(f, 0.0, one(1.0), t1, 400);
  const Vec1 back = ascendo::rk4_integrate(f, t1, forward, 0.0, 400);
  EXPECT_NEAR(back(0), 1.0, 1e-11);
}

// A vector state: the oscillator x'' = -omega^2 x integrated over one period from t0 = 2
// returns to its initial state (phase error N (omega h)^5 / 120). RK4 is not symplectic:
// its amplification factor on the circle is 1 - (omega h)^6 / 72 + O(h^8) in energy per
// step, which a coarse mesh shows.
TEST(RungeKutta, HarmonicOscillatorReturnsAfterOnePeriod) {
  const double omega = 3.0, pi = std::acos(-1.0);
  const auto f = [omega](double, const Vec2& s) { return Vec2(s(1), -omega * omega * s(0)); };
  const double period = 2.0 * pi / omega;
  const Vec2 s0(0.4, -1.1);
  const Vec2 s1 = ascendo::rk4_integrate(f, 2.0, s0, 2.0 + period, 2000);
  EXPECT_NEAR(s1(0), s0(0), 1e-10);
  EXPECT_NEAR(s1(1), s0(1), 1e-10);

  const auto energy = [omega](const Vec2& s) {
    return 0.5 * s(1) * s(1) + 0.5 * omega * omega * s(0) * s(0);
  };
  const std::size_t coarse = 100;
  const double oh = omega * period / static_cast<double>(coarse);
  const Vec2 s2 = ascendo::rk4_integrate(f, 2.0, s0, 2.0 + period, coarse);
  const double loss = 1.0 - energy(s2) / energy(s0);
  EXPECT_NEAR(loss, static_cast<double>(coarse) * std::pow(oh, 6) / 72.0, 1e-2 * loss);
}

// The right-hand side sees the stage times t, t + h/2, t + h/2, t + h, in that order.
TEST(RungeKutta, EvaluatesAtTheFourStageTimes) {
  std::vector<double> times;
  const auto f = [&times](double t, const Vec1&) {
    times.push_back(t);
    return one(0.0);
  };
  ascendo::rk4_step(f, 1.0, one(0.0), 0.25);
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times[0], 1.0);
  EXPECT_EQ(times[1], 1.125);
  EXPECT_EQ(times[2], 1.125);
  EXPECT_EQ(times[3], 1.25);
}

}  // namespace
