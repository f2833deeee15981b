// Numbers as text (include/ascendo/core/numbers.hpp): number_text is printf's %g,
// round_trip_text reads back as the same double and always as a TOML float; the
// strict readers refuse what strtod alone would accept.
#include "ascendo/core/numbers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace {

using ascendo::number_text;
using ascendo::parse_decimal;
using ascendo::round_trip_text;

TEST(NumberText, IsPrintfG) {
  EXPECT_EQ(number_text(400.0), "400");
  EXPECT_EQ(number_text(1e300), "1e+300");
  EXPECT_EQ(number_text(0.1 + 0.2), "0.3");
  EXPECT_EQ(number_text(-0.000125), "-0.000125");
  EXPECT_EQ(number_text(14920.751412345), "14920.8");
  EXPECT_EQ(number_text(14920.751412345, 10), "14920.75141");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
}

TEST(RoundTripText, ReadsBackExactly) {
  const double values[] = {0.1, 1.0 / 3.0, 2160.0, 1178.7071234567891, 6.02214076e23, 5e-324,
                           std::numeric_limits<double>::max(), -9.80665, 1e22};
  for (double v : values) {
    const std::string s = round_trip_text(v);
    double back = 0.0;
    ASSERT_TRUE(parse_decimal(s, back)) << s;
    EXPECT_EQ(back, v) << s;
    EXPECT_NE(s.find_first_of(".eE"), std::string::npos) << s;  // a TOML float
  }
}

TEST(RoundTripText, IsTheShortestForm) {
  EXPECT_EQ(round_trip_text(0.1), "0.1");
  EXPECT_EQ(round_trip_text(200.0), "200.0");
  EXPECT_EQ(round_trip_text(-2.0), "-2.0");
  EXPECT_EQ(round_trip_text(1e22), "1e+22");
  EXPECT_EQ(round_trip_text(0.0), "0.0");
  // A shorter decimal would read back as another double.
  const std::string third = round_trip_text(1.0 / 3.0);
  EXPECT_NE(std::strtod(third.substr(0, third.size() - 1).c_str(), nullptr), 1.0 / 3.0);
}

TEST(RoundTripText, LeavesInfinityAndNanAlone) {
  EXPECT_EQ(round_trip_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(round_trip_text(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(round_trip_text(std::nan("")), "nan");
}

}  // namespace
