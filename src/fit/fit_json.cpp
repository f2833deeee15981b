// JSON files of fitted models (see include/ascendo/fit/fit_json.hpp).
#include "ascendo/fit/fit_json.hpp"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"

namespace ascendo {

namespace {

using json = nlohmann::ordered_json;  // keys in the order written

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json spline_json(const CubicBSpline& s, const char* end, const char* x, const char* y) {
  return json{{"degree", 3},
              {"knot_vector", "clamped: breakpoints with the two end ones repeated 4 times"},
              {"end", end},
              {"x", x},
              {"y", y},
              {"breakpoints", s.breakpoints()},
              {"coefficients", s.coefficients()}};
}

json summary_json(const SplineFitSummary& s) {
  return json{{"converged", s.converged},
              {"iterations", s.iterations},
              {"initial_cost", s.initial_cost},
              {"final_cost", s.final_cost}};
}

json loss_json(const RobustLoss& l) {
  return json{{"kind", loss_kind_name(l.kind)},
              {"scale", l.kind == LossKind::kNone ? json(nullptr) : json(l.scale)}};
}

json abs_stats(const ErrorStats& e, const char* at_key) {
  return json{{"samples", e.samples}, {"rms", e.rms}, {"max_abs", e.max}, {at_key, e.x_at_max}};
}

json rel_stats(const ErrorStats& e) {
  return json{{"samples", e.samples},
              {"rms_rel", e.rms},
              {"max_rel", e.max},
              {"altitude_at_max_m", e.x_at_max}};
}

json quantity_json(const QuantityReport& q, double split_m) {
  json bands = json::array();
  for (const auto& b : q.bands) {
    json j{{"name", b.name}, {"lo_km", b.lo / 1e3}, {"hi_km", b.hi / 1e3}};
    j.update(rel_stats(b.error));
    bands.push_back(j);
  }
  json j = rel_stats(q.all);
  const std::string split = std::to_string(static_cast<long>(std::lround(split_m / 1e3)));
  j["below_" + split + "km"] = rel_stats(q.below_split);
  j["above_" + split + "km"] = rel_stats(q.above_split);
  j["bands"] = bands;
  return j;
}

json cd_statistics(const CdFitResult& f) {
  json bands = json::array();
  for (const auto& b : f.report.bands) {
    json j{{"name", b.name}, {"mach_lo", b.lo}, {"mach_hi", number_or_null(b.hi)}};
    j.update(abs_stats(b.error, "mach_at_max"));
    bands.push_back(j);
  }
  json j{{"error", "absolute, fit minus table, at the table nodes"}};
  j.update(abs_stats(f.report.nodes, "mach_at_max"));
  j["bands"] = bands;
  j["vs_interpolant"] = json{{"what", "fit minus the table's PCHIP interpolant, every 0.001 Mach"}};
  j["vs_interpolant"].update(abs_stats(f.report.vs_interpolant, "mach_at_max"));
  j["overshoot"] = f.report.overshoot;
  j["undershoot"] = f.report.undershoot;
  return j;
}

json atmosphere_statistics(const AtmosphereFitResult& f) {
  const double split = f.options.split_m;
  return json{{"error", "relative, fit / model - 1, on the check grid"},
              {"check_spacing_m", f.options.check_spacing_m},
              {"density", quantity_json(f.report.density, split)},
              {"pressure", quantity_json(f.report.pressure, split)},
              {"temperature", quantity_json(f.report.temperature, split)},
              {"speed_of_sound", quantity_json(f.report.speed_of_sound, split)}};
}

}  // namespace

std::string cd_fit_statistics_json(const CdFitResult& fit) { return cd_statistics(fit).dump(2); }

std::string atmosphere_fit_statistics_json(const AtmosphereFitResult& fit) {
  return atmosphere_statistics(fit).dump(2);
}

std::string cd_fit_json(const CdFitResult& f, const std::string& command) {
  const CdFitOptions& o = f.options;
  json weights = o.node_weights.empty() ? json("1 for every row") : json(o.node_weights);
  json j{
      {"format", kFitFormat},
      {"kind", "cd_mach"},
      {"source", {{"table", f.source}, {"rows", f.report.nodes.samples}, {"content_hash", f.content_hash}}},
      {"model",
       {{"form", "clamped cubic B-spline in Mach with flat ends (Cd' = Cd'' = 0 at both "
                 "ends, constant outside the range): C2 everywhere"},
        {"mach_min", f.model.spline().lower()},
        {"mach_max", f.model.spline().upper()},
        {"cd", spline_json(f.model.spline(), "flat", "mach", "cd")}}},
      {"fit",
       {{"method", "penalised least squares, Ceres Levenberg-Marquardt, dense QR"},
        {"breakpoints", "table nodes plus knots_per_interval - 1 evenly spaced per interval"},
        {"knots_per_interval", o.knots_per_interval},
        {"infill", "infill_per_interval points per interval from the table's PCHIP"},
        {"infill_per_interval", o.infill_per_interval},
        {"infill_weight", o.infill_weight},
        {"node_weights", weights},
        {"smoothing", o.smoothing},
        {"smoothing_units", "lambda * integral (d2Cd/dM2)^2 dM"},
        {"loss", loss_json(o.loss)},
        {"solve", summary_json(f.summary)}}},
      {"statistics", cd_statistics(f)},
      {"command", command}};
  return j.dump(2) + "\n";
}

std::string atmosphere_fit_json(const AtmosphereFitResult& f, const std::string& command) {
  const AtmosphereFitOptions& o = f.options;
  json knots = json::array();
  for (const auto& k : o.knots) knots.push_back({{"top_m", k.top_m}, {"spacing_m", k.spacing_m}});
  const SmoothAtmosphere& m = f.model;
  json j{
      {"format", kFitFormat},
      {"kind", "atmosphere"},
      {"source", {{"model", f.source}, {"content_hash", f.content_hash}}},
      {"model",
       {{"form", "clamped cubic B-splines in geometric altitude (m) with natural ends "
                 "(zero second derivative at bottom and top); tangent-line continuation "
                 "outside, so C2 everywhere"},
        {"bottom_m", m.bottom_m()},
        {"top_m", m.top_m()},
        {"density", "exp(log_density)"},
        {"pressure", "exp(log_pressure)"},
        {"above_top", "ln(density) and ln(pressure) continue linearly: exponential decay "
                      "with the top's scale height, positive, tending to 0; temperature and "
                      "speed of sound continue linearly"},
        {"log_density", spline_json(m.log_density(), "natural", "altitude_m", "ln(density_kgpm3)")},
        {"log_pressure", spline_json(m.log_pressure(), "natural", "altitude_m", "ln(pressure_Pa)")},
        {"temperature", spline_json(m.temperature(), "natural", "altitude_m", "temperature_K")},
        {"speed_of_sound",
         spline_json(m.speed_of_sound(), "natural", "altitude_m", "speed_of_sound_mps")}}},
      {"fit",
       {{"method", "penalised least squares, Ceres Levenberg-Marquardt, dense QR; "
                   "ln(density), ln(pressure) with coefficient differences -exp(u) "
                   "(strictly decreasing)"},
        {"knots", knots},
        {"samples_per_span", o.samples_per_span},
        {"smoothing_units", "lambda * integral (f'')^2 dh with h in km"},
        {"smoothing",
         {{"log_density", o.log_density_smoothing},
          {"log_pressure", o.log_pressure_smoothing},
          {"temperature", o.temperature_smoothing},
          {"speed_of_sound", o.speed_of_sound_smoothing}}},
        {"loss", loss_json(o.loss)},
        {"solve",
         {{"log_density", summary_json(f.log_density_fit)},
          {"log_pressure", summary_json(f.log_pressure_fit)},
          {"temperature", summary_json(f.temperature_fit)},
          {"speed_of_sound", summary_json(f.speed_of_sound_fit)}}}}},
      {"statistics", atmosphere_statistics(f)},
      {"command", command}};
  return j.dump(2) + "\n";
}

void write_text_file(const std::string& path, const std::string& text) {
  write_user_file(path, text, "fit file");
}

}  // namespace ascendo
