// The smooth Cd(Mach) model of include/ascendo/vehicle/smooth_cd.hpp: it is the spline
// it holds, its flat ends make the constant continuation beyond the table C2 (value,
// slope and curvature of the spline at the ends against one-sided differences), and the
// constructor refuses negative drag and ends that are not flat.
#include "ascendo/vehicle/smooth_cd.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/input_error_of.hpp"

namespace {

using ascendo::CubicBSpline;
using ascendo::SmoothCd;

const std::vector<double> kBreaks = {0.0, 0.8, 1.0, 1.2, 2.0, 4.0};
const std::vector<double> kCoef = {0.3, 0.3, 0.3, 0.55, 0.7, 0.45, 0.45, 0.45};

TEST(SmoothCd, IsItsSplineAndConstantBeyondTheEnds) {
  const CubicBSpline s(kBreaks, kCoef);
  const SmoothCd cd(s, "cd.json");
  EXPECT_EQ(cd.source(), "cd.json");
  EXPECT_FALSE(cd.empty());
  for (double m = 0.0; m <= 4.0; m += 0.05) EXPECT_EQ(cd(m), s(m)) << m;
  // Beyond both ends: the end values, the end coefficients of a clamped spline.
  for (double m : {-1.0, -1e-9, 4.0 + 1e-9, 7.0, 30.0}) {
    EXPECT_NEAR(cd(m), m < 0.0 ? 0.3 : 0.45, 1e-15) << m;
  }
  // Approaching each end from inside: slope and curvature vanish (C2 join), measured by
  // one-sided differences of the values.
  const double h = 1e-3;
  for (double end : {0.0, 4.0}) {
    const double sgn = end == 0.0 ? 1.0 : -1.0;
    const double f0 = cd(end), f1 = cd(end + sgn * h), f2 = cd(end + 2 * sgn * h);
    EXPECT_NEAR((f1 - f0) / h, 0.0, 1e-5) << end;
    EXPECT_NEAR((f2 - 2 * f1 + f0) / (h * h), 0.0, 2e-2) << end;
  }
  // Between the ends the drag rise is there: Cd peaks above both end values.
  EXPECT_GT(cd(1.4), 0.5);
}

TEST(SmoothCd, RefusesNegativeDragAndEndsThatAreNotFlat) {
  using ascendo_test::input_error_of;
  const auto build = [](std::vector<double> c) {
    return [c] { SmoothCd(CubicBSpline(kBreaks, c), "cd.json"); };
  };
  EXPECT_NE(input_error_of(build({0.3, 0.3, 0.3, -0.01, 0.7, 0.45, 0.45, 0.45}))
                .find("cd.json: coefficients[3]: negative Cd"),
            std::string::npos);
  EXPECT_NE(input_error_of(build({0.3, 0.31, 0.3, 0.55, 0.7, 0.45, 0.45, 0.45})).find("flat ends"),
            std::string::npos);
  EXPECT_NE(input_error_of(build({0.3, 0.3, 0.3, 0.55, 0.7, 0.45, 0.45, 0.46})).find("flat ends"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { SmoothCd(CubicBSpline({0.0, 1.0, 2.0}, {0.3, 0.3, 0.3, 0.3, 0.3})); })
                .find("flat ends"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { SmoothCd(CubicBSpline(), "cd.json"); }).find("empty Cd spline"),
            std::string::npos);
  EXPECT_EQ(input_error_of(build(kCoef)), "");
}

}  // namespace
