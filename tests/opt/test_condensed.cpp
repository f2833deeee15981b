// The compressed Hermite–Simpson program (CondensedNlp): its derivatives against
// finite differences of its own functions, its optimum and multipliers against the
// separated form's, and a midpoint state bound the compressed form cannot impose.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "ascendo/opt/condensed.hpp"
#include "ascendo/opt/nlp.hpp"
#include "ascendo/opt/solver.hpp"
#include "derivative_check.hpp"
#include "linear_tangent.hpp"

namespace {

using namespace ascendo::opt;

// The linear-tangent problem with a free duration, a Lagrange cost that reads the
// states (so the cost reads the eliminated midpoint states too) and a path
// constraint at nodes and midpoints.
Problem test_problem(int segments) {
  Problem p = lt::make_problem(segments);
  const auto ph = PhaseHandle<4, 1, 0>{0};
  p.add_lagrange_cost(ph, "effort", [](const auto&, const auto* x, const auto* u, const auto*) {
    using std::sin;
    return sin(u[0]) * u[0] + 1e-7 * x[2] * x[3] + 1e-3 * (x[3] / 100.0) * (x[3] / 100.0);
  });
  p.add_path_constraint<4, 1, 0, 1>(
      ph, "speed",
      [](const auto&, const auto* x, const auto*, const auto*, auto* out) { out[0] = x[2] * x[2] / 1e3 + x[3]; },
      {-kInf}, {1e5}, {1e3},
      PathPoints::kNodesAndMidpoints);
  const PhaseLayout& L = p.phase(ph);
  p.set_bounds({L.duration, 1}, {50.0}, {150.0});
  return p;
}

TEST(Condensed, EliminatesTheMidpointStatesAndTheirRows) {
  Problem p = test_problem(6);
  Nlp nlp(p);
  CondensedNlp cn(nlp);
  // 4 states at each of 6 midpoints, and their 4 Hermite rows per segment.
  EXPECT_EQ(cn.num_variables(), nlp.num_variables() - 24);
  EXPECT_EQ(cn.num_constraints(), nlp.num_constraints() - 24);
  const PhaseLayout& L = p.phases().front();
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 4; ++i)
      EXPECT_NE(std::find(cn.eliminated_variables().begin(), cn.eliminated_variables().end(), L.state(2 * k + 1)[i]),
                cn.eliminated_variables().end());
  // At any point the expanded midpoint states satisfy their Hermite rows.
  std::vector<double> y(cn.num_variables()), z(nlp.num_variables()), g(nlp.num_constraints());
  cn.starting_point(y.data());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  for (double& v : y) v += U(rng);
  ASSERT_TRUE(cn.expand(y.data(), z.data()));
  ASSERT_TRUE(nlp.constraints(z.data(), g.data()));
  for (int r : cn.eliminated_rows()) EXPECT_NEAR(g[r], 0.0, 1e-12) << nlp.constraint_name(r);
}

TEST(Condensed, DerivativesMatchFiniteDifferences) {
  for (bool structural : {false, true}) {
    Problem p = test_problem(5);
    Nlp nlp(p, structural);
    CondensedNlp cn(nlp);
    std::vector<double> y(cn.num_variables());
    cn.starting_point(y.data());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-0.2, 0.2);
    for (double& v : y) v += U(rng);
    std::vector<double> lambda(cn.num_constraints());
    for (double& v : lambda) v = 5.0 * U(rng);
    derivative_check::expect_matches_differences(cn, y, lambda, 0.6, structural ? "structural" : "dense");
  }
}

TEST(Condensed, ReachesTheSeparatedOptimumAndItsMultipliers) {
  const Problem p = test_problem(20);
  SolverOptions o;
  o.tolerance = 1e-11;
  o.transcription = Transcription::kSeparated;
  const SolveResult sep = solve(p, o);
  o.transcription = Transcription::kCompressed;
  const SolveResult cmp = solve(p, o);
  ASSERT_EQ(sep.status, SolveStatus::kSolved) << sep.brief_report();
  ASSERT_EQ(cmp.status, SolveStatus::kSolved) << cmp.brief_report();
  EXPECT_EQ(sep.transcription, "separated");
  EXPECT_EQ(cmp.transcription, "compressed");
  std::printf("separated %d iterations, compressed %d; objectives %.15g, %.15g\n", sep.iterations, cmp.iterations,
              sep.objective, cmp.objective);
  EXPECT_NEAR(cmp.objective, sep.objective, 1e-9 * std::fabs(sep.objective));
  ASSERT_EQ(cmp.z.size(), sep.z.size());
  for (std::size_t i = 0; i < sep.z.size(); ++i)
    EXPECT_NEAR(cmp.z[i], sep.z[i], 1e-6 * p.scale()[i]) << "variable " << i;
  // Every row's multiplier, the Hermite rows' recovered from stationarity in the
  // midpoint states: compared in the canonical units of the row.
  Nlp nlp(p);
  ASSERT_EQ(cmp.constraint_multipliers.size(), sep.constraint_multipliers.size());
  double largest = 0.0;
  for (double v : sep.constraint_multipliers) largest = std::max(largest, std::fabs(v));
  for (std::size_t r = 0; r < sep.constraint_multipliers.size(); ++r)
    EXPECT_NEAR(cmp.constraint_multipliers[r], sep.constraint_multipliers[r], 1e-5 * largest)
        << nlp.constraint_name(static_cast<int>(r));
}

TEST(Condensed, WarmStartFromTheSeparatedAnswerStaysThere) {
  const Problem p = test_problem(20);
  SolverOptions o;
  o.tolerance = 1e-10;
  o.transcription = Transcription::kSeparated;
  const SolveResult sep = solve(p, o);
  ASSERT_TRUE(sep.solved());
  o.transcription = Transcription::kCompressed;
  const SolveResult warm = solve(p, o, WarmStart::from(sep));
  ASSERT_TRUE(warm.solved()) << warm.brief_report();
  EXPECT_TRUE(warm.warm_started);
  EXPECT_LE(warm.iterations, 3) << "the separated optimum, restricted, is the compressed one";
  EXPECT_NEAR(warm.objective, sep.objective, 1e-9 * std::fabs(sep.objective));
}

TEST(Condensed, AMidpointStateOutsideItsBoundsIsSolvedAgainSeparated) {
  // The vertical speed rises and falls on the way to y(tf) = yf, vy(tf) = 0: a cap below
  // its peak is active over an arc; the compressed form bounds the nodes only.
  SolverOptions o;
  o.tolerance = 1e-10;
  o.transcription = Transcription::kSeparated;
  const SolveResult free_ = solve(lt::make_problem(12), o);
  ASSERT_TRUE(free_.solved());
  double peak = 0.0;
  for (const auto& x : free_.phases.front().state) peak = std::max(peak, x(3));
  const double cap = 0.93 * peak;
  Problem p = lt::make_problem(12);
  const PhaseLayout L = p.phases().front();
  for (int j = 1; j < L.points(); ++j) p.set_bounds({L.state(j)[3], 1}, {-kInf}, {cap});
  const SolveResult sep = solve(p, o);
  o.transcription = Transcription::kCompressed;
  const SolveResult cmp = solve(p, o);
  ASSERT_TRUE(sep.solved()) << sep.brief_report();
  ASSERT_TRUE(cmp.solved()) << cmp.brief_report();
  EXPECT_EQ(cmp.transcription, "compressed, then separated");
  EXPECT_NEAR(cmp.objective, sep.objective, 1e-8 * std::fabs(sep.objective));
  for (const auto& x : cmp.phases.front().state) EXPECT_LE(x(3), cap + 1e-6);
}

}  // namespace
