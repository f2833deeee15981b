// statistics.json and samples.csv of `ascendo disperse` (include/ascendo/io/dispersion_json.hpp).
#include "ascendo/io/dispersion_json.hpp"

#include <cmath>

#include "ascendo/core/numbers.hpp"

namespace ascendo {
namespace {

using ojson = nlohmann::ordered_json;

ojson number_or_null(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

ojson scalar_json(const ScalarStatistics& s) {
  static const char* names[] = {"p01", "p05", "p50", "p95", "p99"};
  ojson j;
  j["count"] = s.count();
  j["mean"] = s.count() > 0 ? number_or_null(s.mean()) : ojson(nullptr);
  j["sigma"] = s.count() > 0 ? number_or_null(s.sigma()) : ojson(nullptr);
  for (std::size_t k = 0; k < kSummaryPercentiles.size(); ++k) j[names[k]] = number_or_null(s.percentile(k));
  return j;
}

}  // namespace

ojson dispersion_json(const DispersionSummary& s) {
  ojson j;
  j["case"] = s.case_name;
  j["samples"] = s.samples;
  j["seed"] = s.seed;
  j["min_perigee_km"] = s.min_perigee_km;
  j["orbit_probability"] = s.orbit_probability;
  ojson outcomes = ojson::object();
  for (const auto& [name, n] : s.outcomes) outcomes[name] = n;
  j["outcomes"] = outcomes;
  ojson inj = ojson::object();
  for (const auto& [name, st] : s.injection) inj[name] = scalar_json(st);
  j["injection"] = inj;
  ojson impacts = ojson::array();
  for (const BodyFootprint& b : s.impacts) {
    const bool any = b.impacts.count > 0;
    ojson o;
    o["body"] = b.body.name;
    o["count"] = b.impacts.count;
    o["nominal_lat_deg"] = number_or_null(b.nominal_lat_deg);
    o["nominal_lon_deg"] = number_or_null(b.nominal_lon_deg);
    o["mean_lat_deg"] = any ? ojson(b.impacts.mean_lat_deg) : ojson(nullptr);
    o["mean_lon_deg"] = any ? ojson(b.impacts.mean_lon_deg) : ojson(nullptr);
    const auto& c = b.impacts.covariance_km2;
    o["covariance_km2"] = any ? ojson::array({ojson::array({c[0][0], c[0][1]}), ojson::array({c[1][0], c[1][1]})})
                              : ojson(nullptr);
    ojson ell = ojson::array();
    for (const ImpactEllipse& e : b.impacts.ellipses) {
      ell.push_back({{"sigma", static_cast<int>(e.sigma)},
                     {"semi_major_km", e.semi_major_km},
                     {"semi_minor_km", e.semi_minor_km},
                     {"orientation_deg", e.orientation_deg},
                     {"fraction_inside", e.fraction_inside}});
    }
    o["ellipses"] = ell;
    if (b.has_land) {
      ojson t = ojson::object();
      for (const auto& [name, f] : b.land.territories) t[name] = f;
      o["land"] = {{"fraction", b.land.fraction}, {"territories", t}, {"outside_map", b.land.outside_map}};
    } else {
      o["land"] = nullptr;
    }
    impacts.push_back(o);
  }
  j["impacts"] = impacts;
  return j;
}

std::string samples_csv_header(const std::vector<DroppedBody>& bodies) {
  std::string h = "sample,outcome";
  for (const std::string& f : injection_field_names()) h += "," + f;
  for (const DroppedBody& b : bodies)
    h += "," + b.name + "_impact_lat_deg," + b.name + "_impact_lon_deg," + b.name + "_impact_t_s";
  return h;
}

std::string samples_csv_row(std::size_t index, const double* rec, std::size_t n) {
  std::string row = std::to_string(index) + "," + outcome_name(rec[record::kOutcome]);
  for (std::size_t i = 1; i < n; ++i) {
    row += ',';
    if (std::isfinite(rec[i])) row += round_trip_text(rec[i]);
  }
  return row;
}

}  // namespace ascendo
