// PCHIP node slopes on a table with unequal intervals, against values worked out by
// hand from Fritsch & Butland's weighted harmonic mean as Moler's `pchip` writes it:
// at interior node k, with h the interval widths and δ the secants,
//   w1 = 2 h_k + h_{k-1},  w2 = h_k + 2 h_{k-1},  d_k = (w1 + w2) / (w1/δ_{k-1} + w2/δ_k),
// and the one-sided three-point end slope ((2 h0 + h1) δ0 − h0 δ1) / (h0 + h1).
// On equal intervals w1 = w2, so only unequal ones tell the weights apart.
#include <gtest/gtest.h>

#include <vector>

#include "ascendo/vehicle/aero.hpp"

namespace {

TEST(CdTableSlopes, UnequalIntervalsByHand) {
  // Mach 0, 1, 3, 4 with Cd 0, 1, 2, 2.5: h = (1, 2, 1), δ = (1, 0.5, 0.5).
  const ascendo::CdTable t({0.0, 1.0, 3.0, 4.0}, {0.0, 1.0, 2.0, 2.5});
  const std::vector<double>& d = t.node_slopes();
  ASSERT_EQ(d.size(), 4u);
  EXPECT_NEAR(d[0], 7.0 / 6.0, 1e-15);   // ((2 + 2)·1 − 1·0.5) / 3
  EXPECT_NEAR(d[1], 9.0 / 13.0, 1e-15);  // w1 = 5, w2 = 4: 9 / (5/1 + 4/0.5)
  EXPECT_NEAR(d[2], 0.5, 1e-15);         // equal secants: the secant itself
  EXPECT_NEAR(d[3], 0.5, 1e-15);         // ((2 + 2)·0.5 − 1·0.5) / 3
  // Mid-interval value of the cubic Hermite on [1, 3] (t = 1/2: basis 1/2, 1/8, 1/2, −1/8):
  // 1/2 · 1 + 1/8 · 2 · 9/13 + 1/2 · 2 − 1/8 · 2 · 1/2.
  EXPECT_NEAR(t(2.0), 0.5 + 0.25 * 9.0 / 13.0 + 1.0 - 0.125, 1e-14);
}

}  // namespace
