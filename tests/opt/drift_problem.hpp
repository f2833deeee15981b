// The drift problem of the multiplier tests: min ∫ (u0 − 1)² + (u1 − 2)² dt over
// D = 1 s, x' = u0, x(0) = 0, x(D) <= 0.5, u1 <= 1, whose optimum u0 = 0.5, u1 = 1 and
// costate 1 are known on any mesh (tests/opt/test_mesh.cpp, tests/opt/test_radau.cpp).
#pragma once

#include <vector>

#include "ascendo/opt/problem.hpp"

namespace drift {

/// x' = u0; u1 does not enter the dynamics (a control whose bound is active throughout).
struct Dynamics {
  static constexpr int kStates = 1, kControls = 2, kParams = 0;
  template <class T>
  void operator()(const T&, const T*, const T* u, const T*, T* dx) const {
    dx[0] = u[0];
  }
};

/// The phase on the node fractions `mesh`, transcribed as `collocation` says (K = 3).
inline ascendo::opt::PhaseSpec spec(const std::vector<double>& mesh,
                                    ascendo::opt::Collocation collocation = ascendo::opt::Collocation::kHermiteSimpson) {
  ascendo::opt::PhaseSpec s;
  s.name = "drift";
  s.segments = static_cast<int>(mesh.size()) - 1;
  s.mesh = mesh;
  s.collocation = collocation;
  s.radau_points = 3;
  s.start_time_lower_s = s.start_time_upper_s = 0.0;
  s.duration_lower_s = s.duration_upper_s = 1.0;
  s.state_lower = {-1e3};
  s.state_upper = {1e3};
  s.state_scale = {1.0};
  s.control_lower = {-10.0, -10.0};
  s.control_upper = {10.0, 1.0};
  s.control_scale = {1.0, 1.0};
  return s;
}

/// The phase added to `p` with its cost, x(0) = 0 and x(D) <= 0.5.
inline ascendo::opt::PhaseHandle<1, 2, 0> add(ascendo::opt::Problem& p, const ascendo::opt::PhaseSpec& s) {
  const auto h = p.add_phase(s, Dynamics{});
  p.add_lagrange_cost(h, "effort", [](const auto&, const auto*, const auto* u, const auto*) {
    return (u[0] - 1.0) * (u[0] - 1.0) + (u[1] - 2.0) * (u[1] - 2.0);
  });
  p.fix(p.phase(h).initial_state(), {0.0});
  p.set_bounds(p.phase(h).final_state(), {-1e3}, {0.5});
  return h;
}

}  // namespace drift
