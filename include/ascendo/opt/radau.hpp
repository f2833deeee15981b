#pragma once
/// \file
/// The Legendre–Gauss–Radau rule of K points on [−1, 1) that the Radau collocation of
/// a phase uses (Problem, PhaseSpec::collocation; docs/optimizer.md, "Radau collocation").
///
/// The points r_0 = −1 < r_1 < ... < r_{K−1} < 1 are the roots of P_{K−1}(r) + P_K(r)
/// (P_n the Legendre polynomials); the K − 1 interior ones are the Gauss–Jacobi points
/// of the weight (1 + r), found as the eigenvalues of its Jacobi matrix and polished by
/// Newton's method. Together with the segment end r_K = 1 they carry the state
/// polynomial of degree K; the control is the polynomial of degree K − 1 through the K
/// collocation points.
///  - weight:   w_0 = 2/K², w_i = (1 − r_i) / (K P_{K−1}(r_i))²; Σ w_i g(r_i) = ∫ g
///              for polynomials g of degree ≤ 2K − 2;
///  - diff:     D_il = ℓ'_l(r_i), i < K, l ≤ K, the derivative at collocation point i of
///              the Lagrange basis on the K + 1 points (barycentric form);
///  - end_control: ℓ̂_i(1), the control polynomial's value at the segment end from its
///              K collocation values.

#include <memory>
#include <vector>

namespace ascendo::opt {

struct RadauRule {
  int points = 0;                   ///< K
  std::vector<double> root;         ///< r_i, K values, r_0 = −1
  std::vector<double> weight;       ///< w_i, K values, sum 2
  std::vector<double> diff;         ///< D_il, K × (K + 1), row-major
  std::vector<double> end_control;  ///< ℓ̂_i(1), K values

  double d(int i, int l) const { return diff[static_cast<std::size_t>(i * (points + 1) + l)]; }
  /// The Lagrange basis on the K + 1 state points (r_0..r_{K−1}, 1) at r.
  std::vector<double> state_basis(double r) const;
  /// The Lagrange basis on the K collocation points at r.
  std::vector<double> control_basis(double r) const;
};

/// The rule of K points, 1 ≤ K ≤ kMaxRadauPoints (computed once per K, shared).
constexpr int kMaxRadauPoints = 12;
std::shared_ptr<const RadauRule> radau_rule(int points);

}  // namespace ascendo::opt
