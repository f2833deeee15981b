#include "ascendo/core/bspline.hpp"

#include <gtest/gtest.h>

#include <ceres/jet.h>

#include "fit/one_sided.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using ascendo::CubicBSpline;
using Jet1 = ceres::Jet<double, 1>;
using Jet2 = ceres::Jet<Jet1, 1>;  // nested: second derivative in v[0].v[0]

// Non-uniform breakpoints and arbitrary (smooth-free) coefficients.
CubicBSpline sample_spline() {
  return CubicBSpline({0.0, 0.3, 1.0, 1.2, 2.5, 4.0},
                      {1.0, -0.5, 2.0, 0.7, 3.0, -1.0, 1.5, 0.25});
}

TEST(CubicBSpline, BasisIsAPartitionOfUnityAndDerivativeRowsSumToZero) {
  const CubicBSpline s = sample_spline();
  for (double x = 0.0; x <= 4.0; x += 0.0137) {
    for (int order = 0; order <= 2; ++order) {
      const auto row = s.basis_row(x, order);
      double sum = 0.0;
      for (double w : row.w) sum += w;
      EXPECT_NEAR(sum, order == 0 ? 1.0 : 0.0, 1e-12) << "x=" << x << " order " << order;
    }
  }
}

TEST(CubicBSpline, LinearPrecisionWithGrevilleCoefficients) {
  // Coefficients equal to the Greville abscissae reproduce s(x) = x exactly (an
  // identity of B-splines), so s' = 1 and s'' = 0.
  const std::vector<double> b{0.0, 0.5, 0.7, 2.0, 3.5};
  std::vector<double> t{0, 0, 0};
  t.insert(t.end(), b.begin(), b.end());
  t.insert(t.end(), {3.5, 3.5, 3.5});
  std::vector<double> c;
  for (std::size_t j = 0; j < b.size() + 2; ++j) c.push_back((t[j + 1] + t[j + 2] + t[j + 3]) / 3.0);
  const CubicBSpline s(b, c);
  for (double x = -1.0; x <= 4.5; x += 0.01) {
    const auto d = s.derivatives(x);
    EXPECT_NEAR(d[0], x, 1e-13);
    EXPECT_NEAR(d[1], 1.0, 1e-12);
    EXPECT_NEAR(d[2], 0.0, 1e-11);
  }
}

TEST(CubicBSpline, EndsInterpolateTheEndCoefficients) {
  const CubicBSpline s = sample_spline();
  EXPECT_DOUBLE_EQ(s(0.0), 1.0);
  EXPECT_NEAR(s(4.0), 0.25, 1e-14);  // power form of the last span, evaluated at t = h
}

TEST(CubicBSpline, C2AcrossEveryInteriorBreakpoint) {
  const CubicBSpline s = sample_spline();
  const auto& b = s.breakpoints();
  auto d1 = [&s](double x) { return s.derivatives(x)[1]; };
  auto d2 = [&s](double x) { return s.derivatives(x)[2]; };
  auto d3 = [&s](double x) {  // third derivative: constant per span, jumps at knots
    const double h = 1e-6;
    return (s.derivatives(x + h)[2] - s.derivatives(x - h)[2]) / (2 * h);
  };
  double third_jumps = 0.0;
  for (std::size_t k = 1; k + 1 < b.size(); ++k) {
    // Jumps (exact one-sided limits) of value, slope and curvature: rounding only.
    EXPECT_LT(ascendo_test::jump([&s](double x) { return s(x); }, b[k], 1e-4), 1e-10);
    EXPECT_LT(ascendo_test::jump(d1, b[k], 1e-4), 1e-9) << "breakpoint " << k;
    EXPECT_LT(ascendo_test::jump(d2, b[k], 1e-4), 1e-8) << "breakpoint " << k;
    third_jumps = std::max(third_jumps, std::abs(d3(b[k] + 1e-3) - d3(b[k] - 1e-3)));
  }
  EXPECT_GT(third_jumps, 1.0);  // the probe sees real discontinuities (C2, not C3)
}

TEST(CubicBSpline, JetDerivativesMatchDoubleDerivativesAndFiniteDifferences) {
  const CubicBSpline s = sample_spline();
  const double h = 1e-5;
  for (double x = -0.5; x <= 4.5; x += 0.0731) {
    const auto d = s.derivatives(x);
    const Jet1 j = s(Jet1(x, 0));
    EXPECT_NEAR(j.a, d[0], 1e-12);
    EXPECT_NEAR(j.v[0], d[1], 1e-10);
    Jet2 x2(Jet1(x, 0), 0);
    x2.v[0] = Jet1(1.0);
    const Jet2 j2 = s(x2);
    EXPECT_NEAR(j2.v[0].v[0], d[2], 1e-9) << "x=" << x;
    const double fd1 = (s(x + h) - s(x - h)) / (2 * h);
    const double fd2 = (s(x + h) - 2 * s(x) + s(x - h)) / (h * h);
    EXPECT_NEAR(d[1], fd1, 1e-6) << "x=" << x;
    EXPECT_NEAR(d[2], fd2, 1e-4) << "x=" << x;
  }
}

TEST(CubicBSpline, ContinuesAlongTheEndTangents) {
  const CubicBSpline s = sample_spline();
  const auto lo = s.derivatives(0.0), hi = s.derivatives(4.0);
  EXPECT_NEAR(s(-2.0), lo[0] - 2.0 * lo[1], 1e-12);
  EXPECT_NEAR(s(7.0), hi[0] + 3.0 * hi[1], 1e-12);
  EXPECT_NEAR(s(Jet1(9.0, 0)).v[0], hi[1], 1e-12);
}

TEST(CubicBSpline, RejectsBadDefinitions) {
  EXPECT_THROW(CubicBSpline({0.0}, {1.0, 2.0, 3.0}), ascendo::InputError);
  EXPECT_THROW(CubicBSpline({0.0, 1.0, 1.0}, {1, 2, 3, 4, 5}), ascendo::InputError);
  EXPECT_THROW(CubicBSpline({0.0, 1.0}, {1, 2, 3}), ascendo::InputError);
  EXPECT_THROW(CubicBSpline({0.0, 1.0}, {1, 2, NAN, 4}), ascendo::InputError);
  try {
    CubicBSpline({0.0, 2.0, 1.0}, {1, 2, 3, 4, 5}, "fits.json: model.cd");
    FAIL();
  } catch (const ascendo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fits.json: model.cd: breakpoints[2]"),
              std::string::npos) << e.what();
  }
}

}  // namespace
