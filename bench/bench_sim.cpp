// Whole-simulation benchmarks of the paper case at the default tolerance. With
// --benchmark_repetitions the aggregates include the minimum over repetitions,
// the figure least disturbed by other load on a shared machine.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// Ascent plus both spent stages to impact, with 1 s trajectory samples.
void BM_PaperSimulation(benchmark::State& state) {
  const ascendo::CaseFile c = ascendo::load_default_case();
  for (auto _ : state) benchmark::DoNotOptimize(ascendo::simulate(c.mission, c.sim));
}
BENCHMARK(BM_PaperSimulation)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", minimum);

// The same without trajectory samples (events only).
void BM_PaperSimulationEventsOnly(benchmark::State& state) {
  ascendo::CaseFile c = ascendo::load_default_case();
  c.sim.output_step_s = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(ascendo::simulate(c.mission, c.sim));
}
BENCHMARK(BM_PaperSimulationEventsOnly)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", minimum);

// The ascent alone (spent stages not propagated), with 1 s samples.
void BM_PaperAscentOnly(benchmark::State& state) {
  ascendo::CaseFile c = ascendo::load_default_case();
  c.sim.propagate_stages = false;
  for (auto _ : state) benchmark::DoNotOptimize(ascendo::simulate(c.mission, c.sim));
}
BENCHMARK(BM_PaperAscentOnly)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", minimum);

// Seven azimuths, 0 to 90 degrees every 15.
void BM_PaperSweep7(benchmark::State& state) {
  const ascendo::CaseFile c = ascendo::load_default_case();
  for (auto _ : state) {
    for (int k = 0; k <= 6; ++k) {
      ascendo::Mission m = c.mission;
      m.azimuth_deg = 15.0 * k;
      benchmark::DoNotOptimize(ascendo::simulate(m, c.sim));
    }
  }
}
BENCHMARK(BM_PaperSweep7)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", minimum);

void BM_PaperSimulationIntegrator(benchmark::State& state) {
  ascendo::CaseFile c = ascendo::load_default_case();
  c.sim.integrator = static_cast<ascendo::IntegratorKind>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ascendo::simulate(c.mission, c.sim));
  state.SetLabel(ascendo::to_string(c.sim.integrator));
}
BENCHMARK(BM_PaperSimulationIntegrator)
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);

}  // namespace

BENCHMARK_MAIN();
