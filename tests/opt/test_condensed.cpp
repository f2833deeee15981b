// The compressed Hermite–Simpson program (CondensedNlp): its derivatives against
// finite differences of its own functions, its optimum and multipliers against the
// separated form's, and a midpoint state bound the compressed form cannot impose.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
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

// One state whose rate is finite for x >= 0 only: x' = u + sqrt(x) / 1000.
struct Fragile {
  static constexpr int kStates = 1, kControls = 1, kParams = 0;
  template <class T>
  void operator()(const T&, const T* x, const T* u, const T*, T* dx) const {
    using std::sqrt;
    dx[0] = u[0] + 1e-3 * sqrt(x[0]);
  }
};

TEST(Condensed, APointWithoutFiniteRatesAtItsMidpointsLeavesTheNextPointEvaluable) {
  Problem p;
  PhaseSpec s;
  s.segments = 2;
  s.duration_lower_s = s.duration_upper_s = 4.0;
  s.state_lower = {-kInf};
  s.state_upper = {kInf};
  s.state_scale = {1.0};
  s.control_lower = {-10.0};
  s.control_upper = {10.0};
  s.control_scale = {1.0};
  p.add_phase(s, Fragile{});
  Nlp nlp(p);
  CondensedNlp cn(nlp);
  ASSERT_EQ(cn.num_variables(), nlp.num_variables() - 2);
  const PhaseLayout& L = p.phases().front();
  // Kept variables: t0, D, then (x, u) at the nodes and u at the midpoints, in order.
  std::vector<double> full(nlp.num_variables(), 0.0), y(cn.num_variables()), g(cn.num_constraints());
  full[L.duration] = 4.0;
  for (int j = 0; j < L.points(); ++j) full[L.state(j)[0]] = 0.01;
  cn.restrict_variables(full.data(), y.data());
  ASSERT_TRUE(cn.constraints(y.data(), g.data())) << "x = 0.01 everywhere, u = 0";
  // Node controls -5 and +5 around the first midpoint: x_m = 0.01 + D (f_0 − f_1) / 16 < 0,
  // finite, but its rate is not.
  full[L.control(0)[0]] = -5.0;
  full[L.control(2)[0]] = 5.0;
  std::vector<double> bad(cn.num_variables()), z(nlp.num_variables());
  cn.restrict_variables(full.data(), bad.data());
  ASSERT_TRUE(cn.expand(bad.data(), z.data()));
  ASSERT_LT(z[L.state(1)[0]], 0.0);
  EXPECT_FALSE(cn.constraints(bad.data(), g.data()));
  // Back at a good point the stale negative midpoint must not matter.
  EXPECT_TRUE(cn.constraints(y.data(), g.data()));
  double f = 0.0;
  EXPECT_TRUE(cn.objective(y.data(), f));
}

// a z1 − z0² = 0, declared as the definition of z1 (true only for a = 1).
class Parabola final : public ConstraintSet {
 public:
  Parabola(double a, VarBlock z) : a_(a), z_(z) {}
  std::string name() const override { return "parabola"; }
  int size() const override { return 1; }
  void bounds(double* lo, double* hi) const override { *lo = *hi = 0.0; }
  void jacobian_structure(std::vector<Entry>& e) const override {
    e.emplace_back(0, z_[0]);
    e.emplace_back(0, z_[1]);
  }
  void hessian_structure(std::vector<Entry>& e) const override { e.emplace_back(z_[0], z_[0]); }
  bool evaluate(const double* z, double* g) const override {
    g[0] = a_ * z[z_[1]] - z[z_[0]] * z[z_[0]];
    return true;
  }
  bool jacobian(const double* z, double* v) const override {
    v[0] = -2.0 * z[z_[0]];
    v[1] = a_;
    return true;
  }
  bool hessian(const double*, const double* lambda, double* v) const override {
    v[0] = -2.0 * lambda[0];
    return true;
  }
  void definitions(std::vector<Entry>& e) const override { e.emplace_back(0, z_[1]); }

 private:
  double a_;
  VarBlock z_;
};

Problem parabola_problem(double a) {
  Problem p;
  const VarBlock z = p.add_variables("z", {-10.0, -10.0}, {10.0, 10.0}, {1.0, 1.0}, {0.5, 0.5});
  p.add_constraint(std::make_unique<Parabola>(a, z));
  p.add_function_cost<2>("distance to (1, 2)", {z[0], z[1]}, [](const auto* in) {
    return (in[0] - 1.0) * (in[0] - 1.0) + (in[1] - 2.0) * (in[1] - 2.0);
  });
  return p;
}

TEST(Condensed, AnyDefinitionIsEliminatedAndABrokenPromiseIsNot) {
  // min (z0 − 1)² + (z1 − 2)² on z1 = z0²: 2 z0³ − 3 z0 − 1 = 0, z0 = (1 + √3)/2.
  const Problem p = parabola_problem(1.0);
  Nlp nlp(p);
  CondensedNlp cn(nlp);
  EXPECT_EQ(cn.num_variables(), 1);
  EXPECT_EQ(cn.num_constraints(), 0);
  SolverOptions o;
  o.transcription = Transcription::kCompressed;
  o.tolerance = 1e-12;
  const SolveResult r = solve(p, o);
  ASSERT_TRUE(r.solved()) << r.brief_report();
  EXPECT_EQ(r.transcription, "compressed");
  const double z0 = 0.5 * (1.0 + std::sqrt(3.0));
  EXPECT_NEAR(r.z[0], z0, 1e-9);
  EXPECT_NEAR(r.z[1], z0 * z0, 1e-9);
  // The row's multiplier from stationarity in z1: 2 (z1 − 2) + λ = 0.
  EXPECT_NEAR(r.constraint_multipliers[0], -2.0 * (z0 * z0 - 2.0), 1e-8);
  // 2 z1 − z0² = 0 promises a unit coefficient and breaks it: nothing is eliminated.
  const Problem q = parabola_problem(2.0);
  Nlp nlp2(q);
  CondensedNlp cn2(nlp2);
  EXPECT_FALSE(cn2.eliminates_any());
  const SolveResult r2 = solve(q, o);
  ASSERT_TRUE(r2.solved()) << r2.brief_report();
  EXPECT_EQ(r2.transcription, "separated");
}

TEST(Condensed, DerivativesMatchFiniteDifferences) {
  for (bool structural : {false, true}) {
    Problem p = test_problem(5);
    Nlp nlp(p, structural);
    CondensedNlp cn(nlp);
    derivative_check::expect_matches_differences_near_start(cn, 11, 0.6, structural ? "structural" : "dense");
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
  o.session = std::make_shared<SolverSession>();
  const SolveResult cmp = solve(p, o);
  ASSERT_TRUE(sep.solved()) << sep.brief_report();
  ASSERT_TRUE(cmp.solved()) << cmp.brief_report();
  EXPECT_EQ(cmp.transcription, "compressed, then separated");
  EXPECT_FALSE(cmp.warm_started) << "the caller gave no warm start";
  // The separated re-solve has its own application: the session keeps the compressed one.
  EXPECT_EQ(o.session->solves(), 1);
  EXPECT_NEAR(cmp.objective, sep.objective, 1e-8 * std::fabs(sep.objective));
  for (const auto& x : cmp.phases.front().state) EXPECT_LE(x(3), cap + 1e-6);
}

}  // namespace
