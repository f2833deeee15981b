// Penalised B-spline least squares with Ceres (see include/ascendo/fit/spline_fit.hpp).
#include "ascendo/fit/spline_fit.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <ceres/ceres.h>

#include "ascendo/core/error.hpp"

namespace ascendo {

LossKind loss_kind_from_name(const std::string& name) {
  if (name == "none") return LossKind::kNone;
  if (name == "huber") return LossKind::kHuber;
  if (name == "cauchy") return LossKind::kCauchy;
  if (name == "soft_l1") return LossKind::kSoftL1;
  throw InputError("", "loss",
                   "unknown robust loss '" + name + "' (none, huber, cauchy, soft_l1)");
}

std::string loss_kind_name(LossKind kind) {
  switch (kind) {
    case LossKind::kNone: return "none";
    case LossKind::kHuber: return "huber";
    case LossKind::kCauchy: return "cauchy";
    case LossKind::kSoftL1: return "soft_l1";
  }
  return "none";
}

void SplineFitOptions::validate(const std::string& context) const {
  const std::size_t nb = breakpoints.size();
  const std::size_t min_breaks = end == SplineEnd::flat ? 4 : 3;
  if (nb < min_breaks) {
    throw InputError(context, "breakpoints",
                     "need at least " + std::to_string(min_breaks) +
                         " breakpoints for this end condition, got " + std::to_string(nb));
  }
  for (std::size_t k = 0; k < nb; ++k) {
    if (!std::isfinite(breakpoints[k]) || (k > 0 && !(breakpoints[k] > breakpoints[k - 1]))) {
      throw InputError(context, "breakpoints[" + std::to_string(k) + "]",
                       "breakpoints must be finite and strictly increasing");
    }
  }
  if (shape == SplineShape::decreasing && end != SplineEnd::natural) {
    throw InputError(context, "shape",
                     "a decreasing spline needs natural ends (flat ends have zero slope)");
  }
  if (!(std::isfinite(smoothing) && smoothing >= 0.0)) {
    throw InputError(context, "smoothing", "must be finite and >= 0");
  }
  if (loss.kind != LossKind::kNone && !(std::isfinite(loss.scale) && loss.scale > 0.0)) {
    throw InputError(context, "loss.scale", "must be positive and finite");
  }
  if (max_iterations < 1) throw InputError(context, "max_iterations", "must be >= 1");
}

namespace {

// Maps the free parameters theta to the n spline coefficients c, with the end
// conditions and the shape constraint built in; gives each c_j and its gradient.
class CoefficientMap {
 public:
  CoefficientMap(const std::vector<double>& breaks, SplineEnd end, SplineShape shape)
      : n_(static_cast<int>(breaks.size()) + 2), end_(end), shape_(shape) {
    const std::size_t m = breaks.size() - 1;
    // Natural-end ratios (derivative-coefficient equalities d_0 = d_1, d_{n-3} = d_{n-2}).
    r_lo_ = (breaks[1] - breaks[0]) / (breaks[2] - breaks[0]);
    r_hi_ = (breaks[m] - breaks[m - 1]) / (breaks[m] - breaks[m - 2]);
    if (shape_ == SplineShape::decreasing) {
      p_ = n_ - 2;  // theta_0 = c_0, theta_i = log(-delta_i), i = 1..n-3
    } else if (end_ == SplineEnd::natural) {
      p_ = n_ - 2;  // theta = c_1..c_{n-2}
    } else {
      p_ = n_ - 4;  // theta = c_2..c_{n-3}
    }
  }

  int num_parameters() const { return p_; }
  int num_coefficients() const { return n_; }

  // c_j(theta); grad (size p) receives dc_j/dtheta when not null.
  double coefficient(int j, const double* th, double* grad) const {
    if (grad) std::fill(grad, grad + p_, 0.0);
    if (shape_ == SplineShape::decreasing) return decreasing_coefficient(j, th, grad);
    if (end_ == SplineEnd::flat) {
      const int k = std::clamp(j, 2, n_ - 3) - 2;
      if (grad) grad[k] = 1.0;
      return th[k];
    }
    // Natural, free: c_0 = c_1 - r_lo (c_2 - c_1); c_{n-1} = c_{n-2} + r_hi (c_{n-2} - c_{n-3}).
    if (j == 0) {
      if (grad) { grad[0] = 1.0 + r_lo_; grad[1] = -r_lo_; }
      return th[0] - r_lo_ * (th[1] - th[0]);
    }
    if (j == n_ - 1) {
      const int a = n_ - 3, b = n_ - 4;  // theta indices of c_{n-2}, c_{n-3}
      if (grad) { grad[a] = 1.0 + r_hi_; grad[b] = -r_hi_; }
      return th[a] + r_hi_ * (th[a] - th[b]);
    }
    if (grad) grad[j - 1] = 1.0;
    return th[j - 1];
  }

  // Lower bound of theta_i (i >= 1) for the decreasing shape: every coefficient step
  // is at least 1e-10 of the data range, so "strictly decreasing" survives rounding.
  static double min_log_step(double range) { return std::log(1e-10 * range); }

  // Initial theta from target coefficient values (a rough interpolant).
  std::vector<double> initial_parameters(const std::vector<double>& c0, double range) const {
    std::vector<double> th(p_);
    if (shape_ == SplineShape::decreasing) {
      th[0] = c0[0];
      for (int i = 1; i <= n_ - 3; ++i) {
        const double d = std::min(c0[i + 1] - c0[i], -1e-6 * range);
        th[i] = std::max(std::log(-d), min_log_step(range));
      }
    } else if (end_ == SplineEnd::natural) {
      for (int k = 0; k < p_; ++k) th[k] = c0[k + 1];
    } else {
      for (int k = 0; k < p_; ++k) th[k] = c0[k + 2];
    }
    return th;
  }

 private:
  double decreasing_coefficient(int j, const double* th, double* grad) const {
    // delta_i = c_{i+1} - c_i: free for i = 1..n-3, tied at the two ends.
    double c = th[0];
    if (grad) grad[0] = 1.0;
    for (int i = 0; i < j; ++i) {
      int k;          // the theta index that delta_i depends on
      double factor;  // delta_i = factor * (-exp(theta_k))
      if (i == 0) { k = 1; factor = r_lo_; }
      else if (i == n_ - 2) { k = n_ - 3; factor = r_hi_; }
      else { k = i; factor = 1.0; }
      const double delta = -factor * std::exp(th[k]);
      c += delta;
      if (grad) grad[k] += delta;
    }
    return c;
  }

  int n_, p_;
  SplineEnd end_;
  SplineShape shape_;
  double r_lo_ = 0.0, r_hi_ = 0.0;
};

// One residual sqrt(weight) * (sum_j w_j c_j(theta) - target): a data sample (basis
// values) or a curvature quadrature point (second-derivative basis, target 0).
class RowResidual final : public ceres::CostFunction {
 public:
  RowResidual(const CoefficientMap& map, CubicBSpline::BasisRow row, double target,
              double sqrt_weight)
      : map_(map), row_(row), target_(target), sqrt_w_(sqrt_weight),
        grad_(static_cast<std::size_t>(map.num_parameters())) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(map.num_parameters());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* th = parameters[0];
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    double* jac = want_j ? jacobians[0] : nullptr;
    const int p = map_.num_parameters();
    if (jac) std::fill(jac, jac + p, 0.0);
    double s = 0.0;
    for (int q = 0; q < 4; ++q) {
      const double wq = row_.w[q];
      if (wq == 0.0) continue;
      const double c = map_.coefficient(row_.first + q, th, jac ? grad_.data() : nullptr);
      s += wq * c;
      if (jac) {
        for (int k = 0; k < p; ++k) jac[k] += sqrt_w_ * wq * grad_[k];
      }
    }
    residuals[0] = sqrt_w_ * (s - target_);
    return std::isfinite(residuals[0]);
  }

 private:
  const CoefficientMap& map_;
  CubicBSpline::BasisRow row_;
  double target_, sqrt_w_;
  mutable std::vector<double> grad_;  // scratch; Ceres evaluates single-threaded here
};

ceres::LossFunction* make_loss(const RobustLoss& loss) {
  switch (loss.kind) {
    case LossKind::kNone: return nullptr;
    case LossKind::kHuber: return new ceres::HuberLoss(loss.scale);
    case LossKind::kCauchy: return new ceres::CauchyLoss(loss.scale);
    case LossKind::kSoftL1: return new ceres::SoftLOneLoss(loss.scale);
  }
  return nullptr;
}

// Piecewise-linear interpolation of sorted samples (start values only).
double lerp_samples(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - xs.begin()) - 1;
  const double t = (x - xs[k]) / (xs[k + 1] - xs[k]);
  return ys[k] + t * (ys[k + 1] - ys[k]);
}

}  // namespace

SplineFitResult fit_spline(const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<double>& w, const SplineFitOptions& options,
                           const std::string& context) {
  options.validate(context);
  if (x.size() != y.size() || (!w.empty() && w.size() != x.size())) {
    throw InputError(context, "samples", "x, y and weights must have the same length");
  }
  const auto& b = options.breakpoints;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string key = "sample " + std::to_string(i + 1);
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      throw InputError(context, key, "sample is not finite");
    }
    if (x[i] < b.front() || x[i] > b.back()) {
      throw InputError(context, key, "x = " + std::to_string(x[i]) +
                                         " lies outside the breakpoints");
    }
    if (!w.empty() && !(std::isfinite(w[i]) && w[i] >= 0.0)) {
      throw InputError(context, key, "weight must be finite and >= 0");
    }
  }
  const std::size_t n = b.size() + 2;
  if (x.size() < 2) throw InputError(context, "samples", "need at least 2 samples");

  // Layout of the spline (coefficients are placeholders: only the basis is used).
  const CubicBSpline layout(b, std::vector<double>(n, 0.0), context);
  const CoefficientMap map(b, options.end, options.shape);

  // Start: interpolate the data at the Greville abscissae.
  std::vector<std::size_t> order(x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&x](std::size_t a, std::size_t c) { return x[a] < x[c]; });
  std::vector<double> xs, ys;
  for (std::size_t i : order) {
    if (!xs.empty() && x[i] == xs.back()) continue;
    xs.push_back(x[i]);
    ys.push_back(y[i]);
  }
  std::vector<double> knots(n + 4);
  for (int i = 0; i < 3; ++i) { knots[i] = b.front(); knots[n + 1 + i] = b.back(); }
  for (std::size_t k = 0; k < b.size(); ++k) knots[k + 3] = b[k];
  std::vector<double> c0(n);
  if (options.shape == SplineShape::decreasing) {
    // Start from the unconstrained fit (a linear problem, one step): for decreasing
    // data it is nearly decreasing already, so the constrained solve needs few steps.
    SplineFitOptions free_options = options;
    free_options.shape = SplineShape::free;
    c0 = fit_spline(x, y, w, free_options, context).spline.coefficients();
  } else {
    for (std::size_t j = 0; j < n; ++j) {
      const double greville = (knots[j + 1] + knots[j + 2] + knots[j + 3]) / 3.0;
      c0[j] = lerp_samples(xs, ys, greville);
    }
  }
  double range = *std::max_element(ys.begin(), ys.end()) - *std::min_element(ys.begin(), ys.end());
  if (!(range > 0.0)) range = 1.0;
  std::vector<double> theta = map.initial_parameters(c0, range);

  ceres::Problem problem;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double wi = w.empty() ? 1.0 : w[i];
    if (wi == 0.0) continue;
    problem.AddResidualBlock(
        new RowResidual(map, layout.basis_row(x[i], 0), y[i], std::sqrt(wi)),
        make_loss(options.loss), theta.data());
  }
  if (options.smoothing > 0.0) {
    const double g = 1.0 / std::sqrt(3.0);
    for (std::size_t k = 0; k + 1 < b.size(); ++k) {
      const double mid = 0.5 * (b[k] + b[k + 1]), half = 0.5 * (b[k + 1] - b[k]);
      for (double sgn : {-1.0, 1.0}) {
        // Gauss weight `half` per point: integral = sum half * s''(x_q)^2.
        problem.AddResidualBlock(
            new RowResidual(map, layout.basis_row(mid + sgn * g * half, 2), 0.0,
                            std::sqrt(options.smoothing * half)),
            nullptr, theta.data());
      }
    }
  }
  if (problem.NumResidualBlocks() == 0) {
    throw InputError(context, "weights", "every sample has weight 0");
  }
  if (options.shape == SplineShape::decreasing) {
    for (int i = 1; i < map.num_parameters(); ++i) {
      problem.SetParameterLowerBound(theta.data(), i, CoefficientMap::min_log_step(range));
    }
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.max_num_iterations = options.max_iterations;
  // The start is close (an interpolant, or the unconstrained fit) and the free
  // problems are linear: begin with an almost undamped Gauss-Newton step.
  so.initial_trust_region_radius = 1e12;
  so.function_tolerance = 1e-15;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-13;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  std::string why;
  if (!so.IsValid(&why)) throw SolveError(context + ": Ceres options: " + why);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw SolveError(context + ": spline fit failed: " + summary.BriefReport());
  }

  std::vector<double> coef(n);
  for (std::size_t j = 0; j < n; ++j) {
    coef[j] = map.coefficient(static_cast<int>(j), theta.data(), nullptr);
  }
  SplineFitResult result{CubicBSpline(b, std::move(coef), context), {}};
  result.summary.converged = summary.termination_type == ceres::CONVERGENCE;
  result.summary.iterations = static_cast<int>(summary.iterations.size());
  result.summary.initial_cost = summary.initial_cost;
  result.summary.final_cost = summary.final_cost;
  result.summary.report = summary.BriefReport();
  return result;
}

}  // namespace ascendo

namespace ascendo {

void ErrorStats::add(double x, double error) {
  ++samples;
  sum_sq += error * error;
  if (std::abs(error) > max || samples == 1) {
    max = std::abs(error);
    x_at_max = x;
  }
}

void ErrorStats::finish() { rms = samples > 0 ? std::sqrt(sum_sq / samples) : 0.0; }

std::string ceres_version() { return CERES_VERSION_STRING; }

}  // namespace ascendo
