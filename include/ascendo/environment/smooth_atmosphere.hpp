#pragma once
/// \file
/// SmoothAtmosphere: a C2 atmosphere fitted to a standard atmosphere (ARDC 1959 or
/// US 1976; see fit/atmosphere_fit.hpp and docs/model-fits.md), for optimisers that
/// need continuous first and second derivatives. It has the same
/// `at<T>(altitude_m)` interface as ascendo::Ardc1959 and ascendo::UsStandard1976,
/// so it can be used wherever an atmosphere is expected.
///
/// Four clamped cubic B-splines in geometric altitude (metres), one per quantity of
/// AtmosphereState, each fitted to the source model's own values, all with natural
/// ends (zero second derivative at the bottom and top of the fitted range):
///  - ln(density) and ln(pressure): every coefficient difference negative, so density
///    and pressure are positive and strictly decreasing everywhere;
///  - temperature and speed of sound: fitted freely (the standards' T(h) and a(h)
///    have slope kinks at every layer boundary, which the splines round off).
/// Temperature means what the source means by it: the molecular-scale temperature for
/// ARDC 1959, the kinetic temperature for US 1976. No quantity is derived from
/// another, so each matches its source to the stated accuracy. Relations such as
/// P = rho R T_M (ARDC 1959) and a^2 = gamma P / rho then hold only as well as the
/// fits agree with each other: measured to 6e-5 over 0-700 km (docs/model-fits.md).
///
/// Outside the fitted range (normally 0-700 km) each spline continues along its end
/// tangent line, which is C2 because the ends are natural. Above the top, density
/// and pressure therefore decay exponentially with the top's scale height. They stay
/// positive, decreasing and C-infinity, and tend to 0 smoothly without ever reaching
/// it. Temperature and speed of sound continue linearly with their (small) top
/// slopes; loading checks that both stay positive up to 10 000 km. Below 0 km the
/// same continuation applies (the optimiser never goes there).
///
/// Evaluation is header-only, templated on the scalar, allocation-free; loading from
/// JSON lives in ascendo::fit_models (src/fit/fit_models_io.cpp).

#include <cmath>
#include <string>
#include <utility>

#include "ascendo/core/error.hpp"
#include "ascendo/core/scalar.hpp"
#include "ascendo/environment/atmosphere_state.hpp"
#include "ascendo/core/bspline.hpp"

namespace ascendo {

class SmoothAtmosphere {
 public:
  /// An empty model: only assignable.
  SmoothAtmosphere() = default;

  /// From fitted splines (x in metres). Throws InputError if a spline is empty, the
  /// four do not share one altitude range, ln(density) or ln(pressure) is not
  /// strictly decreasing (coefficient differences), or temperature or speed of sound
  /// has a non-positive coefficient (positive over the fitted range by the convex
  /// hull property) or a continuation that is not positive at 10 000 km.
  SmoothAtmosphere(CubicBSpline log_density, CubicBSpline log_pressure,
                   CubicBSpline temperature, CubicBSpline speed_of_sound,
                   std::string source = "SmoothAtmosphere");

  /// Reads a fit file written by `ascendo fit` (data/fits/atmosphere_*.json).
  /// Defined in ascendo::fit_models. Throws InputError naming the file and key.
  static SmoothAtmosphere from_json(const std::string& path);
  /// The same from the file's text; `name` stands for the file in messages.
  static SmoothAtmosphere from_json_text(const std::string& text, const std::string& name);

  template <class T>
  AtmosphereState<T> at(const T& altitude_m) const {
    using std::exp;
    const double h = value_of(altitude_m);
    AtmosphereState<T> s;
    if (shared_breaks_ && h >= bottom_m() && h <= top_m()) {
      const std::size_t k = log_density_.interval(h);  // one search for all four
      s.density_kgpm3 = exp(log_density_.in_span(k, altitude_m));
      s.pressure_Pa = exp(log_pressure_.in_span(k, altitude_m));
      s.temperature_K = temperature_.in_span(k, altitude_m);
      s.speed_of_sound_mps = speed_of_sound_.in_span(k, altitude_m);
    } else {
      s.density_kgpm3 = exp(log_density_(altitude_m));
      s.pressure_Pa = exp(log_pressure_(altitude_m));
      s.temperature_K = temperature_(altitude_m);
      s.speed_of_sound_mps = speed_of_sound_(altitude_m);
    }
    return s;
  }

  const CubicBSpline& log_density() const { return log_density_; }
  const CubicBSpline& log_pressure() const { return log_pressure_; }
  const CubicBSpline& temperature() const { return temperature_; }
  const CubicBSpline& speed_of_sound() const { return speed_of_sound_; }
  double bottom_m() const { return log_density_.lower(); }
  double top_m() const { return log_density_.upper(); }
  const std::string& source() const { return source_; }
  bool empty() const { return log_density_.empty(); }
  /// Name in the AtmosphereModel variant (case files: models.atmosphere_fit).
  static constexpr const char* name() { return "fitted"; }
  /// Top of the fitted range; above it the continuation described above applies.
  double top_altitude_m() const { return top_m(); }

 private:
  CubicBSpline log_density_, log_pressure_, temperature_, speed_of_sound_;
  bool shared_breaks_ = false;  // all four on the same breakpoints (as fitted)
  std::string source_;
};

inline SmoothAtmosphere::SmoothAtmosphere(CubicBSpline log_density,
                                          CubicBSpline log_pressure,
                                          CubicBSpline temperature,
                                          CubicBSpline speed_of_sound, std::string source)
    : log_density_(std::move(log_density)),
      log_pressure_(std::move(log_pressure)),
      temperature_(std::move(temperature)),
      speed_of_sound_(std::move(speed_of_sound)),
      source_(std::move(source)) {
  const std::pair<const CubicBSpline*, const char*> parts[] = {
      {&log_density_, "log_density"},
      {&log_pressure_, "log_pressure"},
      {&temperature_, "temperature"},
      {&speed_of_sound_, "speed_of_sound"}};
  for (const auto& [s, name] : parts) {
    if (s->empty()) throw InputError(source_, name, "empty spline");
    if (s->lower() != log_density_.lower() || s->upper() != log_density_.upper()) {
      throw InputError(source_, name, "altitude range differs from log_density's");
    }
  }
  shared_breaks_ = log_pressure_.breakpoints() == log_density_.breakpoints() &&
                   temperature_.breakpoints() == log_density_.breakpoints() &&
                   speed_of_sound_.breakpoints() == log_density_.breakpoints();
  for (int k = 0; k < 2; ++k) {
    const auto& c = parts[k].first->coefficients();
    for (std::size_t i = 1; i < c.size(); ++i) {
      if (!(c[i] < c[i - 1])) {
        throw InputError(source_,
                         std::string(parts[k].second) + ".coefficients[" + std::to_string(i) + "]",
                         "coefficients must decrease strictly (positive, decreasing model)");
      }
    }
  }
  for (int k = 2; k < 4; ++k) {
    const auto& c = parts[k].first->coefficients();
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!(c[i] > 0.0)) {
        throw InputError(source_,
                         std::string(parts[k].second) + ".coefficients[" + std::to_string(i) + "]",
                         "coefficients must be positive");
      }
    }
    if (!((*parts[k].first)(1.0e7) > 0.0)) {
      throw InputError(source_, parts[k].second,
                       "the linear continuation above the top is not positive at 10 000 km");
    }
  }
}

}  // namespace ascendo
