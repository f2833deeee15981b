#include "ascendo/vehicle/aero.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <ceres/jet.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fit/allocation_counter.hpp"

namespace {

using ascendo::AeroModel;
using ascendo::CdTable;
using Jet1 = ceres::Jet<double, 1>;
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

const std::string kPaperTable = std::string(ASCENDO_SOURCE_DIR) + "/data/aero/cd_paper.csv";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "ascendo_test_aero_" + name;
  std::ofstream(path) << text;
  return path;
}

Jet1 jet_at(double x) { return Jet1(x, 0); }

// d/dM of the table at x through a Jet.
double jet_slope(const CdTable& t, double x) { return t(jet_at(x)).v[0]; }

TEST(CdTable, PaperTableLoadsAndReproducesNodesExactly) {
  const CdTable t = CdTable::from_csv(kPaperTable);
  ASSERT_GE(t.size(), 10u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t(t.mach()[i]), t.cd()[i]) << "node " << i;
  }
  // The statements of the paper the table encodes (Fig. 4 prose).
  double peak = 0.0, peak_mach = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t.cd()[i] > peak) { peak = t.cd()[i]; peak_mach = t.mach()[i]; }
  }
  EXPECT_NEAR(peak, 0.34, 1e-12);
  EXPECT_NEAR(peak_mach, 1.0, 0.15);
  for (double m : {4.0, 5.0, 7.0, 10.0}) EXPECT_NEAR(t(m), 0.10, 1e-12);
}

TEST(CdTable, MonotoneBetweenNodesOnAFineGrid) {
  const CdTable t = CdTable::from_csv(kPaperTable);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double m0 = t.mach()[k], m1 = t.mach()[k + 1];
    const double c0 = t.cd()[k], c1 = t.cd()[k + 1];
    const double lo = std::min(c0, c1), hi = std::max(c0, c1);
    const double dir = (c1 > c0) ? 1.0 : (c1 < c0 ? -1.0 : 0.0);
    double prev = c0;
    for (int j = 1; j <= 400; ++j) {
      const double m = m0 + (m1 - m0) * j / 400.0;
      const double c = t(m);
      EXPECT_GE(c, lo - 1e-15) << "interval " << k << " M=" << m;
      EXPECT_LE(c, hi + 1e-15) << "interval " << k << " M=" << m;
      if (dir != 0.0) {
        EXPECT_GE(dir * (c - prev), -1e-15) << "interval " << k;
      } else {
        EXPECT_DOUBLE_EQ(c, c0);
      }
      prev = c;
    }
  }
}

TEST(CdTable, ValueAndFirstDerivativeContinuousAtNodes) {
  const CdTable t = CdTable::from_csv(kPaperTable);
  const double eps = 1e-9;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double m = t.mach()[i];
    // Left and right one-sided values converge to the node value...
    EXPECT_NEAR(t(m - eps), t.cd()[i], 2e-9);
    EXPECT_NEAR(t(m + eps), t.cd()[i], 2e-9);
    // ...and the one-sided derivatives agree with each other and the node slope
    // (interior nodes; the paper table is flat at both ends so those too).
    const double left = jet_slope(t, m - eps), right = jet_slope(t, m + eps);
    EXPECT_NEAR(left, right, 1e-6) << "node " << i;
    EXPECT_NEAR(right, t.node_slopes()[i], 1e-6) << "node " << i;
  }
  EXPECT_EQ(t.node_slopes().front(), 0.0);
  EXPECT_EQ(t.node_slopes().back(), 0.0);
}

TEST(CdTable, ReproducesLinearDataExactly) {
  // Equal secants give harmonic-mean slopes equal to the secant: the Hermite cubic is
  // then the straight line itself (an analytic property of PCHIP).
  const CdTable t({0.0, 0.5, 2.0, 3.0}, {0.1, 0.2, 0.5, 0.7});
  for (double m = 0.0; m <= 3.0; m += 0.01) {
    EXPECT_NEAR(t(m), 0.1 + 0.2 * m, 1e-14);
    EXPECT_NEAR(jet_slope(t, m), 0.2, 1e-12);
  }
  const CdTable two({1.0, 3.0}, {0.4, 0.2});
  EXPECT_NEAR(two(2.0), 0.3, 1e-15);
  EXPECT_NEAR(jet_slope(two, 1.5), -0.1, 1e-15);
}

TEST(CdTable, JetAndAutoDiffMatchCentralDifferences) {
  const CdTable t = CdTable::from_csv(kPaperTable);
  const double h = 1e-6;
  for (double m = 0.013; m < 10.0; m += 0.0731) {
    const double fd = (t(m + h) - t(m - h)) / (2.0 * h);
    const Jet1 j = t(jet_at(m));
    EXPECT_DOUBLE_EQ(j.a, t(m));
    EXPECT_NEAR(j.v[0], fd, 1e-6) << "M=" << m;
    AD x(m);
    x.derivatives() << 1.0;
    const AD a = t(x);
    EXPECT_DOUBLE_EQ(a.value(), t(m));
    EXPECT_NEAR(a.derivatives()[0], fd, 1e-6) << "M=" << m;
  }
}

TEST(CdTable, ClampsOutsideTheTableWithZeroSlope) {
  const CdTable t({0.5, 1.0, 2.0}, {0.2, 0.4, 0.3});
  EXPECT_EQ(t(0.0), 0.2);
  EXPECT_EQ(t(-3.0), 0.2);
  EXPECT_EQ(t(50.0), 0.3);
  EXPECT_EQ(jet_slope(t, 0.1), 0.0);
  EXPECT_EQ(jet_slope(t, 7.0), 0.0);
  EXPECT_EQ(t(std::numeric_limits<double>::quiet_NaN()), 0.2);  // never NaN out
}

void expect_input_error(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const ascendo::InputError& e) {
    const std::string what = e.what();
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << what;
  }
}

TEST(CdTable, RejectsBadTablesWithFileAndRow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_input_error([] { CdTable({0.0, 1.0, 0.9}, {0.1, 0.2, 0.3}, "mytable"); },
                     {"mytable", "row 3", "increase strictly"});
  expect_input_error([] { CdTable({0.0, 1.0, 1.0}, {0.1, 0.2, 0.3}, "mytable"); },
                     {"mytable", "row 3", "increase strictly"});
  expect_input_error([nan] { CdTable({0.0, 1.0}, {0.1, nan}, "t"); }, {"t", "row 2", "finite"});
  expect_input_error([nan] { CdTable({nan, 1.0}, {0.1, 0.2}, "t"); }, {"t", "row 1", "finite"});
  expect_input_error([] { CdTable({0.0, 1.0}, {0.1, -0.2}, "t"); }, {"t", "row 2", "negative"});
  expect_input_error([] { CdTable({-1.0, 1.0}, {0.1, 0.2}, "t"); }, {"t", "row 1", "negative"});
  expect_input_error([] { CdTable({0.5}, {0.1}, "t"); }, {"t", "rows", "at least 2"});
  expect_input_error([] { CdTable({0.5, 1.0}, {0.1}, "t"); }, {"t", "rows"});
}

TEST(CdTable, CsvRejectionsNameFileAndLine) {
  const std::string bad_line = write_temp("bad_line.csv", "# c\nmach,cd\n0,0.1\n1;0.2\n");
  expect_input_error([&] { CdTable::from_csv(bad_line); }, {bad_line, "line 4", "two comma"});
  const std::string bad_num = write_temp("bad_num.csv", "mach,cd\n0,0.1\n1,abc\n");
  expect_input_error([&] { CdTable::from_csv(bad_num); }, {bad_num, "line 3", "Cd"});
  const std::string extra = write_temp("extra.csv", "mach,cd\n0,0.1,7\n1,0.2\n");
  expect_input_error([&] { CdTable::from_csv(extra); }, {extra, "line 2"});
  const std::string no_header = write_temp("no_header.csv", "0,0.1\n1,0.2\n");
  expect_input_error([&] { CdTable::from_csv(no_header); }, {no_header, "line 1", "header"});
  const std::string nonmono = write_temp("nonmono.csv", "# x\n\nmach,cd\n0,0.1\n2,0.2\n1,0.3\n");
  expect_input_error([&] { CdTable::from_csv(nonmono); },
                     {nonmono, "row 3 (line 6)", "increase strictly"});
  const std::string nan_cd = write_temp("nan.csv", "mach,cd\n0,0.1\n1,nan\n");
  // "nan", "inf" and hexadecimal are not decimal numbers (core/numbers.hpp).
  expect_input_error([&] { CdTable::from_csv(nan_cd); }, {nan_cd, "line 3", "cannot read Cd"});
  const std::string hex_mach = write_temp("hex.csv", "mach,cd\n0,0.1\n0x1,0.2\n");
  expect_input_error([&] { CdTable::from_csv(hex_mach); }, {hex_mach, "line 3", "cannot read Mach"});
  const std::string neg = write_temp("neg.csv", "mach,cd\n0,0.1\n1,-0.01\n");
  expect_input_error([&] { CdTable::from_csv(neg); }, {neg, "row 2 (line 3)", "negative"});
  const std::string one = write_temp("one.csv", "mach,cd\n0,0.1\n");
  expect_input_error([&] { CdTable::from_csv(one); }, {one, "rows", "at least 2"});
  const std::string missing = ::testing::TempDir() + "ascendo_no_such_table.csv";
  expect_input_error([&] { CdTable::from_csv(missing); }, {missing, "cannot open"});
}

TEST(CdTable, DynamicSizeAutoDiffAndNoAllocation) {
  const CdTable t = CdTable::from_csv(kPaperTable);
  using ADX = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  for (double m : {-1.0, 0.3, 1.05, 12.0}) {  // clamped and interior
    ADX x(m, Eigen::VectorXd::Unit(2, 0));
    const ADX c = t(x);
    ASSERT_EQ(c.derivatives().size(), 2) << "M=" << m;
    EXPECT_NEAR(c.derivatives()[0], jet_slope(t, m), 1e-12);
    EXPECT_EQ(c.derivatives()[1], 0.0);
  }
  const AeroModel aero{ascendo::reference_area_from_diameter(2.0), t};
  double sink = 0.0;
  const long before = ascendo_test::allocation_count();
  for (double m = -0.5; m < 12.0; m += 0.01) {
    sink += t(m) + t(jet_at(m)).v[0] + aero.cd(m) + aero.cd(jet_at(m)).v[0];
  }
  EXPECT_EQ(ascendo_test::allocation_count() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(CdTable, ReadsFromAStreamNamingItsSource) {
  std::istringstream good("# provenance\nmach,cd\n0,0.2\n2,0.4\n");
  const CdTable t = CdTable::from_csv_stream(good, "<embedded>/cd.csv");
  EXPECT_EQ(t.source(), "<embedded>/cd.csv");
  EXPECT_NEAR(t(1.0), 0.3, 1e-15);
  std::istringstream bad("mach,cd\n0,0.2\n2,x\n");
  expect_input_error([&] { CdTable::from_csv_stream(bad, "<embedded>/cd.csv"); },
                     {"<embedded>/cd.csv: line 3: cannot read Cd"});
}

TEST(AeroModel, VariantDispatchesToEitherCdModel) {
  EXPECT_NEAR(ascendo::reference_area_from_diameter(2.0), ascendo::kPi, 1e-15);
  EXPECT_THROW(ascendo::reference_area_from_diameter(0.0), ascendo::InputError);
  const CdTable table = CdTable::from_csv(kPaperTable);
  AeroModel aero{ascendo::reference_area_from_diameter(2.0), table};
  aero.validate();
  EXPECT_EQ(aero.cl, 0.0);
  EXPECT_EQ(aero.cd(1.3), table(1.3));
  EXPECT_EQ(aero.cd(jet_at(1.3)).v[0], table(jet_at(1.3)).v[0]);
  // A flat-ended spline as the other alternative: constant 0.2 + bump.
  ascendo::CubicBSpline s({0.0, 1.0, 2.0, 3.0, 4.0}, {0.2, 0.2, 0.2, 0.3, 0.2, 0.2, 0.2});
  aero.cd_model = ascendo::SmoothCd(s, "test");
  EXPECT_EQ(aero.cd(1.5), s(1.5));
  EXPECT_EQ(aero.cd(-1.0), 0.2);
  AeroModel empty;
  EXPECT_THROW(empty.validate("case.toml"), ascendo::InputError);
}

}  // namespace
