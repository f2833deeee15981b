#pragma once
/// \file
/// The JSON files of fitted models (data/fits/*.json), written by `ascendo fit` and
/// read at run time by SmoothCd::from_json and SmoothAtmosphere::from_json.
///
/// Every file holds: "format" ("ascendo-fit/1"), "kind" ("cd_mach" or
/// "atmosphere"), "source" (the table or model fitted), "model" (form, units,
/// breakpoints and coefficients of each spline), "fit" (method, options, how the
/// solve ended), "statistics" (the fit-quality report) and "command" (the command
/// line that made the file). No time stamps: the same command writes the same bytes.

#include <string>

#include "ascendo/fit/atmosphere_fit.hpp"
#include "ascendo/fit/cd_fit.hpp"

namespace ascendo {

inline constexpr const char* kFitFormat = "ascendo-fit/1";

/// The fit file's text (2-space indented JSON, trailing newline).
std::string cd_fit_json(const CdFitResult& fit, const std::string& command);
std::string atmosphere_fit_json(const AtmosphereFitResult& fit, const std::string& command);

/// The `statistics` objects alone (as in the files; used by `ascendo fit --json`).
std::string cd_fit_statistics_json(const CdFitResult& fit);
std::string atmosphere_fit_statistics_json(const AtmosphereFitResult& fit);

/// Writes `text` to `path` atomically (core/files.hpp: write_user_file); throws
/// InputError(path, "", ...) if it cannot.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace ascendo
