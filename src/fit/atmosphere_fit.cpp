// Smooth atmosphere fit (see include/ascendo/fit/atmosphere_fit.hpp).
#include "ascendo/fit/atmosphere_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/fit/fit_key.hpp"

namespace ascendo {

void AtmosphereFitOptions::validate(const std::string& context) const {
  if (!std::isfinite(bottom_m)) throw InputError(context, "bottom_m", "must be finite");
  if (knots.empty()) throw InputError(context, "knots", "need at least one knot segment");
  double prev = bottom_m;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const std::string key = "knots[" + std::to_string(i) + "]";
    if (!(std::isfinite(knots[i].top_m) && knots[i].top_m > prev)) {
      throw InputError(context, key + ".top_m", "segment tops must increase from bottom_m");
    }
    if (!(std::isfinite(knots[i].spacing_m) && knots[i].spacing_m > 0.0)) {
      throw InputError(context, key + ".spacing_m", "must be positive and finite");
    }
    prev = knots[i].top_m;
  }
  if (samples_per_span < 1) throw InputError(context, "samples_per_span", "must be >= 1");
  for (double l : {log_density_smoothing, log_pressure_smoothing, temperature_smoothing,
                   speed_of_sound_smoothing}) {
    if (!(std::isfinite(l) && l >= 0.0)) {
      throw InputError(context, "smoothing", "penalties must be finite and >= 0");
    }
  }
  if (loss.kind != LossKind::kNone && !(std::isfinite(loss.scale) && loss.scale > 0.0)) {
    throw InputError(context, "loss.scale", "must be positive and finite");
  }
  if (!(std::isfinite(check_spacing_m) && check_spacing_m > 0.0)) {
    throw InputError(context, "check_spacing_m", "must be positive and finite");
  }
  if (band_edges_m.size() < 2) throw InputError(context, "band_edges_m", "need >= 2 edges");
  for (std::size_t i = 1; i < band_edges_m.size(); ++i) {
    if (!(band_edges_m[i] > band_edges_m[i - 1])) {
      throw InputError(context, "band_edges_m", "edges must increase strictly");
    }
  }
}

namespace {

std::string band_name(double lo_m, double hi_m) {
  auto km = [](double v) {
    const double k = v / 1e3;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", k);
    return std::string(buf);
  };
  return km(lo_m) + "-" + km(hi_m) + " km";
}

QuantityReport make_report(const AtmosphereFitOptions& o) {
  QuantityReport r;
  for (std::size_t i = 0; i + 1 < o.band_edges_m.size(); ++i) {
    r.bands.push_back({band_name(o.band_edges_m[i], o.band_edges_m[i + 1]),
                       o.band_edges_m[i], o.band_edges_m[i + 1], {}});
  }
  return r;
}

void accumulate(QuantityReport& r, const AtmosphereFitOptions& o, double h, double rel) {
  r.all.add(h, rel);
  (h < o.split_m ? r.below_split : r.above_split).add(h, rel);
  for (std::size_t i = 0; i < r.bands.size(); ++i) {
    auto& b = r.bands[i];
    const bool last = i + 1 == r.bands.size();
    if (h >= b.lo && (h < b.hi || (last && h <= b.hi))) b.error.add(h, rel);
  }
}

void finish(QuantityReport& r) {
  r.all.finish();
  r.below_split.finish();
  r.above_split.finish();
  for (auto& b : r.bands) b.error.finish();
}

AtmosphereState<double> sample_checked(const AtmosphereSampler& model, double h,
                                       const std::string& source) {
  const AtmosphereState<double> s = model(h);
  const double v[] = {s.density_kgpm3, s.pressure_Pa, s.temperature_K, s.speed_of_sound_mps};
  for (double x : v) {
    if (!(std::isfinite(x) && x > 0.0)) {
      throw InputError(source, "altitude " + std::to_string(h) + " m",
                       "the atmosphere model returned a non-positive or non-finite value");
    }
  }
  return s;
}

}  // namespace

AtmosphereFitResult fit_atmosphere(const AtmosphereSampler& model, const std::string& source,
                                   const AtmosphereFitOptions& options) {
  options.validate(source);
  if (!model) throw InputError(source, "model", "no atmosphere model given");

  // Breakpoints in km (the fits run in km so that the penalties are O(1) numbers).
  std::vector<double> b_km{options.bottom_m / 1e3};
  double prev = options.bottom_m;
  for (const auto& seg : options.knots) {
    const int count = std::max(1, static_cast<int>(std::ceil((seg.top_m - prev) / seg.spacing_m - 1e-9)));
    for (int j = 1; j <= count; ++j) b_km.push_back((prev + (seg.top_m - prev) * j / count) / 1e3);
    prev = seg.top_m;
  }

  // Samples: `samples_per_span` per span at the span's interior midpoints, plus the ends.
  std::vector<double> x_km, ln_rho, ln_p, temp, a;
  auto add = [&](double hk) {
    const AtmosphereState<double> s = sample_checked(model, hk * 1e3, source);
    x_km.push_back(hk);
    ln_rho.push_back(std::log(s.density_kgpm3));
    ln_p.push_back(std::log(s.pressure_Pa));
    temp.push_back(s.temperature_K);
    a.push_back(s.speed_of_sound_mps);
  };
  add(b_km.front());
  for (std::size_t k = 0; k + 1 < b_km.size(); ++k) {
    for (int j = 0; j < options.samples_per_span; ++j) {
      add(b_km[k] + (b_km[k + 1] - b_km[k]) * (j + 0.5) / options.samples_per_span);
    }
  }
  add(b_km.back());

  SplineFitOptions so;
  so.breakpoints = b_km;
  so.end = SplineEnd::natural;
  so.loss = options.loss;
  so.shape = SplineShape::decreasing;
  so.smoothing = options.log_density_smoothing;
  const SplineFitResult f_rho = fit_spline(x_km, ln_rho, {}, so, source + " ln(density)");
  so.smoothing = options.log_pressure_smoothing;
  const SplineFitResult f_p = fit_spline(x_km, ln_p, {}, so, source + " ln(pressure)");
  so.shape = SplineShape::free;
  so.smoothing = options.temperature_smoothing;
  const SplineFitResult f_t = fit_spline(x_km, temp, {}, so, source + " temperature");
  so.smoothing = options.speed_of_sound_smoothing;
  const SplineFitResult f_a = fit_spline(x_km, a, {}, so, source + " speed of sound");

  std::vector<double> b_m(b_km.size());
  for (std::size_t k = 0; k < b_km.size(); ++k) b_m[k] = b_km[k] * 1e3;
  b_m.front() = options.bottom_m;
  b_m.back() = options.top_m();

  AtmosphereFitResult result;
  result.source = source;
  result.content_hash = atmosphere_content_hash(model);
  result.options = options;
  result.model = SmoothAtmosphere(CubicBSpline(b_m, f_rho.spline.coefficients(), source),
                                  CubicBSpline(b_m, f_p.spline.coefficients(), source),
                                  CubicBSpline(b_m, f_t.spline.coefficients(), source),
                                  CubicBSpline(b_m, f_a.spline.coefficients(), source),
                                  source);
  result.log_density_fit = f_rho.summary;
  result.log_pressure_fit = f_p.summary;
  result.temperature_fit = f_t.summary;
  result.speed_of_sound_fit = f_a.summary;

  AtmosphereFitReport& rep = result.report;
  rep.density = rep.pressure = rep.temperature = rep.speed_of_sound = make_report(options);
  const double span = options.top_m() - options.bottom_m;
  const long steps = static_cast<long>(std::ceil(span / options.check_spacing_m));
  for (long i = 0; i <= steps; ++i) {
    const double h = options.bottom_m + span * static_cast<double>(i) / static_cast<double>(steps);
    const AtmosphereState<double> ref = sample_checked(model, h, source);
    const AtmosphereState<double> fit = result.model.at(h);
    accumulate(rep.density, options, h, fit.density_kgpm3 / ref.density_kgpm3 - 1.0);
    accumulate(rep.pressure, options, h, fit.pressure_Pa / ref.pressure_Pa - 1.0);
    accumulate(rep.temperature, options, h, fit.temperature_K / ref.temperature_K - 1.0);
    accumulate(rep.speed_of_sound, options, h,
               fit.speed_of_sound_mps / ref.speed_of_sound_mps - 1.0);
  }
  finish(rep.density);
  finish(rep.pressure);
  finish(rep.temperature);
  finish(rep.speed_of_sound);
  return result;
}

AtmosphereFitResult fit_atmosphere(const std::string& model_name,
                                   const AtmosphereFitOptions& options) {
  const AtmosphereModel model = atmosphere_from_name(model_name);
  return fit_atmosphere(
      [&model](double h) { return evaluate(model, h); }, model_name, options);
}

}  // namespace ascendo
