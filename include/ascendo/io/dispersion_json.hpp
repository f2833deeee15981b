#pragma once
/// \file
/// The documents of `ascendo disperse`: the statistics as JSON (statistics.json and
/// --json) and the per-sample CSV rows (samples.csv), both described in
/// docs/dispersions.md. Numbers are written in their shortest round-trip form, so
/// the same statistics give the same bytes.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "ascendo/sim/dispersion_run.hpp"

namespace ascendo {

/// {"case", "samples", "seed", "min_perigee_km", "orbit_probability", "outcomes",
///  "injection": {field: {"count","mean","sigma","p01","p05","p50","p95","p99"}},
///  "impacts": [{"body","count","nominal_lat_deg","nominal_lon_deg","mean_lat_deg",
///  "mean_lon_deg","covariance_km2","ellipses":[...],"land":{"fraction","territories","outside_map"}}]}; a value a run
/// does not have (no impacts, no finite sample) is null.
nlohmann::ordered_json dispersion_json(const DispersionSummary& s);

/// The header line of samples.csv (no newline): sample,outcome,<injection fields>,
/// then B_impact_lat_deg,B_impact_lon_deg,B_impact_t_s for each dropped body B.
std::string samples_csv_header(const std::vector<DroppedBody>& bodies);
/// One row (no newline) of sample `index`; an empty field where the record is NaN.
std::string samples_csv_row(std::size_t index, const double* record, std::size_t record_length);

}  // namespace ascendo
