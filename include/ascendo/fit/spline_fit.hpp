#pragma once
/// \file
/// Penalised least-squares fit of a clamped cubic B-spline (ascendo::CubicBSpline)
/// to weighted samples, solved with Ceres (compiled in ascendo::fit; no Ceres type
/// appears here).
///
/// The fit minimises
///     1/2 sum_i rho( w_i (s(x_i) - y_i)^2 ) + 1/2 lambda * integral (s'')^2 dx
/// over the spline coefficients, where rho is the chosen robust loss (identity for
/// plain least squares), w_i the per-sample weights and lambda the curvature penalty
/// (units of x as given). The curvature integral is exact: s'' is linear on each
/// span, so 2-point Gauss quadrature integrates (s'')^2 without error.
///
/// End conditions are built into the parameterisation, not penalised, so they hold
/// exactly:
///  - natural: s''= 0 at both ends; the tangent-line continuation of CubicBSpline is
///    then C2 (the minimiser of the penalised problem over all functions is a natural
///    spline anyway);
///  - flat: s' = s'' = 0 at both ends (first three and last three coefficients equal);
///    the continuation is a constant.
/// Shape `decreasing` writes the coefficient differences as -exp(u_i) (natural ends
/// only): all derivative coefficients are negative, so s' < 0 everywhere by the
/// convex-hull property of B-splines; u_i is bounded below so that every step is at
/// least 1e-10 of the data range, which keeps the decrease strict in floating point.
/// The problem is then nonlinear and is solved by (bounds-projected)
/// Levenberg-Marquardt, started from the unconstrained fit; otherwise it is linear
/// (Levenberg-Marquardt converges in one step, more with a robust loss).

#include <string>
#include <vector>

#include "ascendo/core/bspline.hpp"

namespace ascendo {

/// Robust loss applied to each weighted data residual r = sqrt(w) (s - y).
enum class LossKind {
  kNone,    ///< plain least squares
  kHuber,   ///< quadratic for |r| <= scale, linear beyond
  kCauchy,  ///< scale^2 log(1 + (r/scale)^2)
  kSoftL1   ///< 2 scale^2 (sqrt(1 + (r/scale)^2) - 1)
};

struct RobustLoss {
  LossKind kind = LossKind::kNone;
  double scale = 1.0;  ///< residual size where the loss stops being quadratic
};

/// "none", "huber", "cauchy", "soft_l1" <-> LossKind. Parsing throws InputError.
LossKind loss_kind_from_name(const std::string& name);
std::string loss_kind_name(LossKind kind);

enum class SplineEnd { natural, flat };
enum class SplineShape { free, decreasing };

struct SplineFitOptions {
  std::vector<double> breakpoints;    ///< strictly increasing; must cover every x_i
  SplineEnd end = SplineEnd::natural;
  SplineShape shape = SplineShape::free;
  double smoothing = 0.0;             ///< lambda >= 0
  RobustLoss loss;
  int max_iterations = 200;
  /// Throws InputError(context, key, problem) when an option is unusable.
  void validate(const std::string& context) const;
};

/// How the Ceres solve ended.
struct SplineFitSummary {
  bool converged = false;       ///< Ceres reported CONVERGENCE
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::string report;           ///< Ceres Summary::BriefReport()
};

struct SplineFitResult {
  CubicBSpline spline;
  SplineFitSummary summary;
};

/// Error statistics of a fit over a set of check points (absolute or relative, as
/// the caller states).
struct ErrorStats {
  int samples = 0;
  double rms = 0.0;
  double max = 0.0;       ///< largest |error|
  double x_at_max = 0.0;  ///< where it occurs
  double sum_sq = 0.0;    ///< running sum of squared errors
  void add(double x, double error);  ///< accumulates one point
  void finish();                     ///< sets rms from sum_sq and samples
};

/// ErrorStats restricted to lo <= x < hi (hi included for the last band).
struct BandStats {
  std::string name;
  double lo = 0.0, hi = 0.0;
  ErrorStats error;
};

/// Fits a spline to (x_i, y_i) with weights w_i (w empty: all 1). Throws InputError
/// for inconsistent sizes, non-finite samples, negative weights, samples outside the
/// breakpoints or invalid options; throws SolveError if Ceres fails to produce a
/// usable solution. Deterministic: single-threaded, no random start.
SplineFitResult fit_spline(const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<double>& w, const SplineFitOptions& options,
                           const std::string& context = "fit_spline");

/// The Ceres release this library was compiled against, e.g. "2.1.0" (ceres/version.h).
std::string ceres_version();

}  // namespace ascendo
