// The stitched program: merges every piece's structure once, then scatters values.
#include "ascendo/opt/nlp.hpp"

#include <algorithm>
#include <cmath>

namespace ascendo::opt {

namespace {
/// Sorted unique (row, col) pairs and, for every input pair, its slot. Two stable
/// counting sorts (by column, then by row) order the pairs in linear time; the
/// problems here list tens of thousands of pairs, most of them repeated.
struct Pattern {
  std::vector<Entry> unique;
  std::vector<int> slot;  // per input pair, in input order
  void build(const std::vector<Entry>& all, int rows, int cols) {
    const std::size_t n = all.size();
    std::vector<int> by_col(n), order(n), count;
    count.assign(static_cast<std::size_t>(cols) + 1, 0);
    for (const Entry& e : all) ++count[e.second + 1];
    for (int c = 0; c < cols; ++c) count[c + 1] += count[c];
    for (std::size_t i = 0; i < n; ++i) by_col[count[all[i].second]++] = static_cast<int>(i);
    count.assign(static_cast<std::size_t>(rows) + 1, 0);
    for (const Entry& e : all) ++count[e.first + 1];
    for (int r = 0; r < rows; ++r) count[r + 1] += count[r];
    for (std::size_t k = 0; k < n; ++k) {
      const int i = by_col[k];
      order[count[all[i].first]++] = i;
    }
    unique.clear();
    slot.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Entry& e = all[order[k]];
      if (unique.empty() || unique.back() != e) unique.push_back(e);
      slot[order[k]] = static_cast<int>(unique.size()) - 1;
    }
  }
};
Entry lower(const Entry& e) { return e.first >= e.second ? e : Entry(e.second, e.first); }
}  // namespace

Nlp::Nlp(const Problem& p, bool structural_sparsity) : problem_(p), n_(p.num_variables()) {
  const auto& cs = p.constraints();
  const auto& s = p.scale();
  const double* at = structural_sparsity ? p.guess().data() : nullptr;
  for (const auto& c : cs) c->set_structure_point(at);
  for (const auto& f : p.costs()) f->set_structure_point(at);
  // Rows, bounds and row scales.
  for (const auto& c : cs) {
    row0_.push_back(m_);
    const int k = c->size();
    glo_.resize(m_ + k);
    ghi_.resize(m_ + k);
    gscale_.resize(m_ + k);
    c->bounds(&glo_[m_], &ghi_[m_]);
    c->scales(&gscale_[m_]);
    for (int r = m_; r < m_ + k; ++r)
      ASCENDO_CHECK(gscale_[r] > 0.0 && std::isfinite(gscale_[r]), "constraint scale must be positive");
    m_ += k;
  }
  // Jacobian.
  std::vector<std::vector<Entry>> cjac(cs.size());
  std::vector<Entry> all;
  for (std::size_t c = 0; c < cs.size(); ++c) {
    cs[c]->jacobian_structure(cjac[c]);
    for (Entry& e : cjac[c]) {
      ASCENDO_CHECK(e.first >= 0 && e.first < cs[c]->size() && e.second >= 0 && e.second < n_,
                    "Jacobian entry out of range");
      e.first += row0_[c];
      all.push_back(e);
    }
  }
  Pattern jac;
  jac.build(all, m_, n_);
  for (const Entry& e : jac.unique) {
    jac_row_.push_back(e.first);
    jac_col_.push_back(e.second);
  }
  cjac_slot_.resize(cs.size());
  cjac_factor_.resize(cs.size());
  std::size_t work = 0, next = 0;
  for (std::size_t c = 0; c < cs.size(); ++c) {
    cjac_slot_[c].assign(jac.slot.begin() + next, jac.slot.begin() + next + cjac[c].size());
    next += cjac[c].size();
    for (const Entry& e : cjac[c]) cjac_factor_[c].push_back(s[e.second] / gscale_[e.first]);
    work = std::max(work, cjac[c].size());
  }
  // Hessian of the Lagrangian: constraints then costs.
  std::vector<std::vector<Entry>> chess(cs.size());
  all.clear();
  for (std::size_t c = 0; c < cs.size(); ++c) {
    cs[c]->hessian_structure(chess[c]);
    for (Entry& e : chess[c]) {
      ASCENDO_CHECK(e.first >= 0 && e.first < n_ && e.second >= 0 && e.second < n_,
                    "Hessian entry out of range");
      e = lower(e);
      all.push_back(e);
    }
  }
  const auto& fs = p.costs();
  std::vector<std::vector<Entry>> fhess(fs.size());
  fgrad_var_.resize(fs.size());
  for (std::size_t f = 0; f < fs.size(); ++f) {
    fs[f]->gradient_structure(fgrad_var_[f]);
    fs[f]->hessian_structure(fhess[f]);
    for (Entry& e : fhess[f]) {
      ASCENDO_CHECK(e.first >= 0 && e.first < n_ && e.second >= 0 && e.second < n_,
                    "cost Hessian entry out of range");
      e = lower(e);
      all.push_back(e);
    }
    for (int v : fgrad_var_[f]) ASCENDO_CHECK(v >= 0 && v < n_, "cost gradient variable out of range");
    work = std::max({work, fgrad_var_[f].size(), fhess[f].size()});
  }
  Pattern hes;
  hes.build(all, n_, n_);
  for (const Entry& e : hes.unique) {
    hes_row_.push_back(e.first);
    hes_col_.push_back(e.second);
  }
  chess_slot_.resize(cs.size());
  chess_factor_.resize(cs.size());
  next = 0;
  for (std::size_t c = 0; c < cs.size(); ++c) {
    chess_slot_[c].assign(hes.slot.begin() + next, hes.slot.begin() + next + chess[c].size());
    next += chess[c].size();
    for (const Entry& e : chess[c]) chess_factor_[c].push_back(s[e.first] * s[e.second]);
    work = std::max(work, chess[c].size());
  }
  fhess_slot_.resize(fs.size());
  fhess_factor_.resize(fs.size());
  for (std::size_t f = 0; f < fs.size(); ++f) {
    fhess_slot_[f].assign(hes.slot.begin() + next, hes.slot.begin() + next + fhess[f].size());
    next += fhess[f].size();
    for (const Entry& e : fhess[f]) fhess_factor_[f].push_back(s[e.first] * s[e.second]);
  }
  z_.resize(n_);
  work_.resize(std::max<std::size_t>(work, 1));
  lam_.resize(std::max(m_, 1));
}

void Nlp::variable_bounds(double* lo, double* hi) const {
  const auto& p = problem_;
  for (int i = 0; i < n_; ++i) {
    lo[i] = std::isfinite(p.lower()[i]) ? p.lower()[i] / p.scale()[i] : -2e19;
    hi[i] = std::isfinite(p.upper()[i]) ? p.upper()[i] / p.scale()[i] : 2e19;
  }
}

void Nlp::constraint_bounds(double* lo, double* hi) const {
  for (int r = 0; r < m_; ++r) {
    lo[r] = std::isfinite(glo_[r]) ? glo_[r] / gscale_[r] : -2e19;
    hi[r] = std::isfinite(ghi_[r]) ? ghi_[r] / gscale_[r] : 2e19;
  }
}

void Nlp::starting_point(double* zbar) const { to_scaled(problem_.guess().data(), zbar); }

void Nlp::to_si(const double* zbar, double* z) const {
  for (int i = 0; i < n_; ++i) z[i] = zbar[i] * problem_.scale()[i];
}
void Nlp::to_scaled(const double* z, double* zbar) const {
  for (int i = 0; i < n_; ++i) zbar[i] = z[i] / problem_.scale()[i];
}

bool Nlp::objective(const double* zbar, double& f) {
  to_si(zbar, z_.data());
  f = 0.0;
  for (const auto& c : problem_.costs()) {
    double v = 0.0;
    if (!c->evaluate(z_.data(), v)) return false;
    f += v;
  }
  f /= problem_.objective_scale();
  return std::isfinite(f);
}

bool Nlp::gradient(const double* zbar, double* grad) {
  to_si(zbar, z_.data());
  std::fill(grad, grad + n_, 0.0);
  const double fs = problem_.objective_scale();
  const auto& cs = problem_.costs();
  for (std::size_t f = 0; f < cs.size(); ++f) {
    if (!cs[f]->gradient(z_.data(), work_.data())) return false;
    const auto& vars = fgrad_var_[f];
    for (std::size_t e = 0; e < vars.size(); ++e)
      grad[vars[e]] += work_[e] * problem_.scale()[vars[e]] / fs;
  }
  return true;
}

bool Nlp::constraints(const double* zbar, double* g) {
  to_si(zbar, z_.data());
  const auto& cs = problem_.constraints();
  for (std::size_t c = 0; c < cs.size(); ++c)
    if (!cs[c]->evaluate(z_.data(), g + row0_[c])) return false;
  for (int r = 0; r < m_; ++r) g[r] /= gscale_[r];
  return true;
}

bool Nlp::jacobian(const double* zbar, double* values) {
  to_si(zbar, z_.data());
  std::fill(values, values + jac_row_.size(), 0.0);
  const auto& cs = problem_.constraints();
  for (std::size_t c = 0; c < cs.size(); ++c) {
    if (!cs[c]->jacobian(z_.data(), work_.data())) return false;
    const auto& slot = cjac_slot_[c];
    const auto& fac = cjac_factor_[c];
    for (std::size_t e = 0; e < slot.size(); ++e) values[slot[e]] += work_[e] * fac[e];
  }
  return true;
}

bool Nlp::hessian(const double* zbar, double sigma, const double* lambda, double* values) {
  to_si(zbar, z_.data());
  std::fill(values, values + hes_row_.size(), 0.0);
  for (int r = 0; r < m_; ++r) lam_[r] = lambda[r] / gscale_[r];
  const auto& cs = problem_.constraints();
  for (std::size_t c = 0; c < cs.size(); ++c) {
    if (!cs[c]->hessian(z_.data(), &lam_[row0_[c]], work_.data())) return false;
    const auto& slot = chess_slot_[c];
    const auto& fac = chess_factor_[c];
    for (std::size_t e = 0; e < slot.size(); ++e) values[slot[e]] += work_[e] * fac[e];
  }
  const double w = sigma / problem_.objective_scale();
  const auto& fs = problem_.costs();
  if (w != 0.0) {
    for (std::size_t f = 0; f < fs.size(); ++f) {
      if (!fs[f]->hessian(z_.data(), w, work_.data())) return false;
      const auto& slot = fhess_slot_[f];
      const auto& fac = fhess_factor_[f];
      for (std::size_t e = 0; e < slot.size(); ++e) values[slot[e]] += work_[e] * fac[e];
    }
  }
  return true;
}

std::string Nlp::constraint_name(int row) const {
  const auto& cs = problem_.constraints();
  for (std::size_t c = 0; c < cs.size(); ++c)
    if (row >= row0_[c] && row < row0_[c] + cs[c]->size())
      return cs[c]->name() + " row " + std::to_string(row - row0_[c]);
  return "";
}

double Nlp::max_violation(const double* g) const {
  double worst = 0.0;
  for (int r = 0; r < m_; ++r) {
    const double lo = glo_[r] / gscale_[r], hi = ghi_[r] / gscale_[r];
    worst = std::max({worst, lo - g[r], g[r] - hi});
  }
  return worst;
}

}  // namespace ascendo::opt
