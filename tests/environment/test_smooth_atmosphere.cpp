// The smooth (fitted) atmosphere of include/ascendo/environment/smooth_atmosphere.hpp,
// built here from splines whose values are known: log-linear splines represent an
// isothermal atmosphere exactly (analytic exponential, also above the top through the
// tangent continuation); the one-search path for splines on shared breakpoints equals
// each spline evaluated on its own; and the constructor refuses what is not a positive,
// decreasing atmosphere.
#include "ascendo/environment/smooth_atmosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "core/input_error_of.hpp"

namespace {

using ascendo::CubicBSpline;
using ascendo::SmoothAtmosphere;

// Coefficients of the clamped cubic spline on `b` that reproduce the linear function
// f exactly: f at the Greville abscissae (means of three consecutive knots).
std::vector<double> greville(const std::vector<double>& b, const std::function<double(double)>& f) {
  std::vector<double> knots(3, b.front());
  knots.insert(knots.end(), b.begin(), b.end());
  knots.insert(knots.end(), 3, b.back());
  std::vector<double> c;
  for (std::size_t i = 0; i < b.size() + 2; ++i) {
    c.push_back(f((knots[i + 1] + knots[i + 2] + knots[i + 3]) / 3.0));
  }
  return c;
}

const std::vector<double> kBreaks = {0.0, 8e3, 20e3, 45e3, 80e3, 150e3};
constexpr double kRho0 = 1.225, kP0 = 101325.0, kH = 7200.0;

SmoothAtmosphere isothermal() {
  const auto log_rho = [](double h) { return std::log(kRho0) - h / kH; };
  const auto log_p = [](double h) { return std::log(kP0) - h / kH; };
  const auto t = [](double) { return 250.0; };
  const auto a = [](double) { return std::sqrt(1.4 * 287.0 * 250.0); };
  return SmoothAtmosphere(CubicBSpline(kBreaks, greville(kBreaks, log_rho)),
                          CubicBSpline(kBreaks, greville(kBreaks, log_p)),
                          CubicBSpline(kBreaks, greville(kBreaks, t)),
                          CubicBSpline(kBreaks, greville(kBreaks, a)), "isothermal");
}

TEST(SmoothAtmosphere, LogLinearSplinesAreTheIsothermalExponential) {
  const SmoothAtmosphere m = isothermal();
  EXPECT_EQ(m.bottom_m(), 0.0);
  EXPECT_EQ(m.top_m(), 150e3);
  EXPECT_EQ(m.source(), "isothermal");
  for (double h : {-500.0, 0.0, 3e3, 8e3, 33e3, 79e3, 150e3, 400e3}) {
    const auto s = m.at(h);
    EXPECT_NEAR(s.density_kgpm3 / (kRho0 * std::exp(-h / kH)), 1.0, 1e-12) << h;
    EXPECT_NEAR(s.pressure_Pa / (kP0 * std::exp(-h / kH)), 1.0, 1e-12) << h;
    EXPECT_NEAR(s.temperature_K, 250.0, 1e-10) << h;
    EXPECT_NEAR(s.speed_of_sound_mps, std::sqrt(1.4 * 287.0 * 250.0), 1e-10) << h;
  }
}

// Four non-linear splines, on shared breakpoints (the fitted case: one interval search)
// and with the temperature on other breakpoints of the same range (each spline searches).
TEST(SmoothAtmosphere, SharedBreakpointPathEqualsEachSplineOnItsOwn) {
  const std::vector<double> other = {0.0, 5e3, 30e3, 90e3, 150e3};
  const CubicBSpline ld(kBreaks, {0.2, 0.1, -1.0, -3.5, -7.0, -12.0, -20.0, -30.0});
  const CubicBSpline lp(kBreaks, {11.5, 11.2, 10.0, 7.8, 4.1, -1.0, -9.0, -20.0});
  const CubicBSpline t_shared(kBreaks, {288.0, 270.0, 216.0, 230.0, 270.0, 200.0, 250.0, 600.0});
  const CubicBSpline t_other(other, {288.0, 260.0, 220.0, 250.0, 210.0, 400.0, 700.0});
  const CubicBSpline a(kBreaks, {340.0, 330.0, 295.0, 300.0, 330.0, 290.0, 300.0, 500.0});
  const SmoothAtmosphere shared(ld, lp, t_shared, a);
  const SmoothAtmosphere mixed(ld, lp, t_other, a);
  for (double h = -2e3; h <= 160e3; h += 1234.5) {
    const auto s = shared.at(h), m = mixed.at(h);
    EXPECT_NEAR(s.density_kgpm3, std::exp(ld(h)), 1e-14 * std::exp(ld(h))) << h;
    EXPECT_NEAR(s.pressure_Pa, std::exp(lp(h)), 1e-14 * std::exp(lp(h))) << h;
    EXPECT_NEAR(s.temperature_K, t_shared(h), 1e-11) << h;
    EXPECT_NEAR(s.speed_of_sound_mps, a(h), 1e-11) << h;
    EXPECT_NEAR(m.temperature_K, t_other(h), 1e-11) << h;
    EXPECT_EQ(m.density_kgpm3, s.density_kgpm3) << h;
  }
}

TEST(SmoothAtmosphere, RefusesWhatIsNotAPositiveDecreasingAtmosphere) {
  const CubicBSpline ld(kBreaks, {0.2, 0.1, -1.0, -3.5, -7.0, -12.0, -20.0, -30.0});
  const CubicBSpline t(kBreaks, std::vector<double>(8, 250.0));
  const std::vector<double> shorter = {0.0, 8e3, 20e3, 45e3, 80e3, 140e3};
  const auto build = [&](const CubicBSpline& a, const CubicBSpline& b, const CubicBSpline& c) {
    return [=] { SmoothAtmosphere(a, ld, b, c, "atm.json"); };
  };
  using ascendo_test::input_error_of;
  // Another altitude range.
  EXPECT_NE(input_error_of(build(ld, CubicBSpline(shorter, std::vector<double>(8, 250.0)), t))
                .find("atm.json: temperature: altitude range"),
            std::string::npos);
  // Log density that rises somewhere.
  EXPECT_NE(input_error_of(build(CubicBSpline(kBreaks, {0.2, 0.1, 0.15, -3.5, -7.0, -12.0, -20.0, -30.0}), t, t))
                .find("log_density.coefficients[2]"),
            std::string::npos);
  // A temperature coefficient that is not positive.
  EXPECT_NE(input_error_of(build(ld, CubicBSpline(kBreaks, {250.0, 250.0, 0.0, 250.0, 250.0, 250.0, 250.0, 250.0}), t))
                .find("temperature.coefficients[2]"),
            std::string::npos);
  // Positive coefficients whose falling continuation crosses zero below 10 000 km.
  EXPECT_NE(input_error_of(build(ld, t, CubicBSpline(kBreaks, {340.0, 340.0, 340.0, 340.0, 340.0, 340.0, 300.0, 200.0})))
                .find("speed_of_sound: the linear continuation"),
            std::string::npos);
  // An empty spline.
  EXPECT_NE(input_error_of(build(ld, CubicBSpline(), t)).find("temperature: empty spline"), std::string::npos);
  // The valid combination is accepted.
  EXPECT_EQ(input_error_of(build(ld, t, t)), "");
}

}  // namespace
