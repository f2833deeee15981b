#pragma once
/// \file
/// A program with its explicitly defined variables eliminated: the compressed form
/// of Hermite–Simpson collocation when the definitions are the Hermite rows.
///
/// Every row a piece declares a definition (ConstraintSet::definitions) reads
///   z_v − h_r(z) = 0,
/// so z_v = h_r(z) is a function of the other variables. CondensedNlp offers the
/// solver the program in the kept variables y (every variable no row defines) and
/// the kept rows (every row that defines none): each evaluation first sets the
/// defined variables from their rows, z = (y, h(y)), then evaluates the full Nlp there
/// and applies the chain rule with P = ∂z/∂y = [I; ∂h/∂y]:
///   ∇f_c = Pᵀ ∇f,  J_c = J_K P,  ∇²L_c = Pᵀ ∇²L(σ, λ_K, μ) P,
/// where μ, the multipliers of the defining rows, solve the stationarity of the full
/// Lagrangian in the defined variables, μ_v = −(σ ∂f/∂z_v + Σ_K λ_i ∂g_i/∂z_v) / a_v
/// (a_v, the row's coefficient on z_v in the canonical units). With that μ the Hessian
/// terms of the defining rows are exactly the second derivatives of h that the chain
/// rule needs, so the full Nlp's Hessian (by AD) is all the condensed one requires.
///
/// The defined variables lose their bounds (the compressed form has no midpoint
/// states to bound); `solve` checks them after the solve (SolveResult::transcription).
/// The products are planned once, at construction, from the full sparsity: first
/// H P, then Pᵀ (H P).

#include <utility>
#include <vector>

#include "ascendo/opt/nlp.hpp"

namespace ascendo::opt {

class CondensedNlp final : public ScaledProgram {
 public:
  /// `nlp` (and its Problem) must outlive this and stay unchanged. A definition whose
  /// row is not an equality at zero, whose variable is fixed, whose coefficient on its
  /// variable at the starting point is not the unit one it promises, or whose row reads
  /// another defined variable is not used. Without `exact_hessian` (L-BFGS) the Hessian's
  /// products are not planned and `hessian` must not be called.
  explicit CondensedNlp(Nlp& nlp, bool exact_hessian = true);

  /// Whether any variable is eliminated (else the program is the full one).
  bool eliminates_any() const { return !elim_var_.empty(); }
  /// The full program's indices of the eliminated variables, and of their rows.
  const std::vector<int>& eliminated_variables() const { return elim_var_; }
  const std::vector<int>& eliminated_rows() const { return elim_row_; }
  /// The full program's indices of the kept rows (the condensed program's rows, in order).
  const std::vector<int>& kept_rows() const { return kept_row_; }

  int num_variables() const override { return static_cast<int>(kept_var_.size()); }
  int num_constraints() const override { return static_cast<int>(kept_row_.size()); }
  const std::vector<int>& jacobian_rows() const override { return jac_row_; }
  const std::vector<int>& jacobian_cols() const override { return jac_col_; }
  const std::vector<int>& hessian_rows() const override { return hes_row_; }
  const std::vector<int>& hessian_cols() const override { return hes_col_; }
  void variable_bounds(double* lower, double* upper) const override;
  void constraint_bounds(double* lower, double* upper) const override;
  void starting_point(double* y) const override;
  bool objective(const double* y, double& f) override;
  bool gradient(const double* y, double* grad) override;
  bool constraints(const double* y, double* g) override;
  bool jacobian(const double* y, double* values) override;
  bool hessian(const double* y, double sigma, const double* lambda, double* values) override;

  /// The kept entries of a full-program vector of variables (or of bound multipliers).
  void restrict_variables(const double* full, double* kept) const;
  /// The kept rows of a full-program vector of rows (constraint multipliers).
  void restrict_rows(const double* full, double* kept) const;
  /// The full program's canonical point at y: the kept variables and the defined ones
  /// from their rows. False when a defining row cannot be evaluated.
  bool expand(const double* y, double* zbar);
  /// The full program's multipliers at y for the condensed ones λ (objective weight σ):
  /// the kept rows' λ, the defining rows' μ. False when an evaluation fails.
  bool full_multipliers(const double* y, double sigma, const double* lambda, double* full);

 private:
  struct Term {       // out += c · a · b (b = 1 when ib < 0)
    int out, ia, ib;
    double c;
  };
  bool at(const double* y);   // sets the full point for y (cached)
  bool need_jacobian();
  bool need_gradient();
  bool defining_multipliers(double sigma, const double* lambda);

  Nlp& nlp_;
  bool exact_hessian_ = true;
  std::vector<int> kept_var_, kept_row_, elim_var_, elim_row_;
  std::vector<int> def_sets_;              // constraint sets that declare definitions
  std::vector<std::vector<std::pair<int, int>>> set_elims_;  // per such set: (index in its list, eliminated)
  std::vector<int> set_defined_;           // per constraint set, the length of its definitions list
  std::vector<int> set_row0_;              // first full row of each constraint set
  std::vector<double> elim_coef_;          // a_v: scaled coefficient of the row on z_v
  std::vector<int> jac_row_, jac_col_, hes_row_, hes_col_;
  std::vector<Term> jac_terms_, grad_terms_, pt_terms_, ptp_terms_;
  // Per eliminated variable: the kept rows' Jacobian slots on it (row, full slot).
  std::vector<std::vector<std::pair<int, int>>> elim_col_;
  int pt_size_ = 0;                        // entries of H P
  // Cache of the point.
  std::vector<double> y_, zbar_, z_si_, g_set_, jac_, grad_, g_full_, lam_full_, hes_full_, pt_;
  bool grad_reads_defined_ = false;        // a cost reads a defined variable
  bool have_point_ = false, have_jac_ = false, have_grad_ = false;
};

}  // namespace ascendo::opt
