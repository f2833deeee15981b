// Solve time of the paper's optimal ascent (tests/opt/ascent_fixture.hpp: the
// embedded case's mission with the fixture's models, the RK4 start at t = 15 s and
// the RK4 gravity-turn guess) from that guess, exact Hessian vs L-BFGS, per mesh.
// Each repetition builds the AscentProgram (steering cost, Table 3 target) and
// solves it; counters report Ipopt iterations. Results are recorded in
// docs/performance.md; run with --benchmark_repetitions=7 for medians.
// BM_RateHessian*: the second derivatives of one collocation point (the
// multiplier-weighted ascent dynamics over its 11 inputs) by the two AD types,
// Hyper (forward second order) and Taped (forward-over-reverse), same point, same
// weights, in the same process.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "ascendo/opt/condensed.hpp"
#include "ascendo/opt/nlp.hpp"
#include "ascent_fixture.hpp"
#include "rk4_reference.hpp"

namespace {

using namespace ascendo::opt;

void solve_paper(benchmark::State& state, HessianMode mode, Transcription tr = Transcription::kSeparated,
                 bool structural = false) {
  const int segments = static_cast<int>(state.range(0));
  const ascent_fixture::PaperSetup setup = ascent_fixture::paper_setup(segments);
  SolverOptions o;
  o.hessian = mode;
  o.transcription = tr;
  o.structural_sparsity = structural;
  int iterations = 0;
  bool ok = true;
  for (auto _ : state) {
    ascent_fixture::Program program = ascent_fixture::paper_program(setup);
    SolveResult r = solve(program.problem(), o);
    iterations = r.iterations;
    ok = ok && r.solved();
    benchmark::DoNotOptimize(r);
  }
  state.counters["iterations"] = iterations;
  state.counters["solved"] = ok ? 1 : 0;
}

// A point of the first burn: 20 km up, 600 m/s, thrust 30° off the vertical.
struct RatePoint {
  ascent_fixture::Program::Burn dyn;
  double y[11];
  double w[7] = {0.3, -1.1, 0.7, 2.0, -0.4, 1.3, 0.9};
  RatePoint() {
    const ascent_fixture::PaperSetup setup = ascent_fixture::paper_setup(20);
    dyn = rk4_reference::burn_dynamics(setup.mission, setup.atmosphere, ascent_fixture::BumpCd{}, setup.burns.front());
    const double R = setup.mission.earth.radius_m + 20e3;
    const double in[11] = {60.0, R, 1e3, 2e3, 300.0, 500.0, 150.0, 40e3,
                           std::cos(0.5), std::sin(0.5), 0.0};
    for (int k = 0; k < 11; ++k) y[k] = in[k];
  }
};

void BM_RateHessianHyper(benchmark::State& state) {
  const RatePoint p;
  using H = Hyper<11>;
  double sum = 0.0;
  for (auto _ : state) {
    H in[11], out[7];
    for (int k = 0; k < 11; ++k) in[k] = H::variable(p.y[k], k);
    const H* no_params = nullptr;
    p.dyn(in[0], in + 1, in + 8, no_params, out);
    H::Hess h = H::Hess::Zero();
    for (int i = 0; i < 7; ++i) h += p.w[i] * out[i].h;
    sum += h(40);
    benchmark::DoNotOptimize(h);
  }
  benchmark::DoNotOptimize(sum);
}

void BM_RateHessianTaped(benchmark::State& state) {
  const RatePoint p;
  using T = Taped<11>;
  double sum = 0.0;
  for (auto _ : state) {
    double grad[11], hess[66];
    weighted_hessian<11, 7>(
        p.y, p.w,
        [&](const T* in, T* out) {
          const T* no_params = nullptr;
          p.dyn(in[0], in + 1, in + 8, no_params, out);
        },
        grad, hess);
    sum += hess[40];
    benchmark::DoNotOptimize(hess);
  }
  benchmark::DoNotOptimize(sum);
}

BENCHMARK(BM_RateHessianHyper);
BENCHMARK(BM_RateHessianTaped);

void BM_PaperAscentExactHessian(benchmark::State& s) { solve_paper(s, HessianMode::kExact); }
void BM_PaperAscentLbfgs(benchmark::State& s) { solve_paper(s, HessianMode::kLimitedMemory); }

void BM_PaperAscentCompressed(benchmark::State& s) { solve_paper(s, HessianMode::kExact, Transcription::kCompressed); }
void BM_PaperAscentCompressedStructural(benchmark::State& s) {
  solve_paper(s, HessianMode::kExact, Transcription::kCompressed, true);
}

// One evaluation round at a new point, as Ipopt asks for it per iteration: objective,
// constraints, gradient, Jacobian and Hessian of the paper's program at its guess
// (moved slightly each round so that no cache answers), separated or compressed.
void evaluation_round(benchmark::State& state, bool compressed, bool structural) {
  const ascent_fixture::PaperSetup setup = ascent_fixture::paper_setup(static_cast<int>(state.range(0)));
  ascent_fixture::Program program = ascent_fixture::paper_program(setup);
  Nlp nlp(program.problem(), structural);
  CondensedNlp condensed(nlp);
  ScaledProgram& p = compressed ? static_cast<ScaledProgram&>(condensed) : nlp;
  std::vector<double> y(p.num_variables()), g(p.num_constraints()), lambda(p.num_constraints(), 0.1),
      grad(p.num_variables()), jac(p.jacobian_rows().size()), hes(p.hessian_rows().size());
  p.starting_point(y.data());
  double f = 0.0, step = 1e-9;
  for (auto _ : state) {
    y[0] += step;
    step = -step;
    bool ok = p.objective(y.data(), f) && p.constraints(y.data(), g.data()) && p.gradient(y.data(), grad.data()) &&
              p.jacobian(y.data(), jac.data()) && p.hessian(y.data(), 1.0, lambda.data(), hes.data());
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(hes.data());
  }
  state.counters["variables"] = p.num_variables();
  state.counters["jacobian_nnz"] = static_cast<double>(jac.size());
  state.counters["hessian_nnz"] = static_cast<double>(hes.size());
}
void BM_PaperEvaluationsSeparated(benchmark::State& s) { evaluation_round(s, false, false); }
void BM_PaperEvaluationsCompressed(benchmark::State& s) { evaluation_round(s, true, false); }
void BM_PaperEvaluationsCompressedStructural(benchmark::State& s) { evaluation_round(s, true, true); }

BENCHMARK(BM_PaperAscentExactHessian)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperAscentCompressed)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperAscentCompressedStructural)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperEvaluationsSeparated)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperEvaluationsCompressed)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperEvaluationsCompressedStructural)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperAscentLbfgs)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
