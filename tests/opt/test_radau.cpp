// Legendre–Gauss–Radau collocation: the rule against its published values and the
// polynomial exactness that defines it, the transcription's derivatives against finite
// differences, its quadrature against an analytic integral, and the linear-tangent
// problem against the analytic law, converging faster with the mesh than
// Hermite–Simpson.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/opt/mesh.hpp"
#include "ascendo/opt/nlp.hpp"
#include "ascendo/opt/radau.hpp"
#include "ascendo/opt/solver.hpp"
#include "derivative_check.hpp"
#include "drift_problem.hpp"
#include "linear_tangent.hpp"

namespace {

using namespace ascendo::opt;

double power(double r, int p) { return p == 0 ? 1.0 : std::pow(r, p); }

TEST(RadauRule, ThreePointsMatchThePublishedRule) {
  // Abramowitz & Stegun 25.4.31 (on [−1, 1] with r_0 = −1): (1 ∓ √6)/5, weights
  // 2/9 and (16 ± √6)/18.
  const auto q = radau_rule(3);
  const double s6 = std::sqrt(6.0);
  EXPECT_EQ(q->root[0], -1.0);
  EXPECT_NEAR(q->root[1], (1.0 - s6) / 5.0, 1e-15);
  EXPECT_NEAR(q->root[2], (1.0 + s6) / 5.0, 1e-15);
  EXPECT_NEAR(q->weight[0], 2.0 / 9.0, 1e-15);
  EXPECT_NEAR(q->weight[1], (16.0 + s6) / 18.0, 1e-15);
  EXPECT_NEAR(q->weight[2], (16.0 - s6) / 18.0, 1e-15);
  const auto two = radau_rule(2);  // −1, 1/3; weights 1/2, 3/2
  EXPECT_NEAR(two->root[1], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(two->weight[0], 0.5, 1e-15);
  EXPECT_NEAR(two->weight[1], 1.5, 1e-15);
}

TEST(RadauRule, ExactForThePolynomialsOfItsDegree) {
  for (int K = 1; K <= kMaxRadauPoints; ++K) {
    const auto q = radau_rule(K);
    ASSERT_EQ(static_cast<int>(q->root.size()), K);
    for (int i = 1; i < K; ++i) EXPECT_GT(q->root[i], q->root[i - 1]) << K;
    EXPECT_LT(q->root.back(), 1.0);
    // Quadrature: exact up to degree 2K − 2, not at 2K − 1.
    for (int p = 0; p <= 2 * K - 1; ++p) {
      double sum = 0.0;
      for (int i = 0; i < K; ++i) sum += q->weight[i] * power(q->root[i], p);
      const double exact = p % 2 == 0 ? 2.0 / (p + 1) : 0.0;
      if (p <= 2 * K - 2) {
        EXPECT_NEAR(sum, exact, 1e-13) << "K " << K << " degree " << p;
      } else if (K <= 8) {
        EXPECT_GT(std::fabs(sum - exact), 1e-5) << "K " << K << " exact beyond its degree";
      }
    }
    // Differentiation on the K + 1 state points: exact up to degree K.
    for (int p = 0; p <= K; ++p)
      for (int i = 0; i < K; ++i) {
        double d = 0.0;
        for (int l = 0; l <= K; ++l) d += q->d(i, l) * power(l < K ? q->root[l] : 1.0, p);
        const double exact = p == 0 ? 0.0 : p * power(q->root[i], p - 1);
        EXPECT_NEAR(d, exact, 1e-10 * (1.0 + std::fabs(exact))) << "K " << K << " degree " << p << " point " << i;
      }
    // The control polynomial's end value and the bases: exact up to degree K − 1 (K).
    for (int p = 0; p < K; ++p) {
      double e = 0.0;
      for (int i = 0; i < K; ++i) e += q->end_control[i] * power(q->root[i], p);
      EXPECT_NEAR(e, 1.0, 1e-11) << "K " << K << " degree " << p;
    }
    const double r = 0.37;
    const std::vector<double> ls = q->state_basis(r), lc = q->control_basis(r);
    double xs = 0.0, xc = 0.0;
    for (int l = 0; l <= K; ++l) xs += ls[l] * power(l < K ? q->root[l] : 1.0, K);
    for (int l = 0; l < K; ++l) xc += lc[l] * power(q->root[l], K - 1);
    EXPECT_NEAR(xs, power(r, K), 1e-11) << K;
    EXPECT_NEAR(xc, power(r, K - 1), 1e-11) << K;
  }
}

TEST(RadauRule, OutOfRangeRejected) {
  Problem p;
  PhaseSpec s = [] {
    PhaseSpec x;
    x.name = "burn";
    x.collocation = Collocation::kRadau;
    x.state_lower = {-1.0, -1.0, -1.0, -1.0};
    x.state_upper = {1.0, 1.0, 1.0, 1.0};
    x.state_scale = {1.0, 1.0, 1.0, 1.0};
    x.control_lower = {-1.0};
    x.control_upper = {1.0};
    x.control_scale = {1.0};
    return x;
  }();
  for (int K : {0, kMaxRadauPoints + 1}) {
    s.radau_points = K;
    try {
      p.add_phase(s, lt::Dynamics{});
      ADD_FAILURE() << "K = " << K << " accepted";
    } catch (const ascendo::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("phase burn.radau_points"), std::string::npos) << e.what();
    }
  }
}

TEST(RadauCollocation, DerivativesMatchFiniteDifferences) {
  for (int K : {1, 3, 4, -2}) {
    // K = −2: two points per segment on a non-uniform mesh (each segment its own h_k).
    const std::vector<double> mesh = K < 0 ? std::vector<double>{0.0, 0.2, 0.55, 1.0} : std::vector<double>{};
    K = std::abs(K);
    Problem p = lt::make_problem(3, Collocation::kRadau, K, mesh);
    const auto ph = PhaseHandle<4, 1, 0>{0};
    p.add_lagrange_cost(ph, "pitch effort", [](const auto& t, const auto* x, const auto* u, const auto*) {
      using std::sin;
      return sin(u[0]) * u[0] + 1e-8 * x[2] * x[3] + 1e-4 * t * u[0];
    });
    p.add_path_constraint<4, 1, 0, 1>(
        ph, "speed-pitch", [](const auto& t, const auto* x, const auto* u, const auto*, auto* g) {
          using std::cos;
          g[0] = x[2] * cos(u[0]) + 1e-3 * t * x[3];
        },
        {-1e9}, {1e9}, {1e3});
    const PhaseLayout& L = p.phase(ph);
    EXPECT_EQ(L.points(), 3 * K + 1);
    p.set_bounds({L.duration, 1}, {50.0}, {150.0});  // time derivatives exercised
    for (bool structural : {false, true}) {
      Nlp nlp(p, structural);
      derivative_check::expect_matches_differences_near_start(
          nlp, 11, 0.7,
          "Radau K = " + std::to_string(K) + (mesh.empty() ? "" : ", non-uniform") + (structural ? ", structural" : ", dense"));
    }
  }
}

struct Still {
  static constexpr int kStates = 1, kControls = 0, kParams = 0;
  template <class T>
  void operator()(const T&, const T*, const T*, const T*, T* dx) const { dx[0] = T(0.0); }
};

// ∫_1^3 e^(t/2) cos t dt by the phase's quadrature against its closed form, on a
// non-uniform mesh: the weights (h_k w_i / 2) and the points' times.
TEST(RadauCollocation, LagrangeCostIsTheRadauQuadrature) {
  const auto F = [](double t) { return std::exp(0.5 * t) * (0.5 * std::cos(t) + std::sin(t)) / 1.25; };
  const double exact = F(3.0) - F(1.0);
  double previous = HUGE_VAL;
  for (int K : {2, 3, 5}) {
    Problem p;
    PhaseSpec s;
    s.name = "hold";
    s.segments = 3;
    s.mesh = {0.0, 0.2, 0.7, 1.0};
    s.collocation = Collocation::kRadau;
    s.radau_points = K;
    s.start_time_lower_s = s.start_time_upper_s = 1.0;
    s.duration_lower_s = s.duration_upper_s = 2.0;
    s.state_lower = {-1.0};
    s.state_upper = {1.0};
    s.state_scale = {1.0};
    const auto ph = p.add_phase(s, Still{});
    p.add_lagrange_cost(ph, "e^(t/2) cos t", [](const auto& t, const auto*, const auto*, const auto*) {
      using std::cos;
      using std::exp;
      return exp(0.5 * t) * cos(t);
    });
    Nlp nlp(p, false);
    std::vector<double> y(nlp.num_variables());
    nlp.starting_point(y.data());
    double f = 0.0;
    ASSERT_TRUE(nlp.objective(y.data(), f));
    const double err = std::fabs(f * p.objective_scale() - exact);
    std::printf("K %d: quadrature error %.3e\n", K, err);
    EXPECT_LT(err, previous / 50.0) << K;
    EXPECT_LT(err, 0.02) << K;
    previous = err;
  }
  EXPECT_LT(previous, 1e-9);
}

// Largest |pitch − analytic pitch| over the collocation points (every point but a
// Radau phase's last).
double pitch_error(const Problem& p, const SolveResult& r, const std::array<double, 2>& law) {
  const PhaseLayout& L = p.phases().front();
  double err = 0.0;
  for (int j = 0; j < L.points(); ++j) {
    if (!L.collocated(j)) continue;
    const double t = r.z[L.start_time] + L.tau(j) * r.z[L.duration];
    const double th = std::atan(std::tan(law[0]) - law[1] * t);
    err = std::max(err, std::fabs(r.z[L.control(j)[0]] - th));
  }
  return err;
}

TEST(RadauCollocation, LinearTangentConvergesFasterThanHermiteSimpson) {
  const auto law = lt::analytic_law();
  const double vx = lt::fly_law(law[0], law[1])(2);
  const double th_end = std::atan(std::tan(law[0]) - law[1] * lt::kTf);
  SolverOptions o;
  o.tolerance = 1e-12;
  double prev_vx = 0.0, prev_end = 0.0;
  for (int segments : {8, 16, 32}) {
    // The same points per phase: K = 3 Radau on N segments (3N + 1), Hermite–Simpson on 1.5 N.
    const Problem radau = lt::make_problem(segments, Collocation::kRadau, 3);
    const Problem hs = lt::make_problem(3 * segments / 2);
    ASSERT_EQ(radau.phases().front().points(), hs.phases().front().points());
    const SolveResult r = solve(radau, o), h = solve(hs, o);
    ASSERT_EQ(r.status, SolveStatus::kSolved) << r.brief_report();
    ASSERT_EQ(h.status, SolveStatus::kSolved) << h.brief_report();
    const double r_vx = std::fabs(-r.objective - vx), h_vx = std::fabs(-h.objective - vx);
    const double r_th = pitch_error(radau, r, law), h_th = pitch_error(hs, h, law);
    const PhaseLayout& L = radau.phases().front();
    const double end = std::fabs(r.z[L.control(L.points() - 1)[0]] - th_end);
    std::printf("N %d: Radau vx error %.3e m/s, pitch %.3e rad, end pitch %.3e (%d it); "
                "HS(%d) vx %.3e, pitch %.3e (%d it)\n",
                segments, r_vx, r_th, end, r.iterations, 3 * segments / 2, h_vx, h_th, h.iterations);
    // The final speed (a state at the end): order 2K − 1 = 5 at least, HS order 4.
    EXPECT_LT(r_vx, h_vx) << segments;
    if (prev_vx > 0.0) {
      EXPECT_LT(r_vx, prev_vx / 32.0) << "order below 5 in the final speed";
    }
    prev_vx = r_vx;
    EXPECT_LT(r_th, 2e-4 * std::pow(8.0 / segments, 2)) << segments;
    // The end control is the last segment's control polynomial there (order K).
    if (prev_end > 0.0) {
      EXPECT_LT(end, prev_end / 6.0) << segments;
    }
    prev_end = end;
    // The trajectory between the points: node-midpoint-node triples of its polynomials.
    const PhaseTrajectory& ph = r.phases.front();
    EXPECT_EQ(ph.triples_per_segment, 3);
    ASSERT_EQ(static_cast<int>(ph.time_s.size()), 2 * 3 * segments + 1);
    for (double t : {13.7, 51.2, 88.8}) {
      const double th = std::atan(std::tan(law[0]) - law[1] * t);
      EXPECT_NEAR(ph.control_at(t)(0), th, end) << t;  // the polynomial between points: order K
    }
    EXPECT_NEAR(ph.state_at(lt::kTf)(1), lt::kYf, 1e-6);
  }
  EXPECT_LT(prev_vx, 1e-6);
}

// The segment error estimate reads a Radau phase's segments (K triples each).
TEST(RadauCollocation, SegmentErrorsFollowTheMesh) {
  SolverOptions o;
  o.tolerance = 1e-12;
  double prev = HUGE_VAL;
  for (int segments : {4, 8, 16}) {
    const Problem p = lt::make_problem(segments, Collocation::kRadau, 3);
    const SolveResult r = solve(p, o);
    ASSERT_TRUE(r.solved());
    const auto e = segment_errors(p, r);
    ASSERT_EQ(e.size(), 1u);
    ASSERT_EQ(static_cast<int>(e[0].size()), segments);
    double worst = 0.0;
    for (double v : e[0]) worst = std::max(worst, v);
    std::printf("N %d: worst Radau segment error %.3e\n", segments, worst);
    EXPECT_GT(worst, 0.0);
    EXPECT_LT(worst, prev / 5.0);
    prev = worst;
  }
}

}  // namespace

namespace {

// min ∫ (u0 − 1)² + (u1 − 2)² dt over D = 1 s, x(0) = 0, x(D) <= 0.5, u1 <= 1, with an
// inactive path constraint u0 − u1 <= 5: u0 = 0.5, u1 = 1, costate 1 (u1 unbounded
// at the last point, whose control the end-control row sets). The KKT conditions
// of the Radau program then give the defect row of collocation point i the multiplier
// w_i (the rule's weight) in magnitude and the bound of u1 there 2 h_k w_i / 2.
std::pair<Problem, SolveResult> radau_drift(const std::vector<double>& mesh) {
  Problem p;
  const auto h = drift::add(p, drift::spec(mesh, Collocation::kRadau));
  p.add_path_constraint<1, 2, 0, 1>(
      h, "spread", [](const auto&, const auto*, const auto* u, const auto*, auto* g) { g[0] = u[0] - u[1]; },
      {-kInf}, {5.0}, {1.0});
  // The last control is the control polynomial's end value (1): unbounded there, so that
  // its bound and the end-control row do not share one multiplier.
  const PhaseLayout& L = p.phase(h);
  p.set_bounds({L.control(L.points() - 1)[1], 1}, {-10.0}, {10.0});
  SolverOptions o;
  o.tolerance = 1e-10;
  SolveResult r = solve(p, o);
  return {std::move(p), std::move(r)};
}

TEST(RadauMeshWarmStart, CarriedMultipliersMatchTheClosedFormAndTheFinerSolve) {
  const auto [coarse, rc] = radau_drift(uniform_mesh(4));
  const auto [fine, rf] = radau_drift({0.0, 0.1, 0.25, 0.5, 0.6, 0.75, 0.875, 1.0});
  ASSERT_TRUE(rc.solved() && rf.solved());
  const std::optional<MeshWarmStart> w = refined_warm_start(place_on_mesh(coarse), rc, fine);
  ASSERT_TRUE(w);
  const PhaseLayout& L = fine.phases().front();
  const RadauRule& q = *L.radau;
  EXPECT_EQ(w->zero_rows, L.points() - 1);  // the path-constraint sites start at 0
  EXPECT_EQ(w->interpolated_rows, L.points() - 1);  // the defect rows
  for (int j = 0; j + 1 < L.points(); ++j) {
    const int k = j / 3;
    const double wi = q.weight[static_cast<std::size_t>(j % 3)];
    const double quad = 0.5 * wi * (L.node(k + 1) - L.node(k));
    const std::size_t u1 = static_cast<std::size_t>(L.control(j)[1]);
    EXPECT_NEAR(rf.bound_multipliers_upper[u1], 2.0 * quad, 1e-6) << "solved, point " << j;
    EXPECT_NEAR(w->start.bound_multipliers_upper[u1], 2.0 * quad, 1e-6) << "carried, point " << j;
    const std::size_t row = static_cast<std::size_t>(j);  // the defects are the first set
    EXPECT_NEAR(std::fabs(rf.constraint_multipliers[row]), wi, 1e-6) << "solved, point " << j;
    EXPECT_NEAR(w->start.constraint_multipliers[row], rf.constraint_multipliers[row], 1e-6) << "carried, point " << j;
  }
  const std::size_t xf = static_cast<std::size_t>(L.final_state()[0]);
  EXPECT_NEAR(rf.bound_multipliers_upper[xf], 1.0, 1e-6);
  EXPECT_NEAR(w->start.bound_multipliers_upper[xf], 1.0, 1e-6);
  // A Hermite–Simpson solve is not carried onto a Radau program.
  Problem hs;
  drift::add(hs, drift::spec(uniform_mesh(4)));
  EXPECT_FALSE(refined_warm_start(place_on_mesh(hs), rc, fine));
}

}  // namespace
