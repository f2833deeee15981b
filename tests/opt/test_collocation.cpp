// Hermite–Simpson transcription: AD types against analytic derivatives, the
// stitched NLP against finite differences, the linear-tangent known answer, and
// failed solves that return a status instead of crashing.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "ascendo/opt/autodiff.hpp"
#include "ascendo/opt/nlp.hpp"
#include "ascendo/opt/solver.hpp"
#include "derivative_check.hpp"
#include "linear_tangent.hpp"

namespace {

using namespace ascendo::opt;

template <class T>
T test_function(const T* x) {
  using std::atan2;
  using std::exp;
  using std::log;
  using std::pow;
  using std::sin;
  using std::sqrt;
  return sin(x[0] * x[1]) + exp(x[2] / x[0]) * sqrt(x[1]) + atan2(x[2], x[1]) * log(x[0]) +
         pow(x[1], 1.7) / (1.0 + x[2] * x[2]);
}

TEST(OptAutodiff, HyperHessianMatchesFiniteDifferencesOfDualGradient) {
  const double x0[3] = {1.3, 0.7, -0.4};
  Hyper<3> xh[3];
  for (int i = 0; i < 3; ++i) xh[i] = Hyper<3>::variable(x0[i], i);
  const Hyper<3> fh = test_function(xh);
  EXPECT_NEAR(fh.a, test_function(x0), 1e-14);
  for (int j = 0; j < 3; ++j) {
    const double e = 1e-6;
    Dual<3> xp[3], xm[3];
    for (int i = 0; i < 3; ++i) {
      xp[i] = Dual<3>::variable(x0[i] + (i == j ? e : 0.0), i);
      xm[i] = Dual<3>::variable(x0[i] - (i == j ? e : 0.0), i);
    }
    const Dual<3> fp = test_function(xp), fm = test_function(xm);
    for (int i = 0; i < 3; ++i) {
      const double fd = (fp.v(i) - fm.v(i)) / (2 * e);
      EXPECT_NEAR(fh.hessian(i, j), fd, 1e-7 * (1.0 + std::fabs(fd))) << i << "," << j;
    }
    // Gradient against finite differences of the double function.
    double a[3] = {x0[0], x0[1], x0[2]}, b[3] = {x0[0], x0[1], x0[2]};
    a[j] += e;
    b[j] -= e;
    EXPECT_NEAR(fh.g(j), (test_function(a) - test_function(b)) / (2 * e), 1e-8);
  }
}

// Three outputs sharing subexpressions, an output that is an input, a constant
// output, x·x and x/x (one parent reached twice), constants on either side.
template <class T>
void three_outputs(const T* x, T* out) {
  using std::cos;
  using std::tanh;
  const T s = x[0] * x[0] - x[1] / x[1] + 2.0 / (1.0 + x[2] * x[1]);
  out[0] = test_function(x) * s;
  out[1] = x[1];
  out[2] = T(4.0);
  out[3] = cos(s) * tanh(x[2]) - 3.0 * x[0] + abs(x[2] - 1.0);
}

TEST(OptAutodiff, TapedWeightedHessianMatchesHyperAndFiniteDifferences) {
  const double x0[3] = {1.3, 0.7, -0.4};
  const double w[4] = {0.8, -2.0, 5.0, -1.7};
  double grad[3], hess[6];
  weighted_hessian<3, 4>(
      x0, w, [](const Taped<3>* x, Taped<3>* out) { three_outputs(x, out); }, grad, hess);
  // Independent formulation: Hyper's forward second-order sweep.
  Hyper<3> xh[3], oh[4];
  for (int i = 0; i < 3; ++i) xh[i] = Hyper<3>::variable(x0[i], i);
  three_outputs(xh, oh);
  Hyper<3> phi(0.0);
  for (int i = 0; i < 4; ++i) phi += w[i] * oh[i];
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(grad[i], phi.g(i), 1e-13 * (1.0 + std::fabs(phi.g(i)))) << i;
    for (int j = 0; j <= i; ++j, ++k)
      EXPECT_NEAR(hess[k], phi.hessian(i, j), 1e-12 * (1.0 + std::fabs(phi.hessian(i, j))))
          << i << "," << j;
  }
  // Finite differences of the Dual gradient of φ.
  const auto dual_grad = [&](const double* x) {
    Dual<3> xd[3], od[4];
    for (int i = 0; i < 3; ++i) xd[i] = Dual<3>::variable(x[i], i);
    three_outputs(xd, od);
    Dual<3> p(0.0);
    for (int i = 0; i < 4; ++i) p += w[i] * od[i];
    return p.v;
  };
  for (int j = 0; j < 3; ++j) {
    const double e = 1e-6;
    double a[3] = {x0[0], x0[1], x0[2]}, b[3] = {x0[0], x0[1], x0[2]};
    a[j] += e;
    b[j] -= e;
    const Eigen::Vector3d fd = (dual_grad(a) - dual_grad(b)) / (2 * e);
    for (int i = j; i < 3; ++i)
      EXPECT_NEAR(hess[i * (i + 1) / 2 + j], fd(i), 1e-7 * (1.0 + std::fabs(fd(i)))) << i << "," << j;
  }
  // The tape is reused: a second recording at another point gives that point's answer.
  const double x1[3] = {0.9, 1.1, 0.3};
  weighted_hessian<3, 4>(
      x1, w, [](const Taped<3>* x, Taped<3>* out) { three_outputs(x, out); }, grad, hess);
  for (int i = 0; i < 3; ++i) xh[i] = Hyper<3>::variable(x1[i], i);
  three_outputs(xh, oh);
  phi = Hyper<3>(0.0);
  for (int i = 0; i < 4; ++i) phi += w[i] * oh[i];
  EXPECT_NEAR(hess[5], phi.hessian(2, 2), 1e-12 * (1.0 + std::fabs(phi.hessian(2, 2))));
  EXPECT_NEAR(grad[0], phi.g(0), 1e-13 * (1.0 + std::fabs(phi.g(0))));
}

// Structural sparsity by hand: x0·x1 couples x0 with x1 only, sin(x2) x2 with
// itself, x0/x3 x0 with x3 and x3 with itself, a sum with constants nothing, and
// fmax keeps both operands whichever value it takes (a branch chosen by value must
// not drop a dependency).
TEST(OptAutodiff, StructuralSparsityOfElementaryOperations) {
  const double x[4] = {0.3, -1.2, 0.7, 2.0};
  LocalSparsity<4, 4> s;
  add_structural_sparsity<4, 4>(x, [](const Structural<4>* in, Structural<4>* out) {
    using std::sin;
    out[0] = in[0] * in[1];
    out[1] = 2.0 * sin(in[2]) + 1.0;
    out[2] = in[0] / in[3];
    out[3] = fmax(in[0], in[1]) + 3.0 * in[2] - in[2] * 0.0;
  }, s);
  EXPECT_EQ(s.jacobian[0].to_ulong(), 0b0011u);
  EXPECT_EQ(s.jacobian[1].to_ulong(), 0b0100u);
  EXPECT_EQ(s.jacobian[2].to_ulong(), 0b1001u);
  EXPECT_EQ(s.jacobian[3].to_ulong(), 0b0111u);
  EXPECT_EQ(s.hessian[0].to_ulong(), 0b1010u);  // (x0, x1), (x0, x3)
  EXPECT_EQ(s.hessian[1].to_ulong(), 0b0001u);
  EXPECT_EQ(s.hessian[2].to_ulong(), 0b0100u);
  EXPECT_EQ(s.hessian[3].to_ulong(), 0b1001u);
}

TEST(OptNlp, JacobianAndHessianMatchFiniteDifferences) {
  Problem p = lt::make_problem(4);
  // A Lagrange term too, so that the cost Hessian and the phase time are exercised.
  const auto ph = PhaseHandle<4, 1, 0>{0};
  p.add_lagrange_cost(ph, "pitch effort", [](const auto&, const auto* x, const auto* u, const auto*) {
    using std::sin;
    return sin(u[0]) * u[0] + 1e-8 * x[2] * x[3];
  });
  // Free the duration so that time derivatives are exercised.
  const PhaseLayout& L = p.phase(ph);
  p.set_bounds({L.duration, 1}, {50.0}, {150.0});
  Nlp nlp(p, true);  // the structural pattern: every entry it leaves out must be zero
  derivative_check::expect_matches_differences_near_start(nlp, 7, 0.7, "separated");
}

/// Largest |pitch - analytic pitch| over every node and midpoint.
double pitch_error(const SolveResult& r, const std::array<double, 2>& law) {
  double err = 0.0;
  const PhaseTrajectory& p = r.phases.front();
  for (std::size_t j = 0; j < p.time_s.size(); ++j) {
    const double th = std::atan(std::tan(law[0]) - law[1] * p.time_s[j]);
    err = std::max(err, std::fabs(p.control[j](0) - th));
  }
  return err;
}

TEST(OptLinearTangent, CollocationMatchesAnalyticLaw) {
  const auto law = lt::analytic_law();
  // The law itself meets the boundary conditions (independent RK4 check).
  const lt::Vec4 xf = lt::fly_law(law[0], law[1]);
  ASSERT_NEAR(xf(1), lt::kYf, 1e-6);
  ASSERT_NEAR(xf(3), 0.0, 1e-8);

  double prev = 0.0;
  for (int segments : {10, 20, 40}) {
    for (HessianMode mode : {HessianMode::kExact, HessianMode::kLimitedMemory}) {
      SolverOptions o;
      o.hessian = mode;
      // L-BFGS stalls near 1e-10 (its curvature model is not exact): 1e-8 for it.
      o.tolerance = mode == HessianMode::kExact ? 1e-10 : 1e-8;
      const SolveResult r = solve(lt::make_problem(segments), o);
      ASSERT_EQ(r.status, SolveStatus::kSolved) << r.brief_report();
      const double err = pitch_error(r, law);
      const double vx_err = std::fabs(-r.objective - xf(2));
      std::printf("segments %d %s: max pitch error %.3e rad, vx(tf) error %.3e m/s, %d iterations\n",
                  segments, mode == HessianMode::kExact ? "exact" : "L-BFGS", err, vx_err,
                  r.iterations);
      // Hermite–Simpson: the control error falls at least as h^2 (observed ~h^3) and
      // the final speed, a state, as h^4.
      const double h_ratio = 10.0 / segments;
      if (mode == HessianMode::kExact) {
        EXPECT_LT(err, 1e-5 * h_ratio * h_ratio);
        EXPECT_LT(vx_err, 1e-2 * std::pow(h_ratio, 4));
        if (prev > 0.0) {
          EXPECT_LT(err, prev / 3.0) << "no convergence with the mesh";
        }
        prev = err;
      } else {
        EXPECT_LT(err, 1e-5 * h_ratio * h_ratio);
      }
      // tan(pitch) is linear in time: the state interpolant meets the final condition.
      const Eigen::VectorXd x_end = r.phases.front().state_at(lt::kTf);
      EXPECT_NEAR(x_end(1), lt::kYf, 1e-3);
    }
  }
}

TEST(OptFailure, IterationLimitReturnsStatusAndLastIterate) {
  SolverOptions o;
  o.max_iterations = 2;
  const SolveResult r = solve(lt::make_problem(10), o);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(r.ipopt_status, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(r.iterations, 2);
  EXPECT_FALSE(r.solved());
  EXPECT_GT(r.max_constraint_violation, 1e-6);
  ASSERT_EQ(r.phases.size(), 1u);
  EXPECT_EQ(r.phases.front().time_s.size(), 21u);
}

TEST(OptFailure, InfeasibleProblemIsReportedNotThrown) {
  Problem p = lt::make_problem(8);
  // Pitch limited to +-5 deg: the thrust cannot hold 30 km against gravity.
  const PhaseLayout L = p.phases().front();
  for (int j = 0; j < L.points(); ++j) p.set_bounds(L.control(j), {-0.087}, {0.087});
  SolverOptions o;
  o.max_iterations = 300;
  const SolveResult r = solve(p, o);
  EXPECT_FALSE(r.solved()) << r.brief_report();
  EXPECT_GT(r.max_constraint_violation, 1e-3);
  EXPECT_FALSE(r.worst_constraint.empty());
}

TEST(OptFailure, NonFiniteModelDoesNotCrash) {
  Problem p = lt::make_problem(6);
  const auto ph = PhaseHandle<4, 1, 0>{0};
  // log of a negative number for any pitch below 0.3 rad.
  p.add_lagrange_cost(ph, "bad", [](const auto&, const auto*, const auto* u, const auto*) {
    using std::log;
    return log(u[0] - 0.6);
  });
  const SolveResult r = solve(p, SolverOptions{});
  std::printf("non-finite model: %s\n", r.brief_report().c_str());
  EXPECT_FALSE(r.solved());
  EXPECT_FALSE(r.ipopt_status.empty());
}

// The progress callback sees every iteration once, numbered from the starting point,
// and its last objective (Ipopt's, scaled back to SI) is the one solve() evaluates itself
// at the final iterate; the callback does not change the solve, nor does one that throws.
TEST(OptProgress, CalledOncePerIterationWithTheObjectiveInSI) {
  const Problem p = lt::make_problem(10);
  ASSERT_NE(p.objective_scale(), 1.0);  // so that a missing rescaling shows
  std::vector<IterationProgress> seen;
  SolverOptions o;
  o.progress = [&](const IterationProgress& s) { seen.push_back(s); };
  const SolveResult r = solve(p, o);
  ASSERT_TRUE(r.solved()) << r.brief_report();
  ASSERT_EQ(seen.size(), static_cast<std::size_t>(r.iterations) + 1);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_EQ(seen[k].iteration, static_cast<int>(k));
    EXPECT_TRUE(std::isfinite(seen[k].objective) && std::isfinite(seen[k].constraint_violation));
  }
  EXPECT_NEAR(seen.back().objective, r.objective, 1e-9 * std::fabs(r.objective));
  EXPECT_LT(seen.back().constraint_violation, o.constraint_tolerance);
  const SolveResult plain = solve(p, SolverOptions{});
  EXPECT_EQ(plain.iterations, r.iterations);
  EXPECT_EQ(plain.objective, r.objective);
  o.progress = [](const IterationProgress&) { throw std::runtime_error("display failed"); };
  const SolveResult thrown = solve(p, o);
  EXPECT_TRUE(thrown.solved());
  EXPECT_EQ(thrown.iterations, r.iterations);
}

TEST(OptOptions, InvalidOptionsThrowInputError) {
  SolverOptions o;
  o.tolerance = -1.0;
  EXPECT_FALSE(o.is_valid());
  EXPECT_THROW(solve(lt::make_problem(4), o), ascendo::InputError);
}

}  // namespace
