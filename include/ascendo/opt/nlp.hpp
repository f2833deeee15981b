#pragma once
/// \file
/// The stitched nonlinear program in the canonical variables the solver sees:
///   min f(z̄)/s_f  s.t.  ḡ_L <= ḡ(z̄) <= ḡ_U,  z̄_L <= z̄ <= z̄_U,
/// with z = s ⊙ z̄ (SI) and ḡ = g / s_g. The sparsity of the constraint Jacobian and
/// of the lower triangle of the Hessian of the Lagrangian is built once, at
/// construction, by merging the structure every piece declares; evaluation
/// scatters each piece's values into those fixed slots (no allocation).
///
/// It holds no solver type: the Ipopt adapter (src/opt) forwards to it, and the
/// tests check its derivatives against finite differences.

#include <string>
#include <vector>

#include "ascendo/opt/problem.hpp"

namespace ascendo::opt {

/// What a solver reads of a program in its canonical variables: sizes, sparsity,
/// bounds, start and evaluations (Nlp; CondensedNlp, condensed.hpp).
class ScaledProgram {
 public:
  virtual ~ScaledProgram() = default;
  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual const std::vector<int>& jacobian_rows() const = 0;
  virtual const std::vector<int>& jacobian_cols() const = 0;
  virtual const std::vector<int>& hessian_rows() const = 0;
  virtual const std::vector<int>& hessian_cols() const = 0;
  virtual void variable_bounds(double* lower, double* upper) const = 0;
  virtual void constraint_bounds(double* lower, double* upper) const = 0;
  virtual void starting_point(double* zbar) const = 0;
  virtual bool objective(const double* zbar, double& f) = 0;
  virtual bool gradient(const double* zbar, double* grad) = 0;
  virtual bool constraints(const double* zbar, double* g) = 0;
  virtual bool jacobian(const double* zbar, double* values) = 0;
  virtual bool hessian(const double* zbar, double sigma, const double* lambda, double* values) = 0;
};

class Nlp final : public ScaledProgram {
 public:
  /// Builds the sparsity of `problem`, which must outlive the Nlp and stay unchanged.
  /// With `structural_sparsity`, every piece first derives the structural zeros of its
  /// blocks at the problem's guess (ConstraintSet::set_structure_point) and lists only
  /// the other entries; without, the pieces' dense blocks (SolverOptions::structural_sparsity).
  explicit Nlp(const Problem& problem, bool structural_sparsity = false);

  int num_variables() const override { return n_; }
  int num_constraints() const override { return m_; }
  /// Triplet structure (0-based); the Hessian lists the lower triangle (row >= col).
  const std::vector<int>& jacobian_rows() const override { return jac_row_; }
  const std::vector<int>& jacobian_cols() const override { return jac_col_; }
  const std::vector<int>& hessian_rows() const override { return hes_row_; }
  const std::vector<int>& hessian_cols() const override { return hes_col_; }

  /// Scaled bounds and starting point.
  void variable_bounds(double* lower, double* upper) const override;
  void constraint_bounds(double* lower, double* upper) const override;
  void starting_point(double* zbar) const override;
  /// SI values from scaled ones and back.
  void to_si(const double* zbar, double* z) const;
  void to_scaled(const double* z, double* zbar) const;
  /// The solver's constraint g/s_g of row r gives the SI value times this.
  const std::vector<double>& constraint_scale() const { return gscale_; }

  bool objective(const double* zbar, double& f) override;
  bool gradient(const double* zbar, double* grad) override;
  bool constraints(const double* zbar, double* g) override;
  bool jacobian(const double* zbar, double* values) override;
  /// σ ∇²f̄ + Σ λ̄_r ∇²ḡ_r in the scaled variables (lower triangle).
  bool hessian(const double* zbar, double sigma, const double* lambda, double* values) override;

  /// The name of the piece that owns constraint row r (for reports).
  std::string constraint_name(int row) const;
  /// Largest bound violation of the scaled constraints at g (canonical units).
  double max_violation(const double* g) const;
  const Problem& problem() const { return problem_; }

 private:
  const Problem& problem_;
  int n_ = 0, m_ = 0;
  std::vector<int> row0_;                  // first row of each constraint set
  std::vector<double> gscale_;             // per row
  std::vector<double> glo_, ghi_;          // SI bounds per row
  std::vector<int> jac_row_, jac_col_, hes_row_, hes_col_;
  std::vector<std::vector<int>> cjac_slot_, chess_slot_;    // per constraint set
  std::vector<std::vector<double>> cjac_factor_, chess_factor_;
  std::vector<std::vector<int>> fgrad_var_, fhess_slot_;    // per cost term
  std::vector<std::vector<double>> fhess_factor_;
  std::vector<double> z_, work_, lam_;    // SI work buffers
};

}  // namespace ascendo::opt
