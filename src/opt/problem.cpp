// Non-template parts of ascendo::opt::Problem: variable bookkeeping and guesses.
#include "ascendo/opt/problem.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ascendo::opt {

namespace {
std::string key(const std::string& phase, const std::string& field) {
  return "phase " + phase + "." + field;
}
void require_size(const std::string& phase, const char* field, const std::vector<double>& v,
                  int n) {
  if (static_cast<int>(v.size()) != n)
    throw InputError("", key(phase, field),
                     "expected " + std::to_string(n) + " values, got " + std::to_string(v.size()));
}
}  // namespace

const char* to_string(Collocation c) {
  return c == Collocation::kRadau ? "radau" : "hermite-simpson";
}

void PhaseSpec::validate(int nx, int nu) const {
  if (segments < 1) throw InputError("", key(name, "segments"), "must be at least 1");
  if (collocation == Collocation::kRadau && (radau_points < 1 || radau_points > kMaxRadauPoints))
    throw InputError("", key(name, "radau_points"),
                     "must be 1 to " + std::to_string(kMaxRadauPoints) + ", got " + std::to_string(radau_points));
  if (!mesh.empty()) {
    if (static_cast<int>(mesh.size()) != segments + 1)
      throw InputError("", key(name, "mesh"), "expected " + std::to_string(segments + 1) +
                                                  " node fractions (segments + 1), got " + std::to_string(mesh.size()));
    if (mesh.front() != 0.0 || mesh.back() != 1.0)
      throw InputError("", key(name, "mesh"), "the node fractions must start at 0 and end at 1");
    for (std::size_t k = 1; k < mesh.size(); ++k)
      if (!(mesh[k] > mesh[k - 1]) || !std::isfinite(mesh[k]))
        throw InputError("", key(name, "mesh[" + std::to_string(k) + "]"),
                         "the node fractions must increase strictly");
  }
  if (!(start_time_lower_s <= start_time_upper_s) || !std::isfinite(start_time_lower_s) ||
      !std::isfinite(start_time_upper_s))
    throw InputError("", key(name, "start_time"), "bounds must be finite and ordered");
  if (!(duration_lower_s > 0.0) || !(duration_lower_s <= duration_upper_s) ||
      !std::isfinite(duration_upper_s))
    throw InputError("", key(name, "duration"), "bounds must be positive, finite and ordered");
  if (!(time_scale_s > 0.0)) throw InputError("", key(name, "time_scale_s"), "must be positive");
  require_size(name, "state_lower", state_lower, nx);
  require_size(name, "state_upper", state_upper, nx);
  require_size(name, "state_scale", state_scale, nx);
  require_size(name, "control_lower", control_lower, nu);
  require_size(name, "control_upper", control_upper, nu);
  require_size(name, "control_scale", control_scale, nu);
  for (int i = 0; i < nx; ++i) {
    if (!(state_lower[i] <= state_upper[i]))
      throw InputError("", key(name, "state_lower[" + std::to_string(i) + "]"), "above upper bound");
    if (!(state_scale[i] > 0.0) || !std::isfinite(state_scale[i]))
      throw InputError("", key(name, "state_scale[" + std::to_string(i) + "]"), "must be positive");
  }
  for (int i = 0; i < nu; ++i) {
    if (!(control_lower[i] <= control_upper[i]))
      throw InputError("", key(name, "control_lower[" + std::to_string(i) + "]"),
                       "above upper bound");
    if (!(control_scale[i] > 0.0) || !std::isfinite(control_scale[i]))
      throw InputError("", key(name, "control_scale[" + std::to_string(i) + "]"),
                       "must be positive");
  }
}

VarBlock Problem::append(int n) {
  const VarBlock b{num_variables(), n};
  lower_.resize(lower_.size() + n, -kInf);
  upper_.resize(upper_.size() + n, kInf);
  scale_.resize(scale_.size() + n, 1.0);
  guess_.resize(guess_.size() + n, 0.0);
  block_names_.resize(block_names_.size() + n);
  return b;
}

VarBlock Problem::add_variables(const std::string& name, std::vector<double> lower,
                                std::vector<double> upper, std::vector<double> scale,
                                std::vector<double> guess) {
  const int n = static_cast<int>(lower.size());
  if (n < 1) throw InputError("", name, "a variable block needs at least one variable");
  if (static_cast<int>(upper.size()) != n || static_cast<int>(scale.size()) != n ||
      static_cast<int>(guess.size()) != n)
    throw InputError("", name, "lower, upper, scale and guess must have the same size");
  const VarBlock b = append(n);
  for (int k = 0; k < n; ++k) {
    if (!(lower[k] <= upper[k])) throw InputError("", name, "lower bound above upper bound");
    if (!(scale[k] > 0.0)) throw InputError("", name, "scale must be positive");
    lower_[b[k]] = lower[k];
    upper_[b[k]] = upper[k];
    scale_[b[k]] = scale[k];
    guess_[b[k]] = std::clamp(guess[k], lower[k], upper[k]);
    block_names_[b[k]] = name + "[" + std::to_string(k) + "]";
  }
  return b;
}

PhaseLayout Problem::reserve_phase(const PhaseSpec& spec, int nx, int nu, int np,
                                   VarBlock params) {
  PhaseLayout L;
  L.name = spec.name;
  L.nx = nx;
  L.nu = nu;
  L.np = np;
  L.segments = spec.segments;
  L.mesh = spec.mesh;
  if (spec.collocation == Collocation::kRadau) L.radau = radau_rule(spec.radau_points);
  L.params = params;
  const VarBlock t = append(2);
  L.start_time = t[0];
  L.duration = t[1];
  lower_[t[0]] = spec.start_time_lower_s;
  upper_[t[0]] = spec.start_time_upper_s;
  lower_[t[1]] = spec.duration_lower_s;
  upper_[t[1]] = spec.duration_upper_s;
  scale_[t[0]] = scale_[t[1]] = spec.time_scale_s;
  guess_[t[0]] = spec.start_time_lower_s;
  guess_[t[1]] = spec.duration_lower_s;
  block_names_[t[0]] = spec.name + ".t0";
  block_names_[t[1]] = spec.name + ".duration";
  const VarBlock pts = append(L.points() * L.stride());
  L.first_point = pts.offset;
  for (int j = 0; j < L.points(); ++j) {
    for (int i = 0; i < nx; ++i) {
      const int v = L.state(j)[i];
      lower_[v] = spec.state_lower[i];
      upper_[v] = spec.state_upper[i];
      scale_[v] = spec.state_scale[i];
      guess_[v] = std::isfinite(spec.state_lower[i]) ? spec.state_lower[i]
                  : std::isfinite(spec.state_upper[i]) ? spec.state_upper[i] : 0.0;
      block_names_[v] = spec.name + ".x[" + std::to_string(j) + "][" + std::to_string(i) + "]";
    }
    for (int i = 0; i < nu; ++i) {
      const int v = L.control(j)[i];
      lower_[v] = spec.control_lower[i];
      upper_[v] = spec.control_upper[i];
      scale_[v] = spec.control_scale[i];
      guess_[v] = std::clamp(0.0, spec.control_lower[i], spec.control_upper[i]);
      block_names_[v] = spec.name + ".u[" + std::to_string(j) + "][" + std::to_string(i) + "]";
    }
  }
  return L;
}

void Problem::fix(const VarBlock& b, const std::vector<double>& values) {
  ASCENDO_CHECK(static_cast<int>(values.size()) == b.size, "fix: size mismatch");
  for (int k = 0; k < b.size; ++k) lower_[b[k]] = upper_[b[k]] = guess_[b[k]] = values[k];
}

void Problem::set_bounds(const VarBlock& b, const std::vector<double>& lower,
                         const std::vector<double>& upper) {
  ASCENDO_CHECK(static_cast<int>(lower.size()) == b.size && static_cast<int>(upper.size()) == b.size,
                "set_bounds: size mismatch");
  for (int k = 0; k < b.size; ++k) {
    if (!(lower[k] <= upper[k])) throw InputError("", block_names_[b[k]], "lower bound above upper");
    lower_[b[k]] = lower[k];
    upper_[b[k]] = upper[k];
  }
}

void Problem::set_guess(const VarBlock& b, const std::vector<double>& values) {
  ASCENDO_CHECK(static_cast<int>(values.size()) == b.size, "set_guess: size mismatch");
  for (int k = 0; k < b.size; ++k) guess_[b[k]] = values[k];
}

void Problem::set_objective_scale(double s) {
  if (!(s > 0.0) || !std::isfinite(s)) throw InputError("", "objective_scale", "must be positive");
  objective_scale_ = s;
}

void Problem::set_phase_guess(int phase_index, const PhaseGuess& g) {
  ASCENDO_CHECK(phase_index >= 0 && phase_index < static_cast<int>(phases_.size()),
                "bad phase index");
  const PhaseLayout& L = phases_[phase_index];
  const std::string where = "guess of phase " + L.name;
  const std::size_t n = g.time_s.size();
  if (n < 1 || g.state.size() != n || g.control.size() != n)
    throw InputError("", where, "time, state and control need the same, non-zero length");
  for (std::size_t k = 0; k < n; ++k) {
    if (g.state[k].size() != L.nx || g.control[k].size() != L.nu)
      throw InputError("", where, "sample " + std::to_string(k) + " has the wrong dimension");
    if (k > 0 && !(g.time_s[k] >= g.time_s[k - 1]))
      throw InputError("", where, "times must not decrease");
  }
  const double t0 = std::clamp(g.time_s.front(), lower_[L.start_time], upper_[L.start_time]);
  const double D = std::clamp(g.time_s.back() - g.time_s.front(), lower_[L.duration],
                              upper_[L.duration]);
  guess_[L.start_time] = t0;
  guess_[L.duration] = D;
  std::size_t k = 0;
  for (int j = 0; j < L.points(); ++j) {
    const double t = t0 + L.tau(j) * D;
    while (k + 1 < n && g.time_s[k + 1] < t) ++k;
    Eigen::VectorXd x, u;
    if (n == 1 || t <= g.time_s.front()) {
      x = g.state.front();
      u = g.control.front();
    } else if (k + 1 >= n) {
      x = g.state.back();
      u = g.control.back();
    } else {
      const double span = g.time_s[k + 1] - g.time_s[k];
      const double a = span > 0.0 ? std::clamp((t - g.time_s[k]) / span, 0.0, 1.0) : 0.0;
      x = (1.0 - a) * g.state[k] + a * g.state[k + 1];
      u = (1.0 - a) * g.control[k] + a * g.control[k + 1];
    }
    for (int i = 0; i < L.nx; ++i) guess_[L.state(j)[i]] = x(i);
    for (int i = 0; i < L.nu; ++i) guess_[L.control(j)[i]] = u(i);
  }
}

namespace detail {
namespace {
// u_end − Σ_i e_i u_i = 0 per control component (linear, constant Jacobian).
class RadauEndControl final : public ConstraintSet {
 public:
  RadauEndControl(const PhaseLayout& L, std::vector<double> scale)
      : name_("end control (" + L.name + ")"), scale_(std::move(scale)), coef_(L.radau->end_control) {
    const int last = L.points() - 1, first = last - L.radau->points;
    end_ = L.control(last).offset;
    for (int i = 0; i < L.radau->points; ++i) from_.push_back(L.control(first + i).offset);
  }
  std::string name() const override { return name_; }
  int size() const override { return static_cast<int>(scale_.size()); }
  void bounds(double* lo, double* hi) const override {
    std::fill(lo, lo + size(), 0.0);
    std::fill(hi, hi + size(), 0.0);
  }
  void scales(double* s) const override { std::copy(scale_.begin(), scale_.end(), s); }
  void jacobian_structure(std::vector<Entry>& e) const override {
    for (int c = 0; c < size(); ++c) {
      e.emplace_back(c, end_ + c);
      for (int v : from_) e.emplace_back(c, v + c);
    }
  }
  void hessian_structure(std::vector<Entry>&) const override {}
  bool evaluate(const double* z, double* g) const override {
    for (int c = 0; c < size(); ++c) {
      double u = z[end_ + c];
      for (std::size_t i = 0; i < from_.size(); ++i) u -= coef_[i] * z[from_[i] + c];
      g[c] = u;
    }
    return all_finite(g, size());
  }
  bool jacobian(const double*, double* v) const override {
    for (int c = 0; c < size(); ++c) {
      *v++ = 1.0;
      for (double e : coef_) *v++ = -e;
    }
    return true;
  }
  bool hessian(const double*, const double*, double*) const override { return true; }

 private:
  std::string name_;
  std::vector<double> scale_, coef_;
  int end_ = -1;
  std::vector<int> from_;
};
}  // namespace

std::unique_ptr<ConstraintSet> radau_end_control(const PhaseLayout& L, std::vector<double> control_scale) {
  ASCENDO_CHECK(L.radau && static_cast<int>(control_scale.size()) == L.nu, "radau_end_control: a Radau phase");
  return std::make_unique<RadauEndControl>(L, std::move(control_scale));
}
}  // namespace detail

}  // namespace ascendo::opt
