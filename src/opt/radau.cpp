// Legendre–Gauss–Radau points, weights and differentiation matrix (opt/radau.hpp).
#include "ascendo/opt/radau.hpp"

#include <array>
#include <cmath>
#include <mutex>

#include <Eigen/Eigenvalues>

#include "ascendo/core/error.hpp"

namespace ascendo::opt {

namespace {
// P_n(r) and P_{n−1}(r) by the three-term recurrence (n ≥ 1).
std::pair<double, double> legendre(int n, double r) {
  double p0 = 1.0, p1 = r;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2.0 * k - 1.0) * r * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return {p1, p0};
}

// The Lagrange basis on `nodes` at r, by the barycentric formula (exact at a node).
std::vector<double> lagrange_basis(const std::vector<double>& nodes, double r) {
  const std::size_t n = nodes.size();
  std::vector<double> out(n, 0.0);
  for (std::size_t l = 0; l < n; ++l)
    if (r == nodes[l]) {
      out[l] = 1.0;
      return out;
    }
  for (std::size_t l = 0; l < n; ++l) {
    double v = 1.0;
    for (std::size_t m = 0; m < n; ++m)
      if (m != l) v *= (r - nodes[m]) / (nodes[l] - nodes[m]);
    out[l] = v;
  }
  return out;
}

RadauRule make_rule(int K) {
  RadauRule q;
  q.points = K;
  q.root.assign(static_cast<std::size_t>(K), -1.0);
  if (K > 1) {
    // Interior points: eigenvalues of the Jacobi matrix of the weight (1 + r) on [−1, 1]
    // (Gauss–Jacobi, α = 0, β = 1): diagonal 1/((2n+1)(2n+3)), off-diagonal √(n(n+1))/(2n+1).
    const int m = K - 1;
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, m);
    for (int n = 0; n < m; ++n) {
      J(n, n) = 1.0 / ((2.0 * n + 1.0) * (2.0 * n + 3.0));
      if (n + 1 < m) J(n, n + 1) = J(n + 1, n) = std::sqrt((n + 1.0) * (n + 2.0)) / (2.0 * n + 3.0);
    }
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(J, Eigen::EigenvaluesOnly).eigenvalues();
    for (int i = 0; i < m; ++i) {
      double r = ev(i);
      // Newton on q(r) = P_{K−1}(r) + P_K(r), q' from the Legendre derivative identity.
      for (int it = 0; it < 4; ++it) {
        const auto [pk, pk1] = legendre(K, r);
        const auto [pm, pm1] = legendre(K - 1, r);
        const double dk = K * (r * pk - pk1) / (r * r - 1.0);
        const double dm = (K - 1) * (r * pm - pm1) / (r * r - 1.0);
        const double step = (pk + pm) / (dk + dm);
        r -= step;
        if (std::fabs(step) < 1e-16) break;
      }
      q.root[static_cast<std::size_t>(i + 1)] = r;
    }
  }
  q.weight.resize(static_cast<std::size_t>(K));
  q.weight[0] = 2.0 / (static_cast<double>(K) * K);
  for (int i = 1; i < K; ++i) {
    const double r = q.root[static_cast<std::size_t>(i)];
    const double p = legendre(K - 1, r).first;
    q.weight[static_cast<std::size_t>(i)] = (1.0 - r) / (K * p * K * p);
  }
  // Differentiation matrix of the basis on (r_0..r_{K−1}, 1) at the collocation points.
  std::vector<double> nodes = q.root;
  nodes.push_back(1.0);
  const int n = K + 1;
  std::vector<double> bary(static_cast<std::size_t>(n), 1.0);
  for (int l = 0; l < n; ++l)
    for (int m = 0; m < n; ++m)
      if (m != l) bary[static_cast<std::size_t>(l)] /= nodes[static_cast<std::size_t>(l)] - nodes[static_cast<std::size_t>(m)];
  q.diff.assign(static_cast<std::size_t>(K * n), 0.0);
  for (int i = 0; i < K; ++i) {
    double diag = 0.0;
    for (int l = 0; l < n; ++l) {
      if (l == i) continue;
      const double v = bary[static_cast<std::size_t>(l)] / bary[static_cast<std::size_t>(i)] /
                       (nodes[static_cast<std::size_t>(i)] - nodes[static_cast<std::size_t>(l)]);
      q.diff[static_cast<std::size_t>(i * n + l)] = v;
      diag -= v;
    }
    q.diff[static_cast<std::size_t>(i * n + i)] = diag;
  }
  q.end_control = lagrange_basis(q.root, 1.0);
  return q;
}
}  // namespace

std::vector<double> RadauRule::state_basis(double r) const {
  std::vector<double> nodes = root;
  nodes.push_back(1.0);
  return lagrange_basis(nodes, r);
}

std::vector<double> RadauRule::control_basis(double r) const { return lagrange_basis(root, r); }

std::shared_ptr<const RadauRule> radau_rule(int points) {
  ASCENDO_CHECK(points >= 1 && points <= kMaxRadauPoints, "radau_rule: 1 to 12 points");
  static std::mutex lock;
  static std::array<std::shared_ptr<const RadauRule>, kMaxRadauPoints + 1> rules;
  const std::lock_guard<std::mutex> guard(lock);
  auto& r = rules[static_cast<std::size_t>(points)];
  if (!r) r = std::make_shared<const RadauRule>(make_rule(points));
  return r;
}

}  // namespace ascendo::opt
