// Smooth Cd(Mach) fit (see include/ascendo/fit/cd_fit.hpp).
#include "ascendo/fit/cd_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/fit/fit_key.hpp"

namespace ascendo {

void CdFitOptions::validate(const std::string& context) const {
  if (knots_per_interval < 1) {
    throw InputError(context, "knots_per_interval", "must be >= 1");
  }
  if (infill_per_interval < 0) {
    throw InputError(context, "infill_per_interval", "must be >= 0");
  }
  if (!(std::isfinite(infill_weight) && infill_weight >= 0.0)) {
    throw InputError(context, "infill_weight", "must be finite and >= 0");
  }
  for (std::size_t i = 0; i < node_weights.size(); ++i) {
    if (!(std::isfinite(node_weights[i]) && node_weights[i] >= 0.0)) {
      throw InputError(context, "node_weights[" + std::to_string(i) + "]",
                       "must be finite and >= 0");
    }
  }
  if (!(std::isfinite(smoothing) && smoothing >= 0.0)) {
    throw InputError(context, "smoothing", "must be finite and >= 0");
  }
  if (loss.kind != LossKind::kNone && !(std::isfinite(loss.scale) && loss.scale > 0.0)) {
    throw InputError(context, "loss.scale", "must be positive and finite");
  }
}

std::vector<BandStats> cd_bands() {
  const double inf = std::numeric_limits<double>::infinity();
  return {{"subsonic", 0.0, 0.8, {}},
          {"transonic", 0.8, 1.2, {}},
          {"supersonic", 1.2, 4.0, {}},
          {"hypersonic", 4.0, inf, {}}};
}

CdFitResult fit_cd(const CdTable& table, const CdFitOptions& options) {
  const std::string context = table.source().empty() ? "Cd fit" : table.source();
  options.validate(context);
  if (table.empty()) throw InputError(context, "table", "empty Cd table");
  if (!options.node_weights.empty() && options.node_weights.size() != table.size()) {
    throw InputError(context, "node_weights",
                     "expected one weight per table row (" + std::to_string(table.size()) +
                         "), got " + std::to_string(options.node_weights.size()));
  }
  const auto& m = table.mach();
  const auto& cd = table.cd();
  const std::size_t rows = m.size();

  SplineFitOptions so;
  for (std::size_t k = 0; k + 1 < rows; ++k) {
    for (int j = 0; j < options.knots_per_interval; ++j) {
      so.breakpoints.push_back(m[k] + (m[k + 1] - m[k]) * j / options.knots_per_interval);
    }
  }
  so.breakpoints.push_back(m.back());
  // Flat ends need 4 breakpoints: split the intervals further for tiny tables.
  while (so.breakpoints.size() < 4) {
    std::vector<double> finer;
    for (std::size_t k = 0; k + 1 < so.breakpoints.size(); ++k) {
      finer.push_back(so.breakpoints[k]);
      finer.push_back(0.5 * (so.breakpoints[k] + so.breakpoints[k + 1]));
    }
    finer.push_back(so.breakpoints.back());
    so.breakpoints = finer;
  }
  so.end = SplineEnd::flat;
  so.shape = SplineShape::free;
  so.smoothing = options.smoothing;
  so.loss = options.loss;

  std::vector<double> x, y, w;
  for (std::size_t k = 0; k < rows; ++k) {
    x.push_back(m[k]);
    y.push_back(cd[k]);
    w.push_back(options.node_weights.empty() ? 1.0 : options.node_weights[k]);
    if (k + 1 == rows) break;
    for (int j = 1; j <= options.infill_per_interval; ++j) {
      const double xi = m[k] + (m[k + 1] - m[k]) * j / (options.infill_per_interval + 1);
      x.push_back(xi);
      y.push_back(table(xi));
      w.push_back(options.infill_weight);
    }
  }

  SplineFitResult fit = fit_spline(x, y, w, so, context);
  CdFitResult result;
  result.summary = fit.summary;
  result.options = options;
  result.source = table.source();
  result.content_hash = cd_table_content_hash(table);
  result.model = SmoothCd(fit.spline, context);

  CdFitReport& rep = result.report;
  rep.bands = cd_bands();
  for (std::size_t k = 0; k < rows; ++k) {
    const double e = result.model(m[k]) - cd[k];
    rep.nodes.add(m[k], e);
    for (auto& b : rep.bands) {
      if (m[k] >= b.lo && m[k] < b.hi) b.error.add(m[k], e);
    }
  }
  rep.nodes.finish();
  for (auto& b : rep.bands) b.error.finish();
  const double cd_max = *std::max_element(cd.begin(), cd.end());
  const double cd_min = *std::min_element(cd.begin(), cd.end());
  double fit_max = -std::numeric_limits<double>::infinity();
  double fit_min = std::numeric_limits<double>::infinity();
  const int steps = static_cast<int>(std::ceil((m.back() - m.front()) / 1e-3));
  for (int i = 0; i <= steps; ++i) {
    const double xi = m.front() + (m.back() - m.front()) * i / steps;
    const double f = result.model(xi);
    rep.vs_interpolant.add(xi, f - table(xi));
    fit_max = std::max(fit_max, f);
    fit_min = std::min(fit_min, f);
  }
  rep.vs_interpolant.finish();
  rep.overshoot = fit_max - cd_max;
  rep.undershoot = cd_min - fit_min;
  return result;
}

}  // namespace ascendo
