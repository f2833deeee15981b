// The wind profile (include/ascendo/environment/wind.hpp): it passes through its
// nodes, stays between neighbouring node values, is flat (zero first and second
// derivative) at every node so that it is C2, holds its end values outside, is scaled
// and turned as documented, and its automatic derivative equals central differences.
#include "ascendo/environment/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "ascendo/core/error.hpp"

namespace {

using ascendo::WindProfile;
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

WindProfile profile() {
  WindProfile w;
  w.source = "test profile";
  w.altitude_m = {0.0, 2000.0, 5000.0, 11000.0, 20000.0};
  w.east_mps = {2.0, 8.0, 15.0, 40.0, 10.0};
  w.north_mps = {-1.0, 3.0, -4.0, 6.0, 0.0};
  w.validate();
  return w;
}

// The key of the InputError validate() throws ("" for none).
std::string key_of(const WindProfile& w) {
  try {
    w.validate();
  } catch (const ascendo::InputError& e) {
    return e.key();
  }
  return "";
}

double east(const WindProfile& w, double h) {
  double e, n;
  w.east_north(h, e, n);
  return e;
}

TEST(Wind, PassesThroughNodesAndStaysBetweenThem) {
  const WindProfile w = profile();
  for (std::size_t k = 0; k < w.altitude_m.size(); ++k) {
    double e, n;
    w.east_north(w.altitude_m[k], e, n);
    EXPECT_DOUBLE_EQ(e, w.east_mps[k]);
    EXPECT_DOUBLE_EQ(n, w.north_mps[k]);
  }
  for (std::size_t k = 0; k + 1 < w.altitude_m.size(); ++k) {
    const double lo = std::min(w.east_mps[k], w.east_mps[k + 1]), hi = std::max(w.east_mps[k], w.east_mps[k + 1]);
    for (int i = 1; i < 50; ++i) {
      const double h = w.altitude_m[k] + (w.altitude_m[k + 1] - w.altitude_m[k]) * i / 50.0;
      EXPECT_GE(east(w, h), lo);
      EXPECT_LE(east(w, h), hi);
    }
    // Half-way the smoothstep is at one half: the mean of the two nodes.
    EXPECT_NEAR(east(w, 0.5 * (w.altitude_m[k] + w.altitude_m[k + 1])), 0.5 * (w.east_mps[k] + w.east_mps[k + 1]),
                1e-12);
  }
  // Held outside the table.
  EXPECT_DOUBLE_EQ(east(w, -300.0), 2.0);
  EXPECT_DOUBLE_EQ(east(w, 80e3), 10.0);
}

TEST(Wind, FirstAndSecondDerivativesVanishAtTheNodes) {
  const WindProfile w = profile();
  // Second differences over ±δ at a node are O(δ³) for a profile flat to second order
  // there (the quintic's cubic term): a kink or a curvature jump would give O(δ) or O(δ²).
  for (std::size_t k = 1; k + 1 < w.altitude_m.size(); ++k) {
    const double h = w.altitude_m[k], d = 1.0;
    const double slope = (east(w, h + d) - east(w, h - d)) / (2 * d);
    const double curv = (east(w, h + d) - 2 * east(w, h) + east(w, h - d)) / (d * d);
    const double secant = std::fabs(w.east_mps[k + 1] - w.east_mps[k]) / (w.altitude_m[k + 1] - w.altitude_m[k]);
    EXPECT_LT(std::fabs(slope), 1e-5 * secant) << k;
    EXPECT_LT(std::fabs(curv), 1e-5 * secant) << k;
    AD ha(h, 1, 0), e, n;
    w.east_north(ha, e, n);
    EXPECT_NEAR(e.derivatives()(0), 0.0, 1e-15);
  }
}

TEST(Wind, AutomaticDerivativeEqualsCentralDifferences) {
  const WindProfile w = profile();
  for (double h : {300.0, 1999.0, 3100.0, 7000.0, 15000.0}) {
    AD ha(h, 1, 0), e, n;
    w.east_north(ha, e, n);
    const double d = 1e-2;
    double ep, np, em, nm;
    w.east_north(h + d, ep, np);
    w.east_north(h - d, em, nm);
    EXPECT_NEAR(e.derivatives()(0), (ep - em) / (2 * d), 1e-8) << h;
    EXPECT_NEAR(n.derivatives()(0), (np - nm) / (2 * d), 1e-8) << h;
  }
}

TEST(Wind, ScaleAndRotation) {
  WindProfile w;
  w.source = "constant";
  w.altitude_m = {0.0};
  w.east_mps = {0.0};
  w.north_mps = {10.0};  // towards the north
  w.scale = 2.0;
  w.rotation_deg = 90.0;  // clockwise from above: north becomes east
  w.validate();
  double e, n;
  w.east_north(5000.0, e, n);
  EXPECT_NEAR(e, 20.0, 1e-12);
  EXPECT_NEAR(n, 0.0, 1e-12);
  w.rotation_deg = -45.0;  // north turned towards the west
  w.east_north(5000.0, e, n);
  EXPECT_NEAR(e, -20.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(n, 20.0 / std::sqrt(2.0), 1e-12);
}

TEST(Wind, InvalidProfilesAreRefusedByKey) {
  WindProfile w = profile();
  w.altitude_m[2] = w.altitude_m[1];
  EXPECT_EQ(key_of(w), "altitude_m[2]");
  w = profile();
  w.north_mps.pop_back();
  EXPECT_EQ(key_of(w), "north_mps");
  w = profile();
  w.east_mps[1] = NAN;
  EXPECT_EQ(key_of(w), "east_mps[1]");
  w = profile();
  w.scale = -1.0;
  EXPECT_EQ(key_of(w), "scale");
  w = WindProfile{};
  EXPECT_EQ(key_of(w), "altitude_m");
}

}  // namespace
