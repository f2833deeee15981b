// Solution interpolants as the Hermite–Simpson transcription defines them (a Radau
// phase is given as node-midpoint-node triples between its points).
#include <algorithm>
#include <cmath>

#include "ascendo/opt/solver.hpp"

namespace ascendo::opt {

namespace {
/// Segment k and the local coordinate s in [0, 1] of time t (clamped).
void locate(const PhaseTrajectory& p, double t, int& k, double& s) {
  const int segments = static_cast<int>(p.time_s.size() - 1) / 2;
  const double t0 = p.time_s.front(), t1 = p.time_s.back();
  if (!p.mesh.empty()) {  // non-uniform: the last node at or before t
    t = std::clamp(t, t0, t1);
    int lo = 0, hi = segments;  // node indices, time_s[2 lo] <= t
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      if (p.time_s[static_cast<std::size_t>(2 * mid)] <= t) lo = mid;
      else hi = mid;
    }
    k = std::min(lo, segments - 1);
    const double a = p.time_s[static_cast<std::size_t>(2 * k)], b = p.time_s[static_cast<std::size_t>(2 * k + 2)];
    s = b > a ? std::clamp((t - a) / (b - a), 0.0, 1.0) : 0.0;
    return;
  }
  const double h = (t1 - t0) / segments;
  t = std::clamp(t, t0, t1);
  k = h > 0.0 ? std::min(segments - 1, static_cast<int>(std::floor((t - t0) / h))) : 0;
  k = std::max(k, 0);
  s = h > 0.0 ? std::clamp((t - (t0 + k * h)) / h, 0.0, 1.0) : 0.0;
}
}  // namespace

Eigen::VectorXd PhaseTrajectory::state_at(double t) const {
  ASCENDO_CHECK(time_s.size() >= 3, "empty phase trajectory");
  int k;
  double s;
  locate(*this, t, k, s);
  const int j0 = 2 * k, j1 = 2 * k + 2;
  const double h = time_s[j1] - time_s[j0];
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  return h00 * state[j0] + h10 * h * state_rate[j0] + h01 * state[j1] + h11 * h * state_rate[j1];
}

Eigen::VectorXd PhaseTrajectory::control_at(double t) const {
  ASCENDO_CHECK(time_s.size() >= 3, "empty phase trajectory");
  int k;
  double s;
  locate(*this, t, k, s);
  const int j0 = 2 * k;
  // Lagrange basis through s = 0, 1/2, 1.
  const double l0 = 2.0 * (s - 0.5) * (s - 1.0);
  const double lm = -4.0 * s * (s - 1.0);
  const double l1 = 2.0 * s * (s - 0.5);
  return l0 * control[j0] + lm * control[j0 + 1] + l1 * control[j0 + 2];
}

namespace {
// A Radau phase as node-midpoint-node triples between its consecutive points: the
// points themselves, and between them the segment's state polynomial (degree K) and
// control polynomial (degree K − 1; the quadratic of control_at reproduces it for K ≤ 3
// up to the segment's last collocation point; from there to the segment's end the
// triple ends on the next segment's first control, where the polynomial does not).
void radau_triples(const PhaseLayout& L, const std::vector<double>& z, PhaseTrajectory& p) {
  const RadauRule& q = *L.radau;
  const int K = q.points;
  const double t0 = z[L.start_time], D = z[L.duration];
  const auto add = [&](double tau, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    Eigen::VectorXd f(L.nx);
    const double t = t0 + tau * D;
    L.dynamics->rate(t, x.data(), u.data(), p.params.data(), f.data());
    p.time_s.push_back(t);
    p.state.push_back(x);
    p.control.push_back(u);
    p.state_rate.push_back(f);
  };
  const auto x_at = [&](int j) {
    Eigen::VectorXd x(L.nx);
    for (int i = 0; i < L.nx; ++i) x(i) = z[L.state(j)[i]];
    return x;
  };
  const auto u_at = [&](int j) {
    Eigen::VectorXd u(L.nu);
    for (int i = 0; i < L.nu; ++i) u(i) = z[L.control(j)[i]];
    return u;
  };
  // The midpoint r_m between collocation points i and i + 1 (the segment end after the
  // last) and the two bases there: the same on every segment.
  std::vector<double> rm(static_cast<std::size_t>(K));
  std::vector<std::vector<double>> ls, lc;
  for (int i = 0; i < K; ++i) {
    const std::size_t n = static_cast<std::size_t>(i);
    rm[n] = 0.5 * (q.root[n] + (i + 1 < K ? q.root[n + 1] : 1.0));
    ls.push_back(q.state_basis(rm[n]));
    lc.push_back(q.control_basis(rm[n]));
  }
  p.triples_per_segment = K;
  for (int k = 0; k < L.segments; ++k) {
    const int first = k * K;
    const double a = L.node(k), b = L.node(k + 1);
    for (int i = 0; i < K; ++i) {
      const std::size_t n = static_cast<std::size_t>(i);
      const int j = first + i;
      add(L.tau(j), x_at(j), u_at(j));
      p.mesh.push_back(L.tau(j));
      Eigen::VectorXd x = Eigen::VectorXd::Zero(L.nx), u = Eigen::VectorXd::Zero(L.nu);
      for (int l = 0; l <= K; ++l) x += ls[n][static_cast<std::size_t>(l)] * x_at(first + l);
      for (int l = 0; l < K; ++l) u += lc[n][static_cast<std::size_t>(l)] * u_at(first + l);
      add(a + 0.5 * (1.0 + rm[n]) * (b - a), x, u);
    }
  }
  add(1.0, x_at(L.points() - 1), u_at(L.points() - 1));
  p.mesh.push_back(1.0);
}
}  // namespace

std::vector<PhaseTrajectory> phase_trajectories(const Problem& problem,
                                                const std::vector<double>& z) {
  ASCENDO_CHECK(static_cast<int>(z.size()) == problem.num_variables(), "decision vector size");
  std::vector<PhaseTrajectory> out;
  for (const PhaseLayout& L : problem.phases()) {
    PhaseTrajectory p;
    p.name = L.name;
    p.params = Eigen::VectorXd::Zero(L.np);
    for (int a = 0; a < L.np; ++a) p.params(a) = z[L.params[a]];
    if (L.radau) {
      radau_triples(L, z, p);
      out.push_back(std::move(p));
      continue;
    }
    p.mesh = L.mesh;
    for (int j = 0; j < L.points(); ++j) {
      const double t = z[L.start_time] + L.tau(j) * z[L.duration];
      Eigen::VectorXd x(L.nx), u(L.nu), f(L.nx);
      for (int i = 0; i < L.nx; ++i) x(i) = z[L.state(j)[i]];
      for (int i = 0; i < L.nu; ++i) u(i) = z[L.control(j)[i]];
      L.dynamics->rate(t, x.data(), u.data(), p.params.data(), f.data());
      p.time_s.push_back(t);
      p.state.push_back(x);
      p.control.push_back(u);
      p.state_rate.push_back(f);
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace ascendo::opt
