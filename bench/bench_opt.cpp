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

#include "ascent_fixture.hpp"
#include "rk4_reference.hpp"

namespace {

using namespace ascendo::opt;

void solve_paper(benchmark::State& state, HessianMode mode) {
  const int segments = static_cast<int>(state.range(0));
  const ascent_fixture::PaperSetup setup = ascent_fixture::paper_setup(segments);
  SolverOptions o;
  o.hessian = mode;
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

BENCHMARK(BM_PaperAscentExactHessian)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperAscentLbfgs)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
