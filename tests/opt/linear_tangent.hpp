// The linear-tangent steering problem (Bryson & Ho 1975, Sect. 2.7): flat Earth,
// constant gravity, vacuum, constant thrust acceleration; maximise the final
// horizontal speed at a given altitude with zero vertical speed at a fixed time.
// Its optimal pitch satisfies tan(theta) = tan(theta0) - c t.
#pragma once

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "ascendo/opt/problem.hpp"
#include "ascendo/sim/runge_kutta.hpp"

namespace lt {

inline constexpr double kG = 9.81;          // m/s^2
inline constexpr double kAccel = 2.0 * kG;  // thrust acceleration, m/s^2
inline constexpr double kTf = 100.0;        // s
inline constexpr double kYf = 30000.0;      // m

/// x = (x, y, vx, vy), u = pitch above the horizontal.
struct Dynamics {
  static constexpr int kStates = 4, kControls = 1, kParams = 0;
  template <class T>
  void operator()(const T&, const T* x, const T* u, const T*, T* dx) const {
    using std::cos;
    using std::sin;
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = kAccel * cos(u[0]);
    dx[3] = kAccel * sin(u[0]) - kG;
  }
};

using Vec4 = Eigen::Matrix<double, 4, 1>;

/// Final state under tan(theta) = tan(theta0) - c t, integrated by RK4.
inline Vec4 fly_law(double theta0, double c, int steps = 4000) {
  const auto f = [&](double t, const Vec4& x) {
    const double th = std::atan(std::tan(theta0) - c * t);
    const double u[1] = {th};
    Vec4 dx;
    Dynamics{}(t, x.data(), u, static_cast<const double*>(nullptr), dx.data());
    return dx;
  };
  return ascendo::rk4_integrate(f, 0.0, Vec4::Zero().eval(), kTf, steps);
}

/// (theta0, c) of the linear-tangent law meeting y(tf) = yf, vy(tf) = 0 (Newton).
inline std::array<double, 2> analytic_law() {
  double th0 = 1.2, c = std::tan(1.2) / kTf * 1.5;
  for (int it = 0; it < 50; ++it) {
    const Vec4 x = fly_law(th0, c);
    const double r0 = (x(1) - kYf) / kYf, r1 = x(3) / 1000.0;
    if (std::hypot(r0, r1) < 1e-13) break;
    const double e0 = 1e-7, e1 = 1e-7 * c;
    const Vec4 xa = fly_law(th0 + e0, c), xb = fly_law(th0, c + e1);
    const double j00 = (xa(1) - x(1)) / kYf / e0, j10 = (xa(3) - x(3)) / 1000.0 / e0;
    const double j01 = (xb(1) - x(1)) / kYf / e1, j11 = (xb(3) - x(3)) / 1000.0 / e1;
    const double det = j00 * j11 - j01 * j10;
    th0 -= (j11 * r0 - j01 * r1) / det;
    c -= (-j10 * r0 + j00 * r1) / det;
  }
  return {th0, c};
}

/// The transcribed problem with `segments` segments and a constant-pitch guess.
inline ascendo::opt::Problem make_problem(int segments,
                                          ascendo::opt::Collocation collocation = ascendo::opt::Collocation::kHermiteSimpson,
                                          int radau_points = 3, std::vector<double> mesh = {}) {
  using namespace ascendo::opt;
  Problem p;
  PhaseSpec s;
  s.name = "burn";
  s.segments = segments;
  s.mesh = std::move(mesh);
  s.collocation = collocation;
  s.radau_points = radau_points;
  s.start_time_lower_s = s.start_time_upper_s = 0.0;
  s.duration_lower_s = s.duration_upper_s = kTf;
  s.time_scale_s = kTf;
  s.state_lower = {-kInf, -kInf, -kInf, -kInf};
  s.state_upper = {kInf, kInf, kInf, kInf};
  s.state_scale = {1e5, 1e4, 1e3, 1e3};
  s.control_lower = {-0.5 * M_PI};
  s.control_upper = {0.5 * M_PI};
  s.control_scale = {1.0};
  const auto ph = p.add_phase(s, Dynamics{});
  p.fix(p.phase(ph).initial_state(), {0.0, 0.0, 0.0, 0.0});
  const VarBlock xf = p.phase(ph).final_state();
  p.add_function_constraint<2, 2>(
      "final altitude and vertical speed", gather_inputs<2>({scalar_block(xf[1]), scalar_block(xf[3])}),
      [](const auto* in, auto* out) {
        out[0] = in[0] - kYf;
        out[1] = in[1];
      },
      {0.0, 0.0}, {0.0, 0.0}, {1e4, 1e3});
  p.add_function_cost<1>("final horizontal speed", {xf[2]}, [](const auto* in) { return -in[0]; });
  p.set_objective_scale(1e3);
  // Guess: constant pitch 30 deg, states of that flight.
  PhaseGuess g;
  const double th = 0.5;
  for (int k = 0; k <= 10; ++k) {
    const double t = kTf * k / 10.0;
    const double ax = kAccel * std::cos(th), ay = kAccel * std::sin(th) - kG;
    Eigen::VectorXd x(4), u(1);
    x << 0.5 * ax * t * t, 0.5 * ay * t * t, ax * t, ay * t;
    u << th;
    g.time_s.push_back(t);
    g.state.push_back(x);
    g.control.push_back(u);
  }
  p.set_phase_guess(ph, g);
  return p;
}

}  // namespace lt
