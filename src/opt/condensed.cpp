// The condensed program: defined variables eliminated, derivatives by planned
// sparse products with P = ∂z/∂y.
#include "ascendo/opt/condensed.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace ascendo::opt {

namespace {
// out[t.out] += t.c · in[t.ia] · (jac[t.ib], or 1 when t.ib < 0), over a planned product.
template <class Term>
void accumulate(const std::vector<Term>& terms, const double* in, const double* jac, double* out) {
  for (const Term& t : terms) out[t.out] += t.c * in[t.ia] * (t.ib < 0 ? 1.0 : jac[t.ib]);
}
}  // namespace

CondensedNlp::CondensedNlp(Nlp& nlp, bool exact_hessian) : nlp_(nlp), exact_hessian_(exact_hessian) {
  const Problem& p = nlp.problem();
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  const auto& cs = p.constraints();
  // Candidate definitions (full row, variable), and where each sits in its set's list.
  std::vector<int> row_of_var(static_cast<std::size_t>(n), -1), var_of_row(static_cast<std::size_t>(m), -1);
  std::vector<int> list_index(static_cast<std::size_t>(m), -1);
  std::vector<double> glo(static_cast<std::size_t>(m)), ghi(static_cast<std::size_t>(m));
  nlp.constraint_bounds(glo.data(), ghi.data());
  int row0 = 0;
  for (const auto& c : cs) {
    set_row0_.push_back(row0);
    std::vector<Entry> d;
    c->definitions(d);
    set_defined_.push_back(static_cast<int>(d.size()));
    for (std::size_t k = 0; k < d.size(); ++k) {
      const Entry& e = d[k];
      const int r = row0 + e.first, v = e.second;
      if (e.first < 0 || e.first >= c->size() || v < 0 || v >= n) continue;
      if (row_of_var[v] >= 0 || var_of_row[r] >= 0) continue;
      if (!(glo[r] == 0.0 && ghi[r] == 0.0)) continue;
      if (p.lower()[v] == p.upper()[v]) continue;
      row_of_var[v] = r;
      var_of_row[r] = v;
      list_index[r] = static_cast<int>(k);
    }
    row0 += c->size();
  }
  // Rows as ranges of the full Jacobian (its triplets are sorted by row, then column).
  const std::vector<int>& jr = nlp.jacobian_rows();
  const std::vector<int>& jc = nlp.jacobian_cols();
  std::vector<int> row_begin(static_cast<std::size_t>(m) + 1, 0);
  for (int r : jr) ++row_begin[r + 1];
  for (int r = 0; r < m; ++r) row_begin[r + 1] += row_begin[r];
  // The unit SI coefficient on z_v that a definition promises, seen as s_v / s_g in the
  // canonical Jacobian at the starting point: a row that breaks it defines nothing (when
  // the Jacobian cannot be evaluated there, the promises are taken as given).
  {
    std::vector<double> z0(static_cast<std::size_t>(n)), j0(jr.size());
    nlp.starting_point(z0.data());
    bool evaluated = false;
    try {  // a model may throw where it cannot evaluate (Ipopt's callbacks catch it too)
      evaluated = nlp.jacobian(z0.data(), j0.data());
    } catch (...) {
      evaluated = false;
    }
    if (evaluated)
      for (int r = 0; r < m; ++r) {
        const int v = var_of_row[r];
        if (v < 0) continue;
        const double a = p.scale()[v] / nlp.constraint_scale()[r];
        double seen = 0.0;
        for (int s = row_begin[r]; s < row_begin[r + 1]; ++s)
          if (jc[s] == v) seen = j0[s];
        if (!(std::fabs(seen - a) <= 1e-12 * std::fabs(a))) {
          row_of_var[v] = -1;
          var_of_row[r] = -1;
        }
      }
  }
  // A defining row must read its variable and no other defined one; dropping a
  // definition can only make the others valid, so repeat until none is dropped.
  for (bool dropped = true; dropped;) {
    dropped = false;
    for (int r = 0; r < m; ++r) {
      const int v = var_of_row[r];
      if (v < 0) continue;
      bool reads_own = false, reads_other = false;
      for (int s = row_begin[r]; s < row_begin[r + 1]; ++s) {
        if (jc[s] == v) reads_own = true;
        else if (row_of_var[jc[s]] >= 0) reads_other = true;
      }
      if (!reads_own || reads_other) {
        row_of_var[v] = -1;
        var_of_row[r] = -1;
        dropped = true;
      }
    }
  }
  std::vector<int> red(static_cast<std::size_t>(n), -1), elim(static_cast<std::size_t>(n), -1);
  for (int v = 0; v < n; ++v) {
    if (row_of_var[v] >= 0) {
      elim[v] = static_cast<int>(elim_var_.size());
      elim_var_.push_back(v);
      elim_row_.push_back(row_of_var[v]);
      elim_coef_.push_back(p.scale()[v] / nlp.constraint_scale()[row_of_var[v]]);
    } else {
      red[v] = static_cast<int>(kept_var_.size());
      kept_var_.push_back(v);
    }
  }
  std::vector<int> red_row(static_cast<std::size_t>(m), -1);
  for (int r = 0; r < m; ++r)
    if (var_of_row[r] < 0) {
      red_row[r] = static_cast<int>(kept_row_.size());
      kept_row_.push_back(r);
    }
  for (std::size_t c = 0; c < cs.size(); ++c) {
    std::vector<std::pair<int, int>> mine;  // (index in the set's list, eliminated variable)
    for (std::size_t e = 0; e < elim_row_.size(); ++e)
      if (elim_row_[e] >= set_row0_[c] && elim_row_[e] < set_row0_[c] + cs[c]->size())
        mine.emplace_back(list_index[elim_row_[e]], static_cast<int>(e));
    if (mine.empty()) continue;
    def_sets_.push_back(static_cast<int>(c));
    set_elims_.push_back(std::move(mine));
  }

  // P = ∂z/∂y, per full variable: (kept column, Jacobian slot or −1, coefficient):
  // a kept variable is its own column; a defined one z_v = (a_v z_v − ḡ_r)/a_v has
  // ∂z_v/∂y_c = −J(r, c) / a_v.
  struct PEntry {
    int col, slot;
    double c;
  };
  std::vector<std::vector<PEntry>> P(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    if (red[v] >= 0) {
      P[v].push_back({red[v], -1, 1.0});
      continue;
    }
    const int e = elim[v], r = elim_row_[e];
    for (int s = row_begin[r]; s < row_begin[r + 1]; ++s)
      if (jc[s] != v) P[v].push_back({red[jc[s]], s, -1.0 / elim_coef_[e]});
  }

  // The symbolic products row by row (Gustavson): `slot[col]` marks the output slot of
  // a column in the current row, reset after the row.
  const int nk = static_cast<int>(kept_var_.size());
  std::vector<int> slot(static_cast<std::size_t>(nk), -1), touched;
  const auto entry = [&](int row, int col, std::vector<int>& rows, std::vector<int>& cols) {
    if (slot[col] < 0) {
      slot[col] = static_cast<int>(rows.size());
      rows.push_back(row);
      cols.push_back(col);
      touched.push_back(col);
    }
    return slot[col];
  };
  const auto end_row = [&] {
    for (int c : touched) slot[c] = -1;
    touched.clear();
  };

  // Jacobian of the kept rows: J_K P.
  elim_col_.assign(elim_var_.size(), {});
  for (int r = 0; r < m; ++r) {
    const int i = red_row[r];
    if (i < 0) continue;
    for (int s = row_begin[r]; s < row_begin[r + 1]; ++s) {
      const int v = jc[s];
      if (elim[v] >= 0) elim_col_[elim[v]].emplace_back(i, s);
      for (const PEntry& q : P[v]) jac_terms_.push_back({entry(i, q.col, jac_row_, jac_col_), s, q.slot, q.c});
    }
    end_row();
  }
  // Gradient: Pᵀ ∇f over the variables the costs read (terms index the full gradient
  // and the Jacobian, which it needs only when a cost reads a defined variable).
  std::vector<char> read(static_cast<std::size_t>(n), 0);
  for (const auto& f : p.costs()) {
    std::vector<int> vars;
    f->gradient_structure(vars);
    for (int v : vars) read[v] = 1;
  }
  for (int v = 0; v < n; ++v) {
    if (!read[v]) continue;
    grad_reads_defined_ = grad_reads_defined_ || elim[v] >= 0;
    for (const PEntry& q : P[v]) grad_terms_.push_back({q.col, v, q.slot, q.c});
  }

  // Hessian: T = H P over (full row, kept column), then the lower triangle of Pᵀ T.
  if (exact_hessian) {
    const std::vector<int>& hr = nlp.hessian_rows();
    const std::vector<int>& hc = nlp.hessian_cols();
    // The full symmetric H by rows: (column, lower-triangle slot).
    std::vector<std::vector<std::pair<int, int>>> H(static_cast<std::size_t>(n));
    for (std::size_t h = 0; h < hr.size(); ++h) {
      H[hr[h]].emplace_back(hc[h], static_cast<int>(h));
      if (hr[h] != hc[h]) H[hc[h]].emplace_back(hr[h], static_cast<int>(h));
    }
    std::vector<int> t_row, t_col;
    std::vector<std::vector<std::pair<int, int>>> T(static_cast<std::size_t>(n));  // per row: (column, T slot)
    for (int a = 0; a < n; ++a) {
      for (const auto& [b, h] : H[a])
        for (const PEntry& q : P[b]) pt_terms_.push_back({entry(a, q.col, t_row, t_col), h, q.slot, q.c});
      for (int c : touched) T[a].emplace_back(c, slot[c]);
      end_row();
    }
    pt_size_ = static_cast<int>(t_row.size());
    // Pᵀ by rows: per kept column i, the (full variable a, P entry) with P(a, i) != 0.
    std::vector<std::vector<std::pair<int, PEntry>>> Pt(static_cast<std::size_t>(nk));
    for (int a = 0; a < n; ++a)
      for (const PEntry& q : P[a]) Pt[q.col].emplace_back(a, q);
    for (int i = 0; i < nk; ++i) {
      for (const auto& [a, q] : Pt[i])
        for (const auto& [j, t] : T[a])
          if (j <= i) ptp_terms_.push_back({entry(i, j, hes_row_, hes_col_), t, q.slot, q.c});
      end_row();
    }
  }

  y_.assign(kept_var_.size(), 0.0);
  zbar_.resize(static_cast<std::size_t>(n));
  nlp.starting_point(zbar_.data());
  z_si_.resize(static_cast<std::size_t>(n));
  int largest = 1;
  for (int c : def_sets_) largest = std::max(largest, set_defined_[c]);
  g_set_.resize(static_cast<std::size_t>(largest));
  jac_.resize(jr.size());
  grad_.resize(static_cast<std::size_t>(n));
  g_full_.resize(static_cast<std::size_t>(std::max(m, 1)));
  lam_full_.resize(static_cast<std::size_t>(std::max(m, 1)));
  hes_full_.resize(nlp.hessian_rows().size());
  pt_.resize(static_cast<std::size_t>(std::max(pt_size_, 1)));
}

bool CondensedNlp::at(const double* y) {
  const std::size_t nk = kept_var_.size();
  if (have_point_ && std::memcmp(y, y_.data(), nk * sizeof(double)) == 0) return true;
  have_point_ = have_jac_ = have_grad_ = false;
  std::copy(y, y + nk, y_.begin());
  for (std::size_t k = 0; k < nk; ++k) zbar_[kept_var_[k]] = y[k];
  // The defining rows' h reads no defined variable (ConstraintSet::define).
  const Problem& p = nlp_.problem();
  const auto& s = p.scale();
  nlp_.to_si(zbar_.data(), z_si_.data());
  const auto& cs = p.constraints();
  for (std::size_t k = 0; k < def_sets_.size(); ++k) {
    if (!cs[def_sets_[k]]->define(z_si_.data(), g_set_.data())) return false;
    for (const auto& [index, e] : set_elims_[k]) zbar_[elim_var_[e]] = g_set_[index] / s[elim_var_[e]];
  }
  have_point_ = true;
  return true;
}

bool CondensedNlp::need_jacobian() {
  if (!have_jac_) have_jac_ = nlp_.jacobian(zbar_.data(), jac_.data());
  return have_jac_;
}
bool CondensedNlp::need_gradient() {
  if (!have_grad_) have_grad_ = nlp_.gradient(zbar_.data(), grad_.data());
  return have_grad_;
}

void CondensedNlp::variable_bounds(double* lower, double* upper) const {
  const int n = nlp_.num_variables();
  std::vector<double> lo(static_cast<std::size_t>(n)), hi(static_cast<std::size_t>(n));
  nlp_.variable_bounds(lo.data(), hi.data());
  restrict_variables(lo.data(), lower);
  restrict_variables(hi.data(), upper);
}

void CondensedNlp::constraint_bounds(double* lower, double* upper) const {
  const int m = nlp_.num_constraints();
  std::vector<double> lo(static_cast<std::size_t>(m)), hi(static_cast<std::size_t>(m));
  nlp_.constraint_bounds(lo.data(), hi.data());
  restrict_rows(lo.data(), lower);
  restrict_rows(hi.data(), upper);
}

void CondensedNlp::starting_point(double* y) const {
  std::vector<double> z(static_cast<std::size_t>(nlp_.num_variables()));
  nlp_.starting_point(z.data());
  restrict_variables(z.data(), y);
}

void CondensedNlp::restrict_variables(const double* full, double* kept) const {
  for (std::size_t k = 0; k < kept_var_.size(); ++k) kept[k] = full[kept_var_[k]];
}
void CondensedNlp::restrict_rows(const double* full, double* kept) const {
  for (std::size_t k = 0; k < kept_row_.size(); ++k) kept[k] = full[kept_row_[k]];
}

bool CondensedNlp::expand(const double* y, double* zbar) {
  if (!at(y)) return false;
  std::copy(zbar_.begin(), zbar_.end(), zbar);
  return true;
}

bool CondensedNlp::objective(const double* y, double& f) {
  return at(y) && nlp_.objective(zbar_.data(), f);
}

bool CondensedNlp::gradient(const double* y, double* grad) {
  if (!at(y) || !need_gradient() || (grad_reads_defined_ && !need_jacobian())) return false;
  std::fill(grad, grad + kept_var_.size(), 0.0);
  accumulate(grad_terms_, grad_.data(), jac_.data(), grad);
  return true;
}

bool CondensedNlp::constraints(const double* y, double* g) {
  if (!at(y) || !nlp_.constraints(zbar_.data(), g_full_.data())) return false;
  restrict_rows(g_full_.data(), g);
  return true;
}

bool CondensedNlp::jacobian(const double* y, double* values) {
  if (!at(y) || !need_jacobian()) return false;
  std::fill(values, values + jac_row_.size(), 0.0);
  accumulate(jac_terms_, jac_.data(), jac_.data(), values);
  return true;
}

bool CondensedNlp::defining_multipliers(double sigma, const double* lambda) {
  if (!need_jacobian() || (sigma != 0.0 && !need_gradient())) return false;
  for (std::size_t k = 0; k < kept_row_.size(); ++k) lam_full_[kept_row_[k]] = lambda[k];
  for (std::size_t e = 0; e < elim_var_.size(); ++e) {
    double d = sigma != 0.0 ? sigma * grad_[elim_var_[e]] : 0.0;
    for (const auto& [i, s] : elim_col_[e]) d += lambda[i] * jac_[s];
    lam_full_[elim_row_[e]] = -d / elim_coef_[e];
  }
  return true;
}

bool CondensedNlp::full_multipliers(const double* y, double sigma, const double* lambda, double* full) {
  if (!at(y) || !defining_multipliers(sigma, lambda)) return false;
  std::copy(lam_full_.begin(), lam_full_.begin() + nlp_.num_constraints(), full);
  return true;
}

bool CondensedNlp::hessian(const double* y, double sigma, const double* lambda, double* values) {
  if (!exact_hessian_ || !at(y) || !defining_multipliers(sigma, lambda)) return false;
  if (!nlp_.hessian(zbar_.data(), sigma, lam_full_.data(), hes_full_.data())) return false;
  std::fill(pt_.begin(), pt_.end(), 0.0);
  accumulate(pt_terms_, hes_full_.data(), jac_.data(), pt_.data());
  std::fill(values, values + hes_row_.size(), 0.0);
  accumulate(ptp_terms_, pt_.data(), jac_.data(), values);
  return true;
}

}  // namespace ascendo::opt
