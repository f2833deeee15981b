#include "ascendo/fit/spline_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace ascendo;

std::vector<double> uniform(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i <= n; ++i) v.push_back(a + (b - a) * i / n);
  return v;
}

TEST(SplineFit, RecoversAStraightLineExactlyWithNaturalEnds) {
  // A line has s'' = 0: it satisfies the natural end conditions and costs nothing in
  // the curvature penalty, so the fit must reproduce it for any smoothing.
  std::vector<double> x, y;
  for (double xi = 0.0; xi <= 10.0; xi += 0.25) { x.push_back(xi); y.push_back(3.0 - 0.7 * xi); }
  SplineFitOptions o;
  o.breakpoints = {0.0, 1.0, 2.5, 4.0, 7.0, 10.0};
  for (double lambda : {0.0, 1e-2, 10.0}) {
    o.smoothing = lambda;
    const SplineFitResult r = fit_spline(x, y, {}, o);
    EXPECT_TRUE(r.summary.converged) << r.summary.report;
    for (double xi = -1.0; xi <= 11.0; xi += 0.1) EXPECT_NEAR(r.spline(xi), 3.0 - 0.7 * xi, 1e-9);
  }
}

TEST(SplineFit, DecreasingShapeRecoversAnExponentialAtmosphereLogDensity) {
  // ln(rho) of an isothermal atmosphere is linear in altitude: exact for the
  // decreasing parameterisation too (all coefficient differences equal).
  std::vector<double> x, y;
  for (double h = 0.0; h <= 100.0; h += 0.5) { x.push_back(h); y.push_back(std::log(1.225) - h / 7.2); }
  SplineFitOptions o;
  o.breakpoints = uniform(0.0, 100.0, 25);
  o.shape = SplineShape::decreasing;
  o.smoothing = 1e-3;
  const SplineFitResult r = fit_spline(x, y, {}, o);
  EXPECT_TRUE(r.summary.converged) << r.summary.report;
  for (double h = 0.0; h <= 100.0; h += 0.37) {
    EXPECT_NEAR(r.spline(h), std::log(1.225) - h / 7.2, 1e-7) << "h=" << h;
  }
  const auto& c = r.spline.coefficients();
  for (std::size_t i = 1; i < c.size(); ++i) EXPECT_LT(c[i], c[i - 1]);
}

TEST(SplineFit, DecreasingShapeStaysDecreasingOnNonMonotoneData) {
  // Data with a bump: the free fit follows it upwards; the decreasing fit cannot.
  std::vector<double> x, y;
  for (double xi = 0.0; xi <= 10.0; xi += 0.1) {
    x.push_back(xi);
    y.push_back(-xi + 2.0 * std::exp(-(xi - 5.0) * (xi - 5.0)));
  }
  SplineFitOptions o;
  o.breakpoints = uniform(0.0, 10.0, 20);
  const SplineFitResult free_fit = fit_spline(x, y, {}, o);
  o.shape = SplineShape::decreasing;
  const SplineFitResult dec = fit_spline(x, y, {}, o);
  bool free_rises = false;
  for (double xi = 0.0; xi < 10.0; xi += 0.01) {
    if (free_fit.spline.derivatives(xi)[1] > 0.1) free_rises = true;
    EXPECT_LT(dec.spline.derivatives(xi)[1], 0.0) << "x=" << xi;
  }
  EXPECT_TRUE(free_rises);
}

TEST(SplineFit, EndConditionsHoldExactly) {
  std::vector<double> x, y;
  for (double xi = 0.0; xi <= 3.0; xi += 0.05) { x.push_back(xi); y.push_back(std::sin(2.0 * xi)); }
  SplineFitOptions o;
  o.breakpoints = uniform(0.0, 3.0, 12);
  const SplineFitResult nat = fit_spline(x, y, {}, o);
  EXPECT_NEAR(nat.spline.derivatives(0.0)[2], 0.0, 1e-9);
  EXPECT_NEAR(nat.spline.derivatives(3.0)[2], 0.0, 1e-9);
  o.end = SplineEnd::flat;
  const SplineFitResult flat = fit_spline(x, y, {}, o);
  for (double e : {0.0, 3.0}) {
    EXPECT_NEAR(flat.spline.derivatives(e)[1], 0.0, 1e-12);
    EXPECT_NEAR(flat.spline.derivatives(e)[2], 0.0, 1e-9);
  }
  EXPECT_EQ(flat.spline(-5.0), flat.spline(0.0));
}

TEST(SplineFit, RobustLossAndWeightsSuppressAnOutlier) {
  std::vector<double> x, y;
  for (double xi = 0.0; xi <= 4.0; xi += 0.1) { x.push_back(xi); y.push_back(0.5 * xi * xi); }
  const std::size_t bad = 20;  // x = 2
  y[bad] += 3.0;
  SplineFitOptions o;
  o.breakpoints = uniform(0.0, 4.0, 8);
  auto max_err_off_outlier = [&](const CubicBSpline& s) {
    double m = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (i != bad) m = std::max(m, std::abs(s(x[i]) - 0.5 * x[i] * x[i]));
    }
    return m;
  };
  const double plain = max_err_off_outlier(fit_spline(x, y, {}, o).spline);
  o.loss = {LossKind::kHuber, 0.01};
  const double huber = max_err_off_outlier(fit_spline(x, y, {}, o).spline);
  o.loss = {LossKind::kCauchy, 0.01};
  const double cauchy = max_err_off_outlier(fit_spline(x, y, {}, o).spline);
  o.loss = {};
  std::vector<double> w(x.size(), 1.0);
  w[bad] = 0.0;
  const double weighted = max_err_off_outlier(fit_spline(x, y, w, o).spline);
  EXPECT_GT(plain, 0.3);
  EXPECT_LT(huber, 0.2 * plain);
  EXPECT_LT(cauchy, 0.05 * plain);
  // Without the outlier the natural-end spline still differs from x^2/2 near the ends
  // (s''(ends) = 0 but the parabola has s'' = 1): a small, known residual.
  EXPECT_LT(weighted, 0.05);
}

TEST(SplineFit, RejectsBadInputs) {
  SplineFitOptions o;
  o.breakpoints = {0.0, 1.0, 2.0};
  EXPECT_THROW(fit_spline({0.0, 3.0}, {1.0, 2.0}, {}, o, "ctx"), InputError);  // outside
  EXPECT_THROW(fit_spline({0.0, 1.0}, {1.0}, {}, o), InputError);              // sizes
  EXPECT_THROW(fit_spline({0.0, 1.0}, {1.0, NAN}, {}, o), InputError);
  EXPECT_THROW(fit_spline({0.0, 1.0}, {1.0, 2.0}, {1.0, -1.0}, o), InputError);
  o.shape = SplineShape::decreasing;
  o.end = SplineEnd::flat;
  o.breakpoints = {0.0, 1.0, 2.0, 3.0};
  EXPECT_THROW(fit_spline({0.0, 1.0}, {1.0, 2.0}, {}, o), InputError);
  o = {};
  o.breakpoints = {0.0, 2.0, 1.0};
  try {
    fit_spline({0.0, 1.0}, {1.0, 2.0}, {}, o, "my fit");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("my fit: breakpoints[2]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loss_kind_from_name("tukey"), InputError);
  EXPECT_EQ(loss_kind_from_name("soft_l1"), LossKind::kSoftL1);
}

}  // namespace
