// Orbit targets as terminal constraints (opt/orbit_target.hpp).
#include "ascendo/opt/orbit_target.hpp"

#include <array>
#include <cmath>
#include <type_traits>

namespace ascendo::opt {
namespace {

// K rows of the target as one function constraint on the final state. K is the row
// count of the target, known only at run time, so the piece is instantiated for
// every K up to kMaxRows and the matching one is chosen.
template <int K>
void add_rows(Problem& p, const VarBlock& final_state, const OrbitTargetFunctions& fn) {
  // The bounds and scales do not depend on the state; a circular equatorial state
  // gives finite values to evaluate them with.
  std::array<double, K> lo{}, hi{}, sc{};
  const double Re = fn.earth.radius_m;
  const double x[6] = {Re, 0.0, 0.0, 0.0, std::sqrt(fn.earth.mu_m3ps2 / Re), 0.0};
  double g[OrbitTargetFunctions::kMaxRows];
  fn.evaluate<double>(x, g, lo.data(), hi.data(), sc.data());
  p.add_function_constraint<6, K>(
      "orbit target", gather_inputs<6>({final_state}),
      [fn](const auto* in, auto* out) {
        using T = std::decay_t<decltype(in[0])>;
        T buf[OrbitTargetFunctions::kMaxRows];
        fn.evaluate<T>(in, buf);
        for (int k = 0; k < K; ++k) out[k] = buf[k];
      },
      lo, hi, sc);
}

template <int K>
void add_rows_dispatch(Problem& p, const VarBlock& final_state, const OrbitTargetFunctions& fn, int n) {
  if constexpr (K > OrbitTargetFunctions::kMaxRows) {
    ASCENDO_CHECK(false, "orbit target: too many rows");
  } else {
    if (n == K) return add_rows<K>(p, final_state, fn);
    add_rows_dispatch<K + 1>(p, final_state, fn, n);
  }
}

}  // namespace

const char* to_string(AscentObjective o) {
  switch (o) {
    case AscentObjective::kMinimumSteering: return "minimum-steering";
    case AscentObjective::kMaximumPayload: return "maximum-payload";
    case AscentObjective::kMaximumFinalMass: return "maximum-final-mass";
  }
  return "unknown";
}

void add_orbit_target_rows(Problem& problem, const VarBlock& final_state, const OrbitTarget& target,
                           const EarthModel& earth) {
  target.validate(earth);
  if (final_state.size != 6) throw InputError("orbit target", "final_state", "six variables (r, v) are needed");
  const OrbitTargetFunctions fn{target, earth};
  add_rows_dispatch<1>(problem, final_state, fn, fn.count());
}

OrbitalElements final_elements(const EarthModel& earth, const SolveResult& result) {
  ASCENDO_CHECK(!result.phases.empty(), "final_elements: a result without phases");
  const Eigen::VectorXd& x = result.phases.back().state.back();
  return elements_from_state(earth.mu_m3ps2, Vec3<double>(x.head<3>()), Vec3<double>(x.segment<3>(3)));
}

}  // namespace ascendo::opt
