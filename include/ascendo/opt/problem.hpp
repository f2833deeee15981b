#pragma once
/// \file
/// A multi-phase optimal-control problem transcribed by Hermite–Simpson collocation
/// (separated form) or, per phase, by Legendre–Gauss–Radau collocation, as a program
/// the user can keep extending.
///
/// Decision variables of a phase with N segments (see docs/optimizer.md):
///   t0, D, then for each of the 2N+1 points j = 0..2N (node, midpoint, node, ...)
///   the state x_j and the control u_j, at time t_j = t0 + τ_j D. The nodes sit at
///   the mesh fractions τ_2k = s_k (0 = s_0 < s_1 < ... < s_N = 1; uniform s_k = k/N
///   unless PhaseSpec::mesh says otherwise), the midpoints halfway between.
/// Per segment k (nodes j = 2k, 2k+2, midpoint m = 2k+1, length h_k = s_k+1 − s_k),
/// with F_j = D f(t_j, x_j, u_j, p):
///   Hermite:  x_m − (x_2k + x_2k+2)/2 − h_k (F_2k − F_2k+2) / 8 = 0
///   Simpson:  x_2k+2 − x_2k − h_k (F_2k + 4 F_m + F_2k+2) / 6   = 0
/// (written with n_k = 1/h_k, which is N on a uniform mesh).
/// Both are linear in the variables plus weighted sums of F at single points, so the
/// Jacobian is built from one small block per point and the Hessian of the
/// Lagrangian from one (2 + nx + nu + np)² block per point, the second derivatives of
/// the multiplier-weighted F_j by forward-over-reverse AD (`Taped`). The blocks are
/// dense unless the Nlp asks for structural sparsity (set_structure_point): then they
/// list only the structural non-zeros of f (e.g. d(position rate)/d(mass) = 0), found
/// by evaluating f with `Structural` scalars at the starting point.
///
/// A dynamics functor provides `static constexpr int kStates, kControls, kParams`
/// and `template<class T> void operator()(const T& t, const T* x, const T* u,
/// const T* p, T* dx) const`. It is differentiated with `Dual` (Jacobian) and `Taped` (Hessian),
/// and its sparsity comes from `Structural`.
///
/// Radau collocation (PhaseSpec::collocation = kRadau, K = radau_points, opt/radau.hpp):
/// each segment k holds the K collocation points r_0 = −1 < ... < r_K−1 of the rule,
/// mapped to τ = s_k + (1 + r_i) h_k / 2, so a phase has N K + 1 points (the last one is
/// the phase's end). Per segment, the state is the polynomial of degree K through its
/// K points and the next segment's first point; the defects are
///   Σ_l D_il x_kK+l − (h_k / 2) F_kK+i = 0,  i = 0..K−1,
/// and the control is the polynomial of degree K − 1 through the collocation points: the
/// control at the last point is held to its value there (radau_end_control), and path
/// constraints and the Lagrange cost (weights h_k w_i / 2) apply at the collocation
/// points only.
///
/// After a builder has made a problem (for example AscentProgram,
/// ascent_program.hpp), the user may add variables, constraints and costs: nothing
/// is frozen until `solve()`.

#include <algorithm>
#include <array>
#include <bitset>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "ascendo/core/error.hpp"
#include "ascendo/opt/autodiff.hpp"
#include "ascendo/opt/pieces.hpp"
#include "ascendo/opt/radau.hpp"

namespace ascendo::opt {

/// Typed handle of a phase; the dimensions are part of the type so that templated
/// constraints added to it know their input size at compile time.
template <int NX, int NU, int NP>
struct PhaseHandle {
  static constexpr int kStates = NX, kControls = NU, kParams = NP;
  int index = -1;
};

/// How a phase is transcribed (see the file comment).
enum class Collocation { kHermiteSimpson, kRadau };
const char* to_string(Collocation c);

/// Bounds, scales and mesh of one phase (SI units).
struct PhaseSpec {
  std::string name = "phase";
  int segments = 20;                 ///< collocation segments
  Collocation collocation = Collocation::kHermiteSimpson;
  int radau_points = 3;              ///< K collocation points per segment (kRadau), 1..kMaxRadauPoints
  /// Node fractions of the phase duration, s_0 = 0 < s_1 < ... < s_N = 1 (N + 1 values,
  /// N = segments); empty: the uniform mesh s_k = k/N.
  std::vector<double> mesh;
  double start_time_lower_s = 0.0;   ///< t0 bounds; equal bounds fix it
  double start_time_upper_s = 0.0;
  double duration_lower_s = 1.0;     ///< D bounds; equal bounds fix it (solid motor)
  double duration_upper_s = 1.0;
  double time_scale_s = 1.0;         ///< canonical time unit
  std::vector<double> state_lower, state_upper, state_scale;        ///< nx each
  std::vector<double> control_lower, control_upper, control_scale;  ///< nu each

  /// Throws InputError (key "phase <name>.<field>") when sizes or values are wrong.
  void validate(int nx, int nu) const;
};

/// Double-precision dynamics of a phase, for interpolants and re-simulation.
class PhaseRate {
 public:
  virtual ~PhaseRate() = default;
  virtual void rate(double t, const double* x, const double* u, const double* p,
                    double* dx) const = 0;
};

/// Where a phase's variables live in the decision vector.
struct PhaseLayout {
  std::string name;
  int nx = 0, nu = 0, np = 0;
  int segments = 0;
  std::vector<double> mesh;  ///< node fractions (PhaseSpec::mesh); empty: uniform
  std::shared_ptr<const RadauRule> radau;  ///< the rule of a Radau phase; null: Hermite–Simpson
  int start_time = -1;   ///< index of t0
  int duration = -1;     ///< index of D
  int first_point = -1;  ///< index of x_0(0)
  VarBlock params;       ///< static parameters the dynamics reads (may be empty)
  std::shared_ptr<const PhaseRate> dynamics;

  Collocation collocation() const { return radau ? Collocation::kRadau : Collocation::kHermiteSimpson; }
  /// Points per segment besides its right end: 2 (node, midpoint) or K.
  int per_segment() const { return radau ? radau->points : 2; }
  int points() const { return per_segment() * segments + 1; }
  int stride() const { return nx + nu; }
  /// Node fraction s_k.
  double node(int k) const { return mesh.empty() ? static_cast<double>(k) / segments : mesh[k]; }
  /// Fraction of the duration at point j.
  double tau(int j) const {
    if (radau) {
      if (j + 1 == points()) return 1.0;
      const int K = radau->points, k = j / K;
      const double a = node(k), b = k + 1 == segments ? 1.0 : node(k + 1);
      return a + 0.5 * (1.0 + radau->root[static_cast<std::size_t>(j % K)]) * (b - a);
    }
    if (mesh.empty()) return static_cast<double>(j) / (2.0 * segments);
    const int k = j / 2;
    return j % 2 == 0 ? mesh[k] : 0.5 * (mesh[k] + mesh[k + 1]);
  }
  /// Whether point j is a segment boundary (a node).
  bool at_node(int j) const { return j % per_segment() == 0; }
  /// Whether the defects evaluate the dynamics at point j (all but a Radau phase's last).
  bool collocated(int j) const { return !radau || j + 1 < points(); }
  /// n_k = 1 / h_k of segment k (the segment count on a uniform mesh).
  double inverse_length(int k) const {
    return mesh.empty() ? static_cast<double>(segments) : 1.0 / (mesh[k + 1] - mesh[k]);
  }
  VarBlock state(int j) const { return {first_point + j * stride(), nx}; }
  VarBlock control(int j) const { return {first_point + j * stride() + nx, nu}; }
  VarBlock initial_state() const { return state(0); }
  VarBlock final_state() const { return state(points() - 1); }
  /// Point indices of a Hermite–Simpson phase: nodes are even, midpoints odd.
  static bool is_node(int j) { return j % 2 == 0; }
};

/// Sampled guess of one phase: times and the state and control at each time.
struct PhaseGuess {
  std::vector<double> time_s;
  std::vector<Eigen::VectorXd> state;
  std::vector<Eigen::VectorXd> control;
};

namespace detail {

template <class Dyn>
class DynamicsRate final : public PhaseRate {
 public:
  explicit DynamicsRate(Dyn d) : dyn_(std::move(d)) {}
  void rate(double t, const double* x, const double* u, const double* p,
            double* dx) const override {
    dyn_(t, x, u, p, dx);
  }

 private:
  Dyn dyn_;
};

/// What the collocation defects of a phase share, point by point: the rates
/// F_j = D f(t_j, x_j, u_j, p) at its collocated points, their derivatives over
/// (t0, D, y_j), and the Hessian block of a multiplier-weighted F_j (dense, or the
/// structural pattern from set_structure_point).
template <class Dyn>
class PointCollocation : public ConstraintSet {
 public:
  static constexpr int NX = Dyn::kStates, NU = Dyn::kControls, NP = Dyn::kParams;
  static constexpr int NY = NX + NU + NP;  ///< per-point inputs besides time
  static constexpr int NA = 1 + NY;        ///< AD inputs: (t, x, u, p)
  static constexpr int NL = 2 + NY;        ///< local Hessian inputs: (t0, D, x, u, p)

  PointCollocation(Dyn dyn, PhaseLayout layout, std::vector<double> state_scale)
      : dyn_(std::move(dyn)), L_(std::move(layout)), xs_(std::move(state_scale)),
        f_(NX * L_.points()), jf_(NX * NA * L_.points()) {}

  std::string name() const override { return "collocation defects (" + L_.name + ")"; }
  void bounds(double* lo, double* hi) const override {
    std::fill(lo, lo + size(), 0.0);
    std::fill(hi, hi + size(), 0.0);
  }

  /// The pattern of ∂F_j/∂(t0, D, y) and of the Hessian of w·F_j, the same at every
  /// point: the union of the structural sparsity of f (Structural scalars) over the
  /// phase's collocated points at z.
  void set_structure_point(const double* z) override {
    if (z == nullptr) {
      local_.assign(LocalSparsity<NL, NX>::dense());
      rate_ = LocalSparsity<NA, NX>::dense();
      return;
    }
    LocalSparsity<NA, NX> f;  // of f over (t, y)
    for (int j = 0; j < L_.points(); ++j) {
      if (!L_.collocated(j)) continue;
      double ty[NA];
      gather(z, j, ty[0], ty + 1);
      add_structural_sparsity<NA, NX>(
          ty, [this](const Structural<NA>* in, Structural<NA>* out) {
            dyn_(in[0], in + 1, in + 1 + NX, in + 1 + NX + NU, out);
          }, f);
    }
    rate_ = f;
    // F = D f(t0 + tau D, y) over (t0, D, y): t0 where f reads t, D always (F = D f).
    LocalSparsity<NL, NX> F;
    std::bitset<NA> reads;  // inputs any row reads
    for (int i = 0; i < NX; ++i) reads |= f.jacobian[i];
    const auto to_local = [](int a) { return a == 0 ? 0 : a + 1; };  // t -> t0, y_a -> 2 + a
    for (int i = 0; i < NX; ++i) {
      F.jacobian[i].set(1);
      for (int a = 0; a < NA; ++a)
        if (f.jacobian[i].test(static_cast<std::size_t>(a))) F.jacobian[i].set(static_cast<std::size_t>(to_local(a)));
    }
    const auto pair = [&F](int a, int b) {
      F.hessian[a].set(static_cast<std::size_t>(b));
      F.hessian[b].set(static_cast<std::size_t>(a));
    };
    for (int a = 0; a < NA; ++a) {
      for (int b = 0; b <= a; ++b)
        if (f.hessian[a].test(static_cast<std::size_t>(b))) pair(to_local(a), to_local(b));
      // (y_a or t0, D): from ∂f/∂(t, y_a) (F = D f) and τ D ∂²f/∂t∂y_a.
      if (reads.test(static_cast<std::size_t>(a))) pair(to_local(a), 1);
    }
    if (reads.test(0)) pair(1, 1);  // 2τ ∂f/∂t + τ² D ∂²f/∂t²
    local_.assign(F);
  }

  void hessian_structure(std::vector<Entry>& e) const override {
    for (int j = 0; j < L_.points(); ++j) {
      if (!L_.collocated(j)) continue;
      const auto in = local_inputs(j);
      for (const auto& [a, b] : local_.pairs()) e.emplace_back(in[a], in[b]);
    }
  }

 protected:
  /// f at the points j = 0, step, 2 step, ... that are collocated.
  void rates(const double* z, int step) const {
    for (int j = 0; j < L_.points(); j += step) {
      if (!L_.collocated(j)) continue;
      double t, y[NY];
      gather(z, j, t, y);
      dyn_(t, y, y + NX, y + NX + NU, &f_[NX * j]);
    }
  }
  /// f and ∂f/∂(t, y) at every collocated point; false when an iterate leaves the
  /// structural pattern.
  bool rate_jacobians(const double* z) const {
    using Dl = Dual<NA>;
    for (int j = 0; j < L_.points(); ++j) {
      if (!L_.collocated(j)) continue;
      double t, y[NY];
      gather(z, j, t, y);
      Dl ta = Dl::variable(t, 0), ya[NY], fa[NX];
      for (int a = 0; a < NY; ++a) ya[a] = Dl::variable(y[a], 1 + a);
      dyn_(ta, ya, ya + NX, ya + NX + NU, fa);
      for (int i = 0; i < NX; ++i) {
        f_[NX * j + i] = fa[i].a;
        for (int a = 0; a < NA; ++a) jf_[(NX * j + i) * NA + a] = fa[i].v(a);
      }
      if (!rate_covers(&jf_[NX * j * NA])) return false;
    }
    return true;
  }
  /// The Hessian block of w · F_j over (t0, D, y_j), in hessian_structure order.
  bool point_hessian(const double* z, int j, const double* w, double D, double*& v) const {
    using Tp = Taped<NA>;
    double ty[NA], grad[NA], hess[NA * (NA + 1) / 2];
    gather(z, j, ty[0], ty + 1);
    // phi = w · f over (t, y); psi = D phi(t0 + tau D, y) over (t0, D, y).
    weighted_hessian<NA, NX>(
        ty, w,
        [this](const Tp* in, Tp* out) { dyn_(in[0], in + 1, in + 1 + NX, in + 1 + NX + NU, out); },
        grad, hess);
    if (!rate_hessian_covers(hess)) return false;
    const double tau = L_.tau(j);
    const auto H = [&](int a, int b) { return hess[a * (a + 1) / 2 + b]; };  // a >= b
    double loc[NL * (NL + 1) / 2], *l = loc;                 // packed over (t0, D, y)
    *l++ = D * H(0, 0);                                      // (t0, t0)
    *l++ = grad[0] + tau * D * H(0, 0);                      // (D, t0)
    *l++ = 2.0 * tau * grad[0] + tau * tau * D * H(0, 0);    // (D, D)
    for (int a = 0; a < NY; ++a) {
      *l++ = D * H(1 + a, 0);                                // (y_a, t0)
      *l++ = grad[1 + a] + tau * D * H(1 + a, 0);            // (y_a, D)
      for (int b = 0; b <= a; ++b) *l++ = D * H(1 + a, 1 + b);
    }
    for (int k : local_.packed()) *v++ = loc[k];
    return true;
  }
  /// Global variables of point j, in local Hessian order (t0, D, x, u, p).
  std::array<int, NL> local_inputs(int j) const {
    std::array<int, NL> in{};
    in[0] = L_.start_time;
    in[1] = L_.duration;
    for (int a = 0; a < NX + NU; ++a) in[2 + a] = L_.state(j).offset + a;
    for (int a = 0; a < NP; ++a) in[2 + NX + NU + a] = L_.params[a];
    return in;
  }
  void point_block(int row0, int j, std::vector<Entry>& e) const {
    const auto in = local_inputs(j);
    for (int i = 0; i < NX; ++i)
      for (int a : local_.cols(i)) e.emplace_back(row0 + i, in[a]);
  }
  /// c × ∂F_j/∂(t0, D, y) for each state row, in point_block order.
  void point_values(int j, double c, double D, double*& v) const {
    const double tau = L_.tau(j);
    for (int i = 0; i < NX; ++i) {
      const double* d = &jf_[(NX * j + i) * NA];
      for (int a : local_.cols(i)) {
        if (a == 0) *v++ = c * D * d[0];
        else if (a == 1) *v++ = c * (f_[NX * j + i] + tau * D * d[0]);
        else *v++ = c * D * d[a - 1];
      }
    }
  }
  /// False when ∂f/∂(t, y) (NX × NA) or the packed Hessian of w·f has a non-zero
  /// outside the structure: the iterate took a branch the structure point did not.
  bool rate_covers(const double* jac) const {
    for (int i = 0; i < NX; ++i)
      for (int a = 0; a < NA; ++a)
        if (jac[i * NA + a] != 0.0 && !rate_.jacobian[i].test(static_cast<std::size_t>(a))) return false;
    return true;
  }
  bool rate_hessian_covers(const double* hess) const {
    int k = 0;
    for (int a = 0; a < NA; ++a)
      for (int b = 0; b <= a; ++b, ++k)
        if (hess[k] != 0.0 && !rate_.hessian[a].test(static_cast<std::size_t>(b))) return false;
    return true;
  }
  void gather(const double* z, int j, double& t, double* y) const {
    t = z[L_.start_time] + L_.tau(j) * z[L_.duration];
    const double* p = z + L_.state(j).offset;
    for (int a = 0; a < NX + NU; ++a) y[a] = p[a];
    for (int a = 0; a < NP; ++a) y[NX + NU + a] = z[L_.params[a]];
  }

  Dyn dyn_;
  PhaseLayout L_;
  std::vector<double> xs_;
  mutable std::vector<double> f_;   // f at each point (work buffer, sized once)
  mutable std::vector<double> jf_;  // ∂f/∂(t, y) at each point
  LocalSparsity<NA, NX> rate_ = LocalSparsity<NA, NX>::dense();  // of f over (t, y)
  BlockSparsity<NL, NX> local_;                                   // of F over (t0, D, y)
};

/// Hermite–Simpson defects of one phase (2 nx rows per segment).
template <class Dyn>
class HermiteSimpsonDefects final : public PointCollocation<Dyn> {
  using B = PointCollocation<Dyn>;
  using B::L_, B::xs_, B::f_;
  static constexpr int NX = B::NX, NY = B::NY;

 public:
  using B::B;

  int size() const override { return 2 * NX * L_.segments; }
  void scales(double* s) const override {
    for (int k = 0; k < L_.segments; ++k)
      for (int i = 0; i < NX; ++i) s[2 * NX * k + i] = s[2 * NX * k + NX + i] = xs_[i];
  }

  void jacobian_structure(std::vector<Entry>& e) const override {
    for (int k = 0; k < L_.segments; ++k) {
      const int rh = 2 * NX * k, rs = rh + NX;
      const int j0 = 2 * k, jm = j0 + 1, j1 = j0 + 2;
      for (int i = 0; i < NX; ++i) {
        e.emplace_back(rh + i, L_.state(jm)[i]);
        e.emplace_back(rh + i, L_.state(j0)[i]);
        e.emplace_back(rh + i, L_.state(j1)[i]);
        e.emplace_back(rs + i, L_.state(j1)[i]);
        e.emplace_back(rs + i, L_.state(j0)[i]);
      }
      for (int j : {j0, j1}) this->point_block(rh, j, e);
      for (int j : {j0, jm, j1}) this->point_block(rs, j, e);
    }
  }

  /// The Hermite rows define the midpoint states: x_m = (x_2k + x_2k+2)/2 + h_k (F_2k − F_2k+2)/8.
  void definitions(std::vector<Entry>& e) const override {
    for (int k = 0; k < L_.segments; ++k)
      for (int i = 0; i < NX; ++i) e.emplace_back(2 * NX * k + i, L_.state(2 * k + 1)[i]);
  }
  /// The midpoint states from the nodes alone (f is evaluated at the nodes only).
  bool define(const double* z, double* h) const override {
    const double D = z[L_.duration];
    this->rates(z, 2);
    for (int k = 0; k < L_.segments; ++k) {
      const double n = L_.inverse_length(k);
      const double* x0 = z + L_.state(2 * k).offset;
      const double* x1 = z + L_.state(2 * k + 2).offset;
      const double* f0 = &f_[NX * 2 * k];
      const double* f1 = &f_[NX * (2 * k + 2)];
      for (int i = 0; i < NX; ++i) h[NX * k + i] = 0.5 * (x0[i] + x1[i]) + D * (f0[i] - f1[i]) / (8.0 * n);
    }
    return detail::all_finite(h, NX * L_.segments);
  }

  bool evaluate(const double* z, double* g) const override {
    const double D = z[L_.duration];
    this->rates(z, 1);
    for (int k = 0; k < L_.segments; ++k) {
      const double n = L_.inverse_length(k);
      const int j0 = 2 * k, jm = j0 + 1, j1 = j0 + 2;
      const double* x0 = z + L_.state(j0).offset;
      const double* xm = z + L_.state(jm).offset;
      const double* x1 = z + L_.state(j1).offset;
      const double* f0 = &f_[NX * j0];
      const double* fm = &f_[NX * jm];
      const double* f1 = &f_[NX * j1];
      for (int i = 0; i < NX; ++i) {
        g[2 * NX * k + i] = xm[i] - 0.5 * (x0[i] + x1[i]) - D * (f0[i] - f1[i]) / (8.0 * n);
        g[2 * NX * k + NX + i] = x1[i] - x0[i] - D * (f0[i] + 4.0 * fm[i] + f1[i]) / (6.0 * n);
      }
    }
    return detail::all_finite(g, size());
  }

  bool jacobian(const double* z, double* values) const override {
    if (!this->rate_jacobians(z)) return false;
    const double D = z[L_.duration];
    double* v = values;
    for (int k = 0; k < L_.segments; ++k) {
      const double n = L_.inverse_length(k);
      const int j0 = 2 * k, jm = j0 + 1, j1 = j0 + 2;
      for (int i = 0; i < NX; ++i) {
        *v++ = 1.0;
        *v++ = -0.5;
        *v++ = -0.5;
        *v++ = 1.0;
        *v++ = -1.0;
      }
      this->point_values(j0, -1.0 / (8.0 * n), D, v);
      this->point_values(j1, 1.0 / (8.0 * n), D, v);
      this->point_values(j0, -1.0 / (6.0 * n), D, v);
      this->point_values(jm, -4.0 / (6.0 * n), D, v);
      this->point_values(j1, -1.0 / (6.0 * n), D, v);
    }
    return detail::all_finite(values, static_cast<int>(v - values));
  }

  bool hessian(const double* z, const double* lambda, double* values) const override {
    const double D = z[L_.duration];
    double* v = values;
    for (int j = 0; j < L_.points(); ++j) {
      // w_j: the multiplier-weighted coefficients of F_j in every defect row.
      double w[NX] = {};
      const auto add = [&](int row, double c) {
        for (int i = 0; i < NX; ++i) w[i] += c * lambda[row + i];
      };
      if (PhaseLayout::is_node(j)) {
        const int k = j / 2;
        if (k < L_.segments) {  // left node of segment k
          const double n = L_.inverse_length(k);
          add(2 * NX * k, -1.0 / (8.0 * n));
          add(2 * NX * k + NX, -1.0 / (6.0 * n));
        }
        if (k > 0) {  // right node of segment k-1
          const double n = L_.inverse_length(k - 1);
          add(2 * NX * (k - 1), 1.0 / (8.0 * n));
          add(2 * NX * (k - 1) + NX, -1.0 / (6.0 * n));
        }
      } else {
        add(2 * NX * (j / 2) + NX, -4.0 / (6.0 * L_.inverse_length(j / 2)));
      }
      if (!this->point_hessian(z, j, w, D, v)) return false;
    }
    return detail::all_finite(values, static_cast<int>(v - values));
  }
};

/// Legendre–Gauss–Radau defects of one phase (K nx rows per segment, RadauRule): at
/// collocation point i of segment k (point j = kK + i, r_i of the rule),
///   Σ_l D_il x_kK+l − (h_k / 2) F_j = 0,   l = 0..K (x_kK+K the next segment's first
/// point, the phase's last point after the last segment).
template <class Dyn>
class RadauDefects final : public PointCollocation<Dyn> {
  using B = PointCollocation<Dyn>;
  using B::L_, B::xs_, B::f_;
  static constexpr int NX = B::NX;

 public:
  using B::B;

  int size() const override { return NX * (L_.points() - 1); }
  void scales(double* s) const override {
    for (int j = 0; j + 1 < L_.points(); ++j)
      for (int i = 0; i < NX; ++i) s[NX * j + i] = xs_[i];
  }

  void jacobian_structure(std::vector<Entry>& e) const override {
    const int K = L_.radau->points;
    for (int j = 0; j + 1 < L_.points(); ++j) {
      const int first = j - j % K;
      for (int i = 0; i < NX; ++i)
        for (int l = 0; l <= K; ++l) e.emplace_back(NX * j + i, L_.state(first + l)[i]);
      this->point_block(NX * j, j, e);
    }
  }

  bool evaluate(const double* z, double* g) const override {
    const int K = L_.radau->points;
    const double D = z[L_.duration];
    this->rates(z, 1);
    for (int j = 0; j + 1 < L_.points(); ++j) {
      const int first = j - j % K, i = j % K;
      const double c = D / (2.0 * L_.inverse_length(j / K));
      for (int a = 0; a < NX; ++a) {
        double d = 0.0;
        for (int l = 0; l <= K; ++l) d += L_.radau->d(i, l) * z[L_.state(first + l)[a]];
        g[NX * j + a] = d - c * f_[NX * j + a];
      }
    }
    return detail::all_finite(g, size());
  }

  bool jacobian(const double* z, double* values) const override {
    if (!this->rate_jacobians(z)) return false;
    const int K = L_.radau->points;
    const double D = z[L_.duration];
    double* v = values;
    for (int j = 0; j + 1 < L_.points(); ++j) {
      const int i = j % K;
      for (int a = 0; a < NX; ++a)
        for (int l = 0; l <= K; ++l) *v++ = L_.radau->d(i, l);
      this->point_values(j, -1.0 / (2.0 * L_.inverse_length(j / K)), D, v);
    }
    return detail::all_finite(values, static_cast<int>(v - values));
  }

  bool hessian(const double* z, const double* lambda, double* values) const override {
    const int K = L_.radau->points;
    const double D = z[L_.duration];
    double* v = values;
    for (int j = 0; j + 1 < L_.points(); ++j) {
      const double c = -1.0 / (2.0 * L_.inverse_length(j / K));
      double w[NX];
      for (int a = 0; a < NX; ++a) w[a] = c * lambda[NX * j + a];
      if (!this->point_hessian(z, j, w, D, v)) return false;
    }
    return detail::all_finite(values, static_cast<int>(v - values));
  }
};

/// The control at a Radau phase's last point (which no defect collocates) held to
/// the control polynomial of the last segment there: u_NK − Σ_i ℓ̂_i(1) u_(N−1)K+i = 0.
std::unique_ptr<ConstraintSet> radau_end_control(const PhaseLayout& L, std::vector<double> control_scale);

/// Adapts a point functor g(t, x, u, p) -> K outputs to a site function over
/// (t0, D, x, u, p).
template <int NX, int NU, int NP, int K, class F>
struct PathFunction {
  F f;
  template <class T>
  void operator()(const T* in, const Site<2 + NX + NU + NP>& s, T* out) const {
    const T t = in[0] + s.tau * in[1];
    f(t, in + 2, in + 2 + NX, in + 2 + NX + NU, out);
  }
};

/// Adapts L(t, x, u, p) to one term of the Simpson quadrature D Σ w_j L_j.
template <int NX, int NU, int NP, class F>
struct LagrangeTerm {
  F f;
  template <class T>
  T operator()(const T* in, const Site<2 + NX + NU + NP>& s) const {
    const T t = in[0] + s.tau * in[1];
    return s.weight * in[1] * f(t, in + 2, in + 2 + NX, in + 2 + NX + NU);
  }
};

/// Adapts a functor of a plain input vector (no site data).
template <int NIN, int NOUT, class F>
struct PlainFunction {
  F f;
  template <class T>
  void operator()(const T* in, const Site<NIN>&, T* out) const { f(in, out); }
};
template <int NIN, class F>
struct PlainCost {
  F f;
  template <class T>
  T operator()(const T* in, const Site<NIN>&) const { return f(in); }
};

/// Linkage x_b(0) = x_a(end) + jump, t0_b = t0_a + D_a.
template <int NX>
struct LinkFunction {
  std::array<double, NX> jump;
  std::array<double, NX> per_second{};  ///< jump change per second of D_a above nominal
  double nominal = 0.0;
  template <class T>
  void operator()(const T* in, const Site<2 * NX + 3>&, T* out) const {
    for (int i = 0; i < NX; ++i)
      out[i] = in[NX + i] - in[i] - jump[i] - per_second[i] * (in[2 * NX + 1] - nominal);
    out[NX] = in[2 * NX + 2] - in[2 * NX] - in[2 * NX + 1];
  }
};

}  // namespace detail

/// Which points of a phase a path constraint applies to.
enum class PathPoints { kNodesAndMidpoints, kNodes };

class Problem {
 public:
  Problem() = default;
  Problem(Problem&&) = default;
  Problem& operator=(Problem&&) = default;

  /// A block of free decision variables (static parameters, e.g. payload mass).
  VarBlock add_variables(const std::string& name, std::vector<double> lower,
                         std::vector<double> upper, std::vector<double> scale,
                         std::vector<double> guess);

  /// A phase with dynamics `dyn`; `params` is the variable block its dynamics reads
  /// (size Dyn::kParams).
  template <class Dyn>
  PhaseHandle<Dyn::kStates, Dyn::kControls, Dyn::kParams> add_phase(const PhaseSpec& spec,
                                                                   Dyn dyn,
                                                                   VarBlock params = {}) {
    constexpr int NX = Dyn::kStates, NU = Dyn::kControls, NP = Dyn::kParams;
    static_assert(NX > 0 && NU >= 0 && NP >= 0, "bad dynamics dimensions");
    spec.validate(NX, NU);
    if (NP > 0 && params.size != NP)
      throw InputError("", "phase " + spec.name + ".params",
                       "the dynamics reads " + std::to_string(NP) + " parameters");
    PhaseLayout L = reserve_phase(spec, NX, NU, NP, params);
    L.dynamics = std::make_shared<detail::DynamicsRate<Dyn>>(dyn);
    phases_.push_back(L);
    if (L.radau) {
      add_constraint(std::make_unique<detail::RadauDefects<Dyn>>(std::move(dyn), L, spec.state_scale));
      if (NU > 0) add_constraint(detail::radau_end_control(L, spec.control_scale));
    } else {
      add_constraint(std::make_unique<detail::HermiteSimpsonDefects<Dyn>>(std::move(dyn), L,
                                                                          spec.state_scale));
    }
    return {static_cast<int>(phases_.size()) - 1};
  }

  /// Adds any constraint set or cost term (the general extension point).
  void add_constraint(std::unique_ptr<ConstraintSet> c) { constraints_.push_back(std::move(c)); }
  void add_cost(std::unique_ptr<CostTerm> c) { costs_.push_back(std::move(c)); }

  /// K constraints g(t, x, u, p) at every point (or every node) of a phase; of a
  /// Radau phase, at every collocation point (or every segment's first).
  /// F: `template<class T> void operator()(const T& t, const T* x, const T* u,
  /// const T* p, T* g) const`.
  template <int NX, int NU, int NP, int K, class F>
  void add_path_constraint(PhaseHandle<NX, NU, NP> h, const std::string& name, F f,
                           std::array<double, K> lower, std::array<double, K> upper,
                           std::array<double, K> scale,
                           PathPoints where = PathPoints::kNodesAndMidpoints) {
    const PhaseLayout& L = phase(h);
    std::vector<Site<2 + NX + NU + NP>> sites;
    for (int j = 0; j < L.points(); ++j) {
      if (!L.collocated(j) || (where == PathPoints::kNodes && !L.at_node(j))) continue;
      sites.push_back(point_site<NX, NU, NP>(L, j, 1.0));
    }
    using PF = detail::PathFunction<NX, NU, NP, K, F>;
    add_constraint(std::make_unique<SiteConstraint<2 + NX + NU + NP, K, PF>>(
        name, PF{std::move(f)}, std::move(sites), lower, upper, scale));
  }

  /// Cost ∫ L(t, x, u, p) dt over a phase, by the Simpson rule of each segment (the
  /// Radau quadrature of a Radau phase).
  /// F: `template<class T> T operator()(const T& t, const T* x, const T* u, const T* p) const`.
  template <int NX, int NU, int NP, class F>
  void add_lagrange_cost(PhaseHandle<NX, NU, NP> h, const std::string& name, F f) {
    const PhaseLayout& L = phase(h);
    std::vector<Site<2 + NX + NU + NP>> sites;
    for (int j = 0; j < L.points(); ++j) {
      double w;
      if (L.radau) {
        if (!L.collocated(j)) continue;
        const int K = L.radau->points;
        w = 0.5 * L.radau->weight[static_cast<std::size_t>(j % K)] / L.inverse_length(j / K);
      } else if (L.mesh.empty()) {
        const double n = L.segments;
        w = PhaseLayout::is_node(j) ? 2.0 / (6.0 * n) : 4.0 / (6.0 * n);
        if (j == 0 || j == L.points() - 1) w = 1.0 / (6.0 * n);
      } else if (!PhaseLayout::is_node(j)) {
        w = 4.0 / (6.0 * L.inverse_length(j / 2));
      } else {  // h_k-1 / 6 + h_k / 6 of the segments meeting at node k
        const int k = j / 2;
        w = (k > 0 ? 1.0 / (6.0 * L.inverse_length(k - 1)) : 0.0) +
            (k < L.segments ? 1.0 / (6.0 * L.inverse_length(k)) : 0.0);
      }
      sites.push_back(point_site<NX, NU, NP>(L, j, w));
    }
    using LT = detail::LagrangeTerm<NX, NU, NP, F>;
    add_cost(std::make_unique<SiteCost<2 + NX + NU + NP, LT>>(name, LT{std::move(f)},
                                                             std::move(sites)));
  }

  /// NOUT constraints on NIN chosen variables (boundary conditions, events).
  /// F: `template<class T> void operator()(const T* in, T* out) const`.
  template <int NIN, int NOUT, class F>
  void add_function_constraint(const std::string& name, const std::array<int, NIN>& inputs, F f,
                               std::array<double, NOUT> lower, std::array<double, NOUT> upper,
                               std::array<double, NOUT> scale) {
    Site<NIN> s;
    s.input = inputs;
    using PF = detail::PlainFunction<NIN, NOUT, F>;
    add_constraint(std::make_unique<SiteConstraint<NIN, NOUT, PF>>(
        name, PF{std::move(f)}, std::vector<Site<NIN>>{s}, lower, upper, scale));
  }

  /// A cost on NIN chosen variables (Mayer terms, parameter costs).
  /// F: `template<class T> T operator()(const T* in) const`.
  template <int NIN, class F>
  void add_function_cost(const std::string& name, const std::array<int, NIN>& inputs, F f) {
    Site<NIN> s;
    s.input = inputs;
    using PC = detail::PlainCost<NIN, F>;
    add_cost(std::make_unique<SiteCost<NIN, PC>>(name, PC{std::move(f)},
                                                 std::vector<Site<NIN>>{s}));
  }

  /// Continuity of state and time from the end of `a` to the start of `b`, with a
  /// jump added to the state (e.g. −structure mass at a staging). With
  /// `jump_per_second`, the jump changes by that much per second by which a's
  /// duration exceeds `nominal_duration_s` (the propellant a stage that cuts off
  /// early leaves unburnt: +ṁ per second).
  template <int NX, int NUa, int NPa, int NUb, int NPb>
  void link_phases(PhaseHandle<NX, NUa, NPa> a, PhaseHandle<NX, NUb, NPb> b,
                   const std::vector<double>& state_jump,
                   const std::vector<double>& jump_per_second = {}, double nominal_duration_s = 0.0) {
    if (static_cast<int>(state_jump.size()) != NX)
      throw InputError("", "link_phases", "the state jump needs one value per state");
    if (!jump_per_second.empty() && static_cast<int>(jump_per_second.size()) != NX)
      throw InputError("", "link_phases", "the jump rate needs one value per state");
    detail::LinkFunction<NX> link{};
    std::copy(state_jump.begin(), state_jump.end(), link.jump.begin());
    std::copy(jump_per_second.begin(), jump_per_second.end(), link.per_second.begin());
    link.nominal = nominal_duration_s;
    const PhaseLayout& La = phase(a);
    const PhaseLayout& Lb = phase(b);
    Site<2 * NX + 3> s;
    for (int i = 0; i < NX; ++i) {
      s.input[i] = La.final_state()[i];
      s.input[NX + i] = Lb.initial_state()[i];
    }
    s.input[2 * NX] = La.start_time;
    s.input[2 * NX + 1] = La.duration;
    s.input[2 * NX + 2] = Lb.start_time;
    std::array<double, NX + 1> zero{}, scale{};
    for (int i = 0; i < NX; ++i) scale[i] = scale_[La.final_state()[i]];
    scale[NX] = scale_[La.duration];
    using LF = detail::LinkFunction<NX>;
    add_constraint(std::make_unique<SiteConstraint<2 * NX + 3, NX + 1, LF>>(
        "linkage " + La.name + " -> " + Lb.name, link, std::vector<Site<2 * NX + 3>>{s},
        zero, zero, scale));
  }

  /// Fixes variables by bounds (lower = upper = value) and sets the guess there.
  void fix(const VarBlock& b, const std::vector<double>& values);
  /// Changes bounds of a variable block.
  void set_bounds(const VarBlock& b, const std::vector<double>& lower,
                  const std::vector<double>& upper);
  /// Sets the guess of a variable block.
  void set_guess(const VarBlock& b, const std::vector<double>& values);
  /// Sets t0, D and every point of a phase by linear interpolation of `g` (times
  /// outside the samples take the end values). t0 and D follow the sample span,
  /// clamped to their bounds.
  void set_phase_guess(int phase_index, const PhaseGuess& g);
  template <int NX, int NU, int NP>
  void set_phase_guess(PhaseHandle<NX, NU, NP> h, const PhaseGuess& g) {
    set_phase_guess(h.index, g);
  }

  /// Objective unit: the solver minimises (Σ costs) / objective_scale.
  void set_objective_scale(double s);
  double objective_scale() const { return objective_scale_; }

  template <int NX, int NU, int NP>
  const PhaseLayout& phase(PhaseHandle<NX, NU, NP> h) const {
    ASCENDO_CHECK(h.index >= 0 && h.index < static_cast<int>(phases_.size()), "bad phase handle");
    return phases_[h.index];
  }
  const std::vector<PhaseLayout>& phases() const { return phases_; }
  int num_variables() const { return static_cast<int>(lower_.size()); }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  const std::vector<double>& scale() const { return scale_; }
  const std::vector<double>& guess() const { return guess_; }
  const std::vector<std::string>& block_names() const { return block_names_; }
  const std::vector<std::unique_ptr<ConstraintSet>>& constraints() const { return constraints_; }
  const std::vector<std::unique_ptr<CostTerm>>& costs() const { return costs_; }

  /// Site over (t0, D, x_j, u_j, p) of point j of a phase, for custom pieces.
  template <int NX, int NU, int NP>
  static Site<2 + NX + NU + NP> point_site(const PhaseLayout& L, int j, double weight) {
    Site<2 + NX + NU + NP> s;
    s.input[0] = L.start_time;
    s.input[1] = L.duration;
    for (int a = 0; a < NX + NU; ++a) s.input[2 + a] = L.state(j).offset + a;
    for (int a = 0; a < NP; ++a) s.input[2 + NX + NU + a] = L.params[a];
    s.tau = L.tau(j);
    s.weight = weight;
    return s;
  }

 private:
  PhaseLayout reserve_phase(const PhaseSpec& spec, int nx, int nu, int np, VarBlock params);
  VarBlock append(int n);

  std::vector<double> lower_, upper_, scale_, guess_;
  std::vector<std::string> block_names_;  // one per variable: "<block>[k]"
  std::vector<PhaseLayout> phases_;
  std::vector<std::unique_ptr<ConstraintSet>> constraints_;
  std::vector<std::unique_ptr<CostTerm>> costs_;
  double objective_scale_ = 1.0;
};

/// The concatenation of variable blocks as one input list of a function piece;
/// their total size must be N.
template <int N>
std::array<int, N> gather_inputs(std::initializer_list<VarBlock> blocks) {
  std::array<int, N> in{};
  int k = 0;
  for (const VarBlock& b : blocks)
    for (int i = 0; i < b.size; ++i) {
      ASCENDO_CHECK(k < N, "gather_inputs: more variables than N");
      in[k++] = b[i];
    }
  ASCENDO_CHECK(k == N, "gather_inputs: fewer variables than N");
  return in;
}
/// A single variable as a block.
inline VarBlock scalar_block(int index) { return {index, 1}; }

}  // namespace ascendo::opt
