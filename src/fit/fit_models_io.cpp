// Loading of fitted smooth models from their JSON files (data/fits/*.json).
// Part of ascendo::fit_models, which has no Ceres dependency.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ascendo/core/error.hpp"
#include "ascendo/fit/fit_key.hpp"
#include "ascendo/core/files.hpp"
#include "ascendo/environment/smooth_atmosphere.hpp"
#include "ascendo/vehicle/smooth_cd.hpp"

namespace ascendo {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "ascendo-fit/1";

// The message of a parse error names the line and column only: nlohmann's own
// text quotes the bytes last read, and a fit path may come from someone else's
// case file and point at any readable file.
json parse_json(const std::string& text, const std::string& path) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') ++line, column = 1;
      else ++column;
    }
    throw InputError(path, "line " + std::to_string(line) + ", column " + std::to_string(column),
                     "not valid JSON (expected an ascendo fit file written by `ascendo fit`)");
  }
}

json read_json(const std::string& path) { return parse_json(read_user_file(path, "fit file"), path); }

const json& member(const json& j, const std::string& key, const std::string& path,
                   const std::string& where) {
  const std::string full = where.empty() ? key : where + "." + key;
  if (!j.is_object() || !j.contains(key)) throw InputError(path, full, "missing");
  return j.at(key);
}

void check_header(const json& j, const std::string& path, const char* kind) {
  const json& f = member(j, "format", path, "");
  if (!f.is_string() || f.get<std::string>() != kFormat) {
    throw InputError(path, "format", std::string("expected \"") + kFormat + "\"");
  }
  const json& k = member(j, "kind", path, "");
  if (!k.is_string() || k.get<std::string>() != kind) {
    throw InputError(path, "kind", std::string("expected \"") + kind + "\"");
  }
}

std::vector<double> number_array(const json& j, const std::string& path,
                                 const std::string& key) {
  if (!j.is_array()) throw InputError(path, key, "expected an array of numbers");
  std::vector<double> v;
  v.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) {
      throw InputError(path, key + "[" + std::to_string(i) + "]", "expected a number");
    }
    v.push_back(j[i].get<double>());
  }
  return v;
}

CubicBSpline read_spline(const json& model, const std::string& name, const std::string& path) {
  const json& s = member(model, name, path, "model");
  const std::string where = "model." + name;
  const json& deg = member(s, "degree", path, where);
  if (!deg.is_number_integer() || deg.get<int>() != 3) {
    throw InputError(path, where + ".degree", "only cubic splines (degree 3) are supported");
  }
  return CubicBSpline(number_array(member(s, "breakpoints", path, where), path, where + ".breakpoints"),
                      number_array(member(s, "coefficients", path, where), path, where + ".coefficients"),
                      path + ": " + where);
}

FitSource fit_source_of(const json& j, const std::string& path) {
  const json& f = member(j, "format", path, "");
  if (!f.is_string() || f.get<std::string>() != kFormat)
    throw InputError(path, "format", std::string("expected \"") + kFormat + "\"");
  FitSource out;
  const json& k = member(j, "kind", path, "");
  if (!k.is_string()) throw InputError(path, "kind", "expected a string");
  out.kind = k.get<std::string>();
  const json& src = member(j, "source", path, "");
  const char* name = out.kind == "atmosphere" ? "model" : "table";
  const json& what = member(src, name, path, "source");
  if (!what.is_string()) throw InputError(path, std::string("source.") + name, "expected a string");
  out.source = what.get<std::string>();
  if (src.contains("content_hash")) {
    const json& h = src.at("content_hash");
    if (!h.is_string()) throw InputError(path, "source.content_hash", "expected a string");
    out.content_hash = h.get<std::string>();
  }
  return out;
}

SmoothCd cd_of(const json& j, const std::string& path) {
  check_header(j, path, "cd_mach");
  const json& model = member(j, "model", path, "");
  return SmoothCd(read_spline(model, "cd", path), path);
}

SmoothAtmosphere atmosphere_of(const json& j, const std::string& path) {
  check_header(j, path, "atmosphere");
  const json& model = member(j, "model", path, "");
  // One after the other, so that the first missing spline is the one reported.
  CubicBSpline log_density = read_spline(model, "log_density", path);
  CubicBSpline log_pressure = read_spline(model, "log_pressure", path);
  CubicBSpline temperature = read_spline(model, "temperature", path);
  CubicBSpline speed_of_sound = read_spline(model, "speed_of_sound", path);
  return SmoothAtmosphere(std::move(log_density), std::move(log_pressure),
                          std::move(temperature), std::move(speed_of_sound), path);
}

}  // namespace

FitSource read_fit_source(const std::string& path) { return fit_source_of(read_json(path), path); }
FitSource read_fit_source_text(const std::string& text, const std::string& name) {
  return fit_source_of(parse_json(text, name), name);
}

SmoothCd SmoothCd::from_json(const std::string& path) { return cd_of(read_json(path), path); }
SmoothCd SmoothCd::from_json_text(const std::string& text, const std::string& name) {
  return cd_of(parse_json(text, name), name);
}

SmoothAtmosphere SmoothAtmosphere::from_json(const std::string& path) { return atmosphere_of(read_json(path), path); }
SmoothAtmosphere SmoothAtmosphere::from_json_text(const std::string& text, const std::string& name) {
  return atmosphere_of(parse_json(text, name), name);
}

}  // namespace ascendo
