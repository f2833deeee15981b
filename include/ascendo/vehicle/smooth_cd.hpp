#pragma once
/// \file
/// SmoothCd: a C2 drag-coefficient model Cd(Mach) fitted to a table (see
/// fit/spline_fit.hpp and docs/model-fits.md), for optimisers that need continuous
/// first and second derivatives.
///
/// The model is a clamped cubic B-spline in Mach with "flat" ends: the first three and
/// the last three coefficients are equal, so dCd/dM and d2Cd/dM2 vanish at both ends
/// of the fitted range and Cd continues as a constant outside it. That continuation
/// is exact C2, and it is also the physics: Cd is even in M at M -> 0 and becomes
/// Mach-independent in the hypersonic limit. Evaluation is header-only, templated on
/// the scalar, allocation-free; loading from JSON lives in the compiled library
/// ascendo::fit_models (src/fit/fit_models_io.cpp).

#include <string>
#include <utility>

#include "ascendo/core/bspline.hpp"

namespace ascendo {

class SmoothCd {
 public:
  /// An empty model: only assignable.
  SmoothCd() = default;

  /// From a fitted spline; `source` names its origin for error messages. Throws
  /// InputError if a coefficient is negative (the spline is a convex combination of
  /// its coefficients, so non-negative coefficients give Cd >= 0 everywhere) or if
  /// the ends are not flat.
  explicit SmoothCd(CubicBSpline spline, std::string source = "SmoothCd");

  /// Reads a fit file written by `ascendo fit` (data/fits/cd_*.json).
  /// Defined in ascendo::fit_models. Throws InputError naming the file and key.
  static SmoothCd from_json(const std::string& path);
  /// The same from the file's text; `name` stands for the file in messages (a
  /// path, or "<embedded>/data/fits/..." for a fit built into the library).
  static SmoothCd from_json_text(const std::string& text, const std::string& name);

  template <class T>
  T operator()(const T& mach) const {
    return spline_(mach);
  }

  const CubicBSpline& spline() const { return spline_; }
  const std::string& source() const { return source_; }
  bool empty() const { return spline_.empty(); }

 private:
  CubicBSpline spline_;
  std::string source_;
};

inline SmoothCd::SmoothCd(CubicBSpline spline, std::string source)
    : spline_(std::move(spline)), source_(std::move(source)) {
  if (spline_.empty()) throw InputError(source_, "coefficients", "empty Cd spline");
  const auto& c = spline_.coefficients();
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] < 0.0) {
      throw InputError(source_, "coefficients[" + std::to_string(i) + "]",
                       "negative Cd coefficient " + std::to_string(c[i]));
    }
  }
  const std::size_t n = c.size();
  if (n < 6 || c[0] != c[1] || c[1] != c[2] || c[n - 1] != c[n - 2] ||
      c[n - 2] != c[n - 3]) {
    throw InputError(source_, "coefficients",
                     "a Cd spline must have flat ends (first three and last three "
                     "coefficients equal) so that its constant continuation is C2");
  }
}

}  // namespace ascendo
