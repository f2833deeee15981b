#pragma once
// Text summaries of simulation results and JSON helpers shared by subcommands; the
// JSON documents themselves come from ascendo/io/simulation_json.hpp.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "ascendo/io/case_file.hpp"
#include "ascendo/io/simulation_json.hpp"
#include "ascendo/sim/simulator.hpp"

namespace ascendo::cli {

/// A readable summary of one simulation.
void print_summary(std::FILE* out, const Mission& m, const SimulationResult& r);

/// `j` as indented JSON text. A string that is not valid UTF-8 (a path given in
/// another encoding) is written with U+FFFD in place of the bad bytes instead of
/// failing after the work is done.
std::string json_text(const nlohmann::json& j);
std::string json_text(const nlohmann::ordered_json& j);

/// Loads CASE, or the embedded default when `path` is empty.
CaseFile load_case_or_default(const std::string& path);

}  // namespace ascendo::cli
