#pragma once
/// \file
/// The building blocks of an optimiser problem (ifopt style): each piece owns its
/// size, bounds, scaling and derivative sparsity; `ascendo::opt::Problem` stitches
/// them into one nonlinear program.
///
/// Every piece works in SI units on the full decision vector `z` (SI values,
/// indexed by global variable number). The framework converts to the canonical
/// (scaled) variables the solver sees: z = s ⊙ z̄, g = s_g ⊙ ḡ.
///
/// Structure contract:
///  - `jacobian_structure` appends (local row, global variable) pairs; `jacobian`
///    writes one value per pair, in the same order. A pair may repeat; repeated
///    values add.
///  - `hessian_structure` appends (global variable, global variable) pairs, each the
///    lower-triangle entry of a *local* Hessian (the pieces below list local pairs
///    i ≥ j over distinct inputs); the framework orders each pair and adds repeats.
///    `hessian` writes Σ_r λ_r ∇² g_r (λ in SI, one per local row) in that order.
///  - Evaluation returns false when it cannot produce finite numbers; it never
///    throws through the solver.
///
/// The templated pieces (`SiteConstraint`, `SiteCost`) differentiate a user functor
/// `template<class T> void operator()(const T* in, const Site& s, T* out) const`
/// with `Dual` (Jacobian) and `Taped` (Hessian, forward-over-reverse); no derivative
/// is written by hand.

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/opt/autodiff.hpp"

namespace ascendo::opt {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

using Entry = std::pair<int, int>;

/// A contiguous block of decision variables (global indices offset .. offset+size-1).
struct VarBlock {
  int offset = -1;
  int size = 0;
  int operator[](int k) const { return offset + k; }
  bool valid() const { return offset >= 0 && size > 0; }
};

/// A block of constraints lower <= g(z) <= upper.
class ConstraintSet {
 public:
  virtual ~ConstraintSet() = default;
  virtual std::string name() const = 0;
  virtual int size() const = 0;
  /// SI bounds, `size()` each.
  virtual void bounds(double* lower, double* upper) const = 0;
  /// SI magnitude of one canonical unit of each row (the solver sees g / scale).
  virtual void scales(double* s) const {
    for (int k = 0; k < size(); ++k) s[k] = 1.0;
  }
  /// Derives the structural sparsity of the piece's derivatives with the branches its
  /// functions take at z (SI; the Nlp passes the starting point), so that the
  /// structure lists only entries that can be non-zero; nullptr: dense blocks again.
  /// Pieces without an override keep the structure they declare.
  virtual void set_structure_point(const double* /*z*/) {}
  virtual void jacobian_structure(std::vector<Entry>& entries) const = 0;
  virtual void hessian_structure(std::vector<Entry>& entries) const = 0;
  virtual bool evaluate(const double* z, double* g) const = 0;
  virtual bool jacobian(const double* z, double* values) const = 0;
  virtual bool hessian(const double* z, const double* lambda, double* values) const = 0;
  /// Rows that define one variable each explicitly: appends (local row r, global
  /// variable v) when row r is g_r(z) = z_v − h_r(z) with bounds 0 = g_r = 0, a unit
  /// coefficient on z_v in SI, and h_r reading neither z_v nor any other variable a row
  /// defines. A condensed transcription (CondensedNlp) eliminates such variables,
  /// z_v = h_r(z), and their rows. Pieces without an override define none.
  virtual void definitions(std::vector<Entry>& /*rows_vars*/) const {}
  /// h_r(z) of every row `definitions` lists, in its order (SI): the defined variables'
  /// values at z, whatever z holds for them. False when they are not finite. The
  /// default evaluates the whole set and takes z_v − g_r; a piece whose other rows read
  /// the defined variables should override it, so that stale values of them cannot
  /// make it fail.
  virtual bool define(const double* z, double* h) const {
    std::vector<Entry> d;
    definitions(d);
    std::vector<double> g(static_cast<std::size_t>(size()));
    if (!evaluate(z, g.data())) return false;
    for (std::size_t k = 0; k < d.size(); ++k) {
      h[k] = z[d[k].second] - g[static_cast<std::size_t>(d[k].first)];
      if (!std::isfinite(h[k])) return false;
    }
    return true;
  }
};

/// An additive term of the objective (minimised).
class CostTerm {
 public:
  virtual ~CostTerm() = default;
  virtual std::string name() const = 0;
  /// As ConstraintSet::set_structure_point.
  virtual void set_structure_point(const double* /*z*/) {}
  virtual void gradient_structure(std::vector<int>& variables) const = 0;
  virtual void hessian_structure(std::vector<Entry>& entries) const = 0;
  virtual bool evaluate(const double* z, double& value) const = 0;
  virtual bool gradient(const double* z, double* values) const = 0;
  /// weight × ∇² cost, in `hessian_structure` order.
  virtual bool hessian(const double* z, double weight, double* values) const = 0;
};

/// Where a site function is evaluated: its input variables and two numbers the
/// function may use (for phase points: the fraction of the phase `tau` and a
/// quadrature weight).
template <int NIN>
struct Site {
  std::array<int, NIN> input{};
  double tau = 0.0;
  double weight = 1.0;
};

namespace detail {
inline bool all_finite(const double* v, int n) {
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(v[k])) return false;
  return true;
}
template <int NIN>
void lower_triangle(const std::array<int, NIN>& in, std::vector<Entry>& e) {
  for (int i = 0; i < NIN; ++i)
    for (int j = 0; j <= i; ++j) e.emplace_back(in[i], in[j]);
}
/// The entries of a block f: R^N -> R^NOUT that a piece lists: per output the inputs
/// it depends on, and the Hessian's lower-triangle pairs (a >= b) in packed order
/// (a(a+1)/2 + b, the order of `weighted_hessian`). Dense until `assign`.
template <int N, int NOUT>
class BlockSparsity {
 public:
  BlockSparsity() { assign(LocalSparsity<N, NOUT>::dense()); }
  void assign(const LocalSparsity<N, NOUT>& s) {
    pattern_ = s;
    for (int o = 0; o < NOUT; ++o) {
      cols_[o].clear();
      for (int a = 0; a < N; ++a)
        if (s.jacobian[o].test(static_cast<std::size_t>(a))) cols_[o].push_back(a);
    }
    pairs_.clear();
    packed_.clear();
    for (int a = 0; a < N; ++a)
      for (int b = 0; b <= a; ++b)
        if (s.hessian[a].test(static_cast<std::size_t>(b)) || s.hessian[b].test(static_cast<std::size_t>(a))) {
          pairs_.emplace_back(a, b);
          packed_.push_back(a * (a + 1) / 2 + b);
        }
  }
  /// Inputs of output o, ascending.
  const std::vector<int>& cols(int o) const { return cols_[o]; }
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  const std::vector<int>& packed() const { return packed_; }
  const LocalSparsity<N, NOUT>& pattern() const { return pattern_; }
  /// False when a derivative outside the pattern is non-zero: the iterate took a
  /// branch the structure point did not (jac: NOUT × N row-major; hess: packed).
  bool covers(const double* jac, const double* hess) const {
    for (int o = 0; o < NOUT && jac; ++o)
      for (int a = 0; a < N; ++a)
        if (jac[o * N + a] != 0.0 && !pattern_.jacobian[o].test(static_cast<std::size_t>(a))) return false;
    if (hess) {
      int k = 0;
      for (int a = 0; a < N; ++a)
        for (int b = 0; b <= a; ++b, ++k)
          if (hess[k] != 0.0 && !pattern_.hessian[a].test(static_cast<std::size_t>(b))) return false;
    }
    return true;
  }

 private:
  LocalSparsity<N, NOUT> pattern_;
  std::array<std::vector<int>, NOUT> cols_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<int> packed_;
};

template <int NIN>
void check_distinct(const std::array<int, NIN>& in) {
  for (int i = 0; i < NIN; ++i) {
    ASCENDO_CHECK(in[i] >= 0, "site input is not a variable");
    for (int j = 0; j < i; ++j) ASCENDO_CHECK(in[i] != in[j], "site inputs must be distinct");
  }
}
}  // namespace detail

/// NOUT constraints per site, the same functor at every site, bounds per output.
template <int NIN, int NOUT, class F>
class SiteConstraint final : public ConstraintSet {
 public:
  SiteConstraint(std::string name, F f, std::vector<Site<NIN>> sites,
                 std::array<double, NOUT> lower, std::array<double, NOUT> upper,
                 std::array<double, NOUT> scale)
      : name_(std::move(name)), f_(std::move(f)), sites_(std::move(sites)),
        lower_(lower), upper_(upper), scale_(scale) {
    for (const auto& s : sites_) detail::check_distinct<NIN>(s.input);
  }
  std::string name() const override { return name_; }
  int size() const override { return static_cast<int>(sites_.size()) * NOUT; }
  void bounds(double* lo, double* hi) const override {
    for (std::size_t s = 0; s < sites_.size(); ++s)
      for (int o = 0; o < NOUT; ++o) {
        lo[s * NOUT + o] = lower_[o];
        hi[s * NOUT + o] = upper_[o];
      }
  }
  void scales(double* sc) const override {
    for (std::size_t s = 0; s < sites_.size(); ++s)
      for (int o = 0; o < NOUT; ++o) sc[s * NOUT + o] = scale_[o];
  }
  void set_structure_point(const double* z) override {
    LocalSparsity<NIN, NOUT> p;
    if (z == nullptr || sites_.empty()) {
      p = LocalSparsity<NIN, NOUT>::dense();
    } else {
      for (const auto& site : sites_) {
        double in[NIN];
        for (int i = 0; i < NIN; ++i) in[i] = z[site.input[i]];
        add_structural_sparsity<NIN, NOUT>(
            in, [&](const Structural<NIN>* x, Structural<NIN>* out) { f_(x, site, out); }, p);
      }
    }
    sparsity_.assign(p);
  }
  void jacobian_structure(std::vector<Entry>& e) const override {
    for (std::size_t s = 0; s < sites_.size(); ++s)
      for (int o = 0; o < NOUT; ++o)
        for (int i : sparsity_.cols(o)) e.emplace_back(static_cast<int>(s) * NOUT + o, sites_[s].input[i]);
  }
  void hessian_structure(std::vector<Entry>& e) const override {
    for (const auto& s : sites_)
      for (const auto& [a, b] : sparsity_.pairs()) e.emplace_back(s.input[a], s.input[b]);
  }
  bool evaluate(const double* z, double* g) const override {
    for (std::size_t s = 0; s < sites_.size(); ++s) {
      double in[NIN];
      for (int i = 0; i < NIN; ++i) in[i] = z[sites_[s].input[i]];
      f_(in, sites_[s], g + s * NOUT);
    }
    return detail::all_finite(g, size());
  }
  bool jacobian(const double* z, double* values) const override {
    using D = Dual<NIN>;
    double* v = values;
    for (const auto& site : sites_) {
      D in[NIN], out[NOUT];
      for (int i = 0; i < NIN; ++i) in[i] = D::variable(z[site.input[i]], i);
      f_(in, site, out);
      double jac[NOUT * NIN];
      for (int o = 0; o < NOUT; ++o)
        for (int i = 0; i < NIN; ++i) jac[o * NIN + i] = out[o].v(i);
      if (!sparsity_.covers(jac, nullptr)) return false;
      for (int o = 0; o < NOUT; ++o)
        for (int i : sparsity_.cols(o)) *v++ = jac[o * NIN + i];
    }
    return detail::all_finite(values, static_cast<int>(v - values));
  }
  bool hessian(const double* z, const double* lambda, double* values) const override {
    using Tp = Taped<NIN>;
    constexpr int kPacked = NIN * (NIN + 1) / 2;
    const std::vector<int>& packed = sparsity_.packed();
    double* v = values;
    for (std::size_t s = 0; s < sites_.size(); ++s) {
      const double* lam = lambda + s * NOUT;
      bool any = false;
      for (int o = 0; o < NOUT; ++o) any = any || lam[o] != 0.0;
      if (!any || packed.empty()) {
        for (std::size_t k = 0; k < packed.size(); ++k) *v++ = 0.0;
        continue;
      }
      double in[NIN], grad[NIN], hess[kPacked];
      for (int i = 0; i < NIN; ++i) in[i] = z[sites_[s].input[i]];
      const Site<NIN>& site = sites_[s];
      weighted_hessian<NIN, NOUT>(
          in, lam, [&](const Tp* x, Tp* out) { f_(x, site, out); }, grad, hess);
      if (!sparsity_.covers(nullptr, hess)) return false;
      for (int k : packed) *v++ = hess[k];
    }
    return detail::all_finite(values, static_cast<int>(v - values));
  }
  const F& function() const { return f_; }

 private:
  std::string name_;
  F f_;
  std::vector<Site<NIN>> sites_;
  std::array<double, NOUT> lower_, upper_, scale_;
  detail::BlockSparsity<NIN, NOUT> sparsity_;
};

/// Σ over sites of a scalar functor `template<class T> T operator()(const T* in,
/// const Site<NIN>& s) const`.
template <int NIN, class F>
class SiteCost final : public CostTerm {
 public:
  SiteCost(std::string name, F f, std::vector<Site<NIN>> sites)
      : name_(std::move(name)), f_(std::move(f)), sites_(std::move(sites)) {
    for (const auto& s : sites_) detail::check_distinct<NIN>(s.input);
  }
  std::string name() const override { return name_; }
  void set_structure_point(const double* z) override {
    LocalSparsity<NIN, 1> p;
    if (z == nullptr || sites_.empty()) {
      p = LocalSparsity<NIN, 1>::dense();
    } else {
      for (const auto& site : sites_) {
        double in[NIN];
        for (int i = 0; i < NIN; ++i) in[i] = z[site.input[i]];
        add_structural_sparsity<NIN, 1>(
            in, [&](const Structural<NIN>* x, Structural<NIN>* out) { out[0] = f_(x, site); }, p);
      }
    }
    sparsity_.assign(p);
  }
  void gradient_structure(std::vector<int>& vars) const override {
    for (const auto& s : sites_)
      for (int i : sparsity_.cols(0)) vars.push_back(s.input[i]);
  }
  void hessian_structure(std::vector<Entry>& e) const override {
    for (const auto& s : sites_)
      for (const auto& [a, b] : sparsity_.pairs()) e.emplace_back(s.input[a], s.input[b]);
  }
  bool evaluate(const double* z, double& value) const override {
    value = 0.0;
    for (const auto& site : sites_) {
      double in[NIN];
      for (int i = 0; i < NIN; ++i) in[i] = z[site.input[i]];
      value += f_(in, site);
    }
    return std::isfinite(value);
  }
  bool gradient(const double* z, double* values) const override {
    using D = Dual<NIN>;
    double* v = values;
    for (const auto& site : sites_) {
      D in[NIN];
      for (int i = 0; i < NIN; ++i) in[i] = D::variable(z[site.input[i]], i);
      const D out = f_(in, site);
      if (!sparsity_.covers(out.v.data(), nullptr)) return false;
      for (int i : sparsity_.cols(0)) *v++ = out.v(i);
    }
    return detail::all_finite(values, static_cast<int>(v - values));
  }
  bool hessian(const double* z, double weight, double* values) const override {
    using Tp = Taped<NIN>;
    constexpr int kPacked = NIN * (NIN + 1) / 2;
    const std::vector<int>& packed = sparsity_.packed();
    double* v = values;
    for (const auto& site : sites_) {
      if (packed.empty()) break;
      double in[NIN], grad[NIN], hess[kPacked];
      for (int i = 0; i < NIN; ++i) in[i] = z[site.input[i]];
      weighted_hessian<NIN, 1>(
          in, &weight, [&](const Tp* x, Tp* out) { out[0] = f_(x, site); }, grad, hess);
      if (!sparsity_.covers(nullptr, hess)) return false;
      for (int k : packed) *v++ = hess[k];
    }
    return detail::all_finite(values, static_cast<int>(v - values));
  }

 private:
  std::string name_;
  F f_;
  std::vector<Site<NIN>> sites_;
  detail::BlockSparsity<NIN, 1> sparsity_;
};

}  // namespace ascendo::opt
