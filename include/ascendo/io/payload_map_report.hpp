#pragma once
/// \file
/// The documents of a payload map (opt/payload_map.hpp): the `ascendo payload-map
/// --json` report and its CSV file, one row a point. A point without a verified
/// answer has its status and a null (JSON) or empty (CSV) payload.

#include <string>

#include <nlohmann/json.hpp>

#include "ascendo/io/trajectory_csv.hpp"
#include "ascendo/opt/payload_map.hpp"

namespace ascendo {

/// {"case", "warm_start", "secant_predictor", "total_wall_s", "points": [{"altitude_km", "inclination_deg",
/// "payload_kg", "status", "iterations", "solves", "warm_started", "solve_s", "wall_s",
/// "reflown": {"perigee_alt_km", "apogee_alt_km", "inclination_deg"} | null}]}.
/// inclination_deg is the target's, or without an inclination list the re-flown one
/// (null without a re-flight).
nlohmann::json payload_map_json(const std::string& case_name, const opt::PayloadMapRequest& request,
                                const opt::PayloadMap& map, const EarthModel& earth);

/// payload_map.csv: altitude_km, inclination_deg, payload_kg, status, iterations,
/// solves, warm_started, solve_s, wall_s, reflown perigee and apogee altitudes, inclination.
CsvFile payload_map_csv(const opt::PayloadMap& map, const EarthModel& earth);

}  // namespace ascendo
