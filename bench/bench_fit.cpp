// Smooth fitted models against the tables they replace: one evaluation per
// iteration, in double and with a ceres::Jet<double, 7> (the seven-state Jacobian of
// the ascent dynamics), plus the cost of the fits themselves. Inputs cycle over the
// range the ascent meets (Mach 0-10, altitude 0-300 km).
#include <benchmark/benchmark.h>

#include <ceres/jet.h>

#include <array>
#include <cstddef>
#include <string>

#include "ascendo/environment/atmosphere.hpp"
#include "ascendo/fit/atmosphere_fit.hpp"
#include "ascendo/fit/cd_fit.hpp"
#include "ascendo/environment/smooth_atmosphere.hpp"
#include "ascendo/vehicle/aero.hpp"

namespace {

using Jet7 = ceres::Jet<double, 7>;
constexpr std::size_t kCount = 256;
const std::string kData = std::string(ASCENDO_SOURCE_DIR) + "/data/";

template <std::size_t N>
std::array<double, N> grid(double top) {
  std::array<double, N> a{};
  for (std::size_t i = 0; i < N; ++i) a[i] = top * (static_cast<double>(i) + 0.37) / N;
  return a;
}

template <class Scalar, class Model>
void run(benchmark::State& state, const Model& model, double top) {
  static const auto x = grid<kCount>(top);
  std::size_t i = 0;
  for (auto _ : state) {
    Scalar v(x[i++ % kCount]);
    if constexpr (!std::is_same_v<Scalar, double>) v.v[0] = 1.0;
    benchmark::DoNotOptimize(model(v));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

const ascendo::CdTable& table() {
  static const ascendo::CdTable t = ascendo::CdTable::from_csv(kData + "aero/cd_paper.csv");
  return t;
}
const ascendo::SmoothCd& smooth_cd() {
  static const ascendo::SmoothCd s = ascendo::SmoothCd::from_json(kData + "fits/cd_paper.json");
  return s;
}
const ascendo::SmoothAtmosphere& smooth_atm() {
  static const ascendo::SmoothAtmosphere s =
      ascendo::SmoothAtmosphere::from_json(kData + "fits/atmosphere_ardc1959.json");
  return s;
}

template <class Scalar>
void BM_CdTable(benchmark::State& s) { run<Scalar>(s, table(), 10.0); }
template <class Scalar>
void BM_SmoothCd(benchmark::State& s) { run<Scalar>(s, smooth_cd(), 10.0); }
template <class Scalar>
void BM_Ardc1959(benchmark::State& s) {
  const ascendo::Ardc1959 m;
  run<Scalar>(s, [&m](const Scalar& h) { return m.at(h); }, 300e3);
}
template <class Scalar>
void BM_SmoothAtmosphere(benchmark::State& s) {
  const auto& m = smooth_atm();
  run<Scalar>(s, [&m](const Scalar& h) { return m.at(h); }, 300e3);
}

void BM_FitCd(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ascendo::fit_cd(table()));
}
void BM_FitArdc1959(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ascendo::fit_atmosphere("ardc1959"));
}

BENCHMARK_TEMPLATE(BM_CdTable, double);
BENCHMARK_TEMPLATE(BM_CdTable, Jet7);
BENCHMARK_TEMPLATE(BM_SmoothCd, double);
BENCHMARK_TEMPLATE(BM_SmoothCd, Jet7);
BENCHMARK_TEMPLATE(BM_Ardc1959, double);
BENCHMARK_TEMPLATE(BM_Ardc1959, Jet7);
BENCHMARK_TEMPLATE(BM_SmoothAtmosphere, double);
BENCHMARK_TEMPLATE(BM_SmoothAtmosphere, Jet7);
BENCHMARK(BM_FitCd)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitArdc1959)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
