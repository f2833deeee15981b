#include "ascendo/fit/cd_fit.hpp"

#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "ascendo/fit/fit_json.hpp"
#include "fit/one_sided.hpp"

namespace {

using namespace ascendo;
using Jet1 = ceres::Jet<double, 1>;
using Jet2 = ceres::Jet<Jet1, 1>;

const std::string kTable = std::string(ASCENDO_SOURCE_DIR) + "/data/aero/cd_paper.csv";
const std::string kShipped = std::string(ASCENDO_SOURCE_DIR) + "/data/fits/cd_paper.json";

const CdFitResult& paper_fit() {
  static const CdFitResult fit = fit_cd(CdTable::from_csv(kTable));
  return fit;
}

double second_derivative(const SmoothCd& cd, double m) {
  Jet2 x(Jet1(m, 0), 0);
  x.v[0] = Jet1(1.0);
  return cd(x).v[0].v[0];
}

TEST(CdFit, MeetsTheAccuracyTargetAtEveryTableNode) {
  const CdFitResult& f = paper_fit();
  const CdTable table = CdTable::from_csv(kTable);
  EXPECT_TRUE(f.summary.converged) << f.summary.report;
  double max_err = 0.0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    max_err = std::max(max_err, std::abs(f.model(table.mach()[i]) - table.cd()[i]));
  }
  EXPECT_LE(max_err, 0.005);
  EXPECT_DOUBLE_EQ(f.report.nodes.max, max_err);  // the report states what it measured
  EXPECT_EQ(f.report.nodes.samples, static_cast<int>(table.size()));
  int banded = 0;
  for (const auto& b : f.report.bands) banded += b.error.samples;
  EXPECT_EQ(banded, f.report.nodes.samples);
}

TEST(CdFit, FollowsTheMonotoneReconstructionWithoutRinging) {
  const CdFitResult& f = paper_fit();
  const CdTable table = CdTable::from_csv(kTable);
  for (double m = 0.0; m <= 10.0; m += 0.001) {
    EXPECT_NEAR(f.model(m), table(m), 0.005) << "M=" << m;
    if (m >= 4.0) {
      EXPECT_NEAR(f.model(m), 0.100, 5e-4) << "M=" << m;  // hypersonic plateau
    }
    if (m <= 0.5) {
      EXPECT_NEAR(f.model(m), table(m), 2e-4) << "M=" << m;  // subsonic plateau
    }
  }
  EXPECT_LE(f.report.overshoot, 0.005);
  EXPECT_LE(f.report.undershoot, 0.001);
  // One maximum, at the transonic peak.
  int maxima = 0;
  double prev = f.model(0.0), cur = f.model(0.001);
  for (double m = 0.002; m <= 3.0; m += 0.001) {
    const double next = f.model(m);
    if (cur > prev && cur > next && cur > 0.2) ++maxima;
    prev = cur;
    cur = next;
  }
  EXPECT_EQ(maxima, 1);
}

TEST(CdFit, FirstAndSecondDerivativesContinuousAcrossEveryKnot) {
  const SmoothCd& cd = paper_fit().model;
  const CdTable table = CdTable::from_csv(kTable);
  auto d1 = [&cd](double m) { return cd(Jet1(m, 0)).v[0]; };
  auto d2 = [&cd](double m) { return second_derivative(cd, m); };
  const auto& b = cd.spline().breakpoints();
  double min_span = 1e9, max_d2 = 0.0;
  for (std::size_t k = 0; k + 1 < b.size(); ++k) min_span = std::min(min_span, b[k + 1] - b[k]);
  for (double m = 0.0; m <= 10.0; m += 1e-3) max_d2 = std::max(max_d2, std::abs(d2(m)));
  const double eps = 1e-3 * min_span;
  // Stated bound: jumps of Cd' and Cd'' across any knot below 1e-9 of the largest
  // |Cd''| (the exact one-sided limits differ by rounding only).
  for (std::size_t k = 1; k + 1 < b.size(); ++k) {
    EXPECT_LT(ascendo_test::jump(d1, b[k], eps), 1e-9 * max_d2) << "knot M=" << b[k];
    EXPECT_LT(ascendo_test::jump(d2, b[k], eps), 1e-9 * max_d2) << "knot M=" << b[k];
  }
  // The same probe on the PCHIP table finds its curvature jumps at the nodes.
  auto t2 = [&table](double m) {
    Jet2 x(Jet1(m, 0), 0);
    x.v[0] = Jet1(1.0);
    return table(x).v[0].v[0];
  };
  double table_jump = 0.0;
  for (std::size_t i = 1; i + 1 < table.size(); ++i) {
    table_jump = std::max(table_jump, ascendo_test::jump(t2, table.mach()[i], 1e-4));
  }
  EXPECT_GT(table_jump, 1.0);
}

TEST(CdFit, JetDerivativesMatchFiniteDifferences) {
  const SmoothCd& cd = paper_fit().model;
  const double h = 1e-6;
  for (double m = -0.5; m <= 11.0; m += 0.0517) {
    const Jet1 j = cd(Jet1(m, 0));
    const double fd1 = (cd(m + h) - cd(m - h)) / (2 * h);
    EXPECT_NEAR(j.v[0], fd1, 1e-6) << "M=" << m;
    const double fd2 = (cd(Jet1(m + h, 0)).v[0] - cd(Jet1(m - h, 0)).v[0]) / (2 * h);
    EXPECT_NEAR(second_derivative(cd, m), fd2, 1e-4 * (1.0 + std::abs(fd2))) << "M=" << m;
  }
}

TEST(CdFit, DeterministicAndRoundTripsThroughJson) {
  const CdFitResult a = fit_cd(CdTable::from_csv(kTable));
  const CdFitResult b = fit_cd(CdTable::from_csv(kTable));
  EXPECT_EQ(a.model.spline().coefficients(), b.model.spline().coefficients());
  const std::string ja = cd_fit_json(a, "ascendo fit --cd x");
  EXPECT_EQ(ja, cd_fit_json(b, "ascendo fit --cd x"));
  const std::string path = ::testing::TempDir() + "ascendo_cd_fit_roundtrip.json";
  write_text_file(path, ja);
  const SmoothCd loaded = SmoothCd::from_json(path);
  EXPECT_EQ(loaded.spline().coefficients(), a.model.spline().coefficients());
  EXPECT_EQ(loaded.spline().breakpoints(), a.model.spline().breakpoints());
  for (double m = 0.0; m < 12.0; m += 0.01) EXPECT_EQ(loaded(m), a.model(m));
}

TEST(CdFit, ShippedFitFileIsCurrentAndLoads) {
  // data/fits/cd_paper.json must be what `ascendo fit` makes from the shipped table.
  const SmoothCd shipped = SmoothCd::from_json(kShipped);
  const SmoothCd& fresh = paper_fit().model;
  ASSERT_EQ(shipped.spline().coefficients().size(), fresh.spline().coefficients().size());
  for (double m = 0.0; m <= 10.0; m += 0.01) EXPECT_NEAR(shipped(m), fresh(m), 1e-12) << m;
}

void expect_error(const std::string& text, const std::string& needle) {
  const std::string path = ::testing::TempDir() + "ascendo_cd_fit_bad.json";
  std::ofstream(path) << text;
  try {
    SmoothCd::from_json(path);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(CdFit, LoaderRejectsBadFilesNamingFileAndKey) {
  const std::string head = R"({"format": "ascendo-fit/1", "kind": "cd_mach", "model": )";
  expect_error("{", "not valid JSON");
  expect_error(R"({"format": "other", "kind": "cd_mach"})", "format");
  expect_error(R"({"format": "ascendo-fit/1", "kind": "atmosphere"})", "kind");
  expect_error(head + "{}}", "model.cd: missing");
  expect_error(head + R"({"cd": {"degree": 3, "breakpoints": [0, 1, 2, 3], "coefficients": [0.1, 0.1, 0.1, 0.2, 0.3, 0.3]}}})",
               "flat ends");
  expect_error(head + R"({"cd": {"degree": 3, "breakpoints": [0, 1, 2, 3], "coefficients": [-0.1, -0.1, -0.1, 0.2, 0.2, 0.2]}}})",
               "negative");
  expect_error(head + R"({"cd": {"degree": 3, "breakpoints": [0, 1, 2, 3], "coefficients": [0.1, 0.1]}}})",
               "coefficients");
  expect_error(head + R"({"cd": {"degree": 2, "breakpoints": [0, 1], "coefficients": [0.1]}}})",
               "degree");
  expect_error(head + R"({"cd": {"degree": 3, "breakpoints": [0, "a"], "coefficients": [0.1]}}})",
               "model.cd.breakpoints[1]");
  try {
    SmoothCd::from_json(::testing::TempDir() + "ascendo_no_such_fit.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(CdFit, RejectsBadOptionsAndTables) {
  const CdTable table = CdTable::from_csv(kTable);
  CdFitOptions o;
  o.node_weights = {1.0, 2.0};
  EXPECT_THROW(fit_cd(table, o), InputError);
  o = {};
  o.knots_per_interval = 0;
  EXPECT_THROW(fit_cd(table, o), InputError);
  o = {};
  o.loss = {LossKind::kHuber, -1.0};
  EXPECT_THROW(fit_cd(table, o), InputError);
  // A non-monotone table never reaches the fit: CdTable rejects it with file and row.
  const std::string path = ::testing::TempDir() + "ascendo_cd_nonmono.csv";
  std::ofstream(path) << "mach,cd\n0,0.1\n1,0.3\n0.9,0.2\n";
  try {
    fit_cd(CdTable::from_csv(path));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": row 3 (line 4)"), std::string::npos) << e.what();
  }
}

TEST(CdFit, NodeWeightsPullTheFitTowardsANode) {
  const CdTable table = CdTable::from_csv(kTable);
  CdFitOptions o;
  o.smoothing = 1e-4;  // stiff enough that the peak is visibly rounded
  const double peak = 0.34;
  const double e_plain = std::abs(fit_cd(table, o).model(1.0) - peak);
  o.node_weights.assign(table.size(), 1.0);
  o.node_weights[6] = 100.0;  // the M = 1.0 row
  const double e_weighted = std::abs(fit_cd(table, o).model(1.0) - peak);
  EXPECT_LT(e_weighted, 0.5 * e_plain);
}

}  // namespace
