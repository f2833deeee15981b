// The optimiser's models with their fits found or made (io/optimiser_fits.hpp).
#include "ascendo/io/optimiser_fits.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <system_error>

#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"
#include "ascendo/fit/atmosphere_fit.hpp"
#include "ascendo/fit/cd_fit.hpp"
#include "ascendo/fit/fit_json.hpp"
#include "ascendo/fit/fit_key.hpp"
#include "ascendo/io/data_path.hpp"
#include "io/embedded_data.hpp"

namespace ascendo {
namespace {

namespace fs = std::filesystem;
using opt::FitNeed;
using opt::FitText;

std::string describe(const FitNeed& need) {
  return need.kind == "atmosphere" ? "the atmosphere '" + need.name + "'" : "the Cd table " + need.name;
}

// True when `text` is a whole, readable fit of `need` (header and model).
bool is_fit_of(const std::string& text, const std::string& name, const FitNeed& need, std::string* why_not) {
  try {
    const FitSource src = read_fit_source_text(text, name);
    if (src.kind != need.kind || src.content_hash != need.content_hash) {
      *why_not = "it is the fit of " + src.source + " (" + src.content_hash + ")";
      return false;
    }
    if (need.kind == "atmosphere") SmoothAtmosphere::from_json_text(text, name);
    else SmoothCd::from_json_text(text, name);
    return true;
  } catch (const InputError& e) {
    *why_not = e.what();
    return false;
  }
}

// The fits built into the library (data/fits/*.json) whose record is the need's.
std::optional<FitText> built_in_fit(const FitNeed& need) {
  for (const std::string& path : detail::embedded_paths()) {
    if (path.rfind("data/fits/", 0) != 0) continue;
    const std::string name = "<embedded>/" + path;
    const std::string& text = *detail::embedded_file(path);
    try {
      const FitSource src = read_fit_source_text(text, name);
      if (src.kind == need.kind && src.content_hash == need.content_hash) return FitText{name, text};
    } catch (const InputError&) {
      // not a fit file
    }
  }
  return std::nullopt;
}

// The fit of `need` made now, as its file's text.
std::string make_fit(const FitNeed& need, bool* converged) {
  if (need.kind == "atmosphere") {
    const AtmosphereModel& model = *need.atmosphere;
    const AtmosphereFitResult fit =
        fit_atmosphere([&model](double h) { return evaluate(model, h); }, need.name);
    *converged = fit.converged();
    return atmosphere_fit_json(fit, "ascendo fit --density " + need.name);
  }
  const CdFitResult fit = fit_cd(*need.cd_table);
  *converged = fit.summary.converged;
  return cd_fit_json(fit, "ascendo fit --cd " + need.name);
}

void print_note(const std::string& line) { std::fprintf(stderr, "ascendo: note: %s\n", line.c_str()); }

}  // namespace

std::string fit_cache_file(const std::string& cache_dir, const std::string& kind, const std::string& content_hash) {
  const std::string prefix = "fnv1a64:";
  const std::string hex = content_hash.rfind(prefix, 0) == 0 ? content_hash.substr(prefix.size()) : content_hash;
  return (fs::path(cache_dir) / (kind + "-" + hex + ".json")).string();
}

opt::OptimiserModels optimiser_models(const Mission& mission, const FitSearch& search) {
  const auto note = search.note ? search.note : std::function<void(const std::string&)>(print_note);
  std::vector<std::string> dirs;
  if (!search.fits_dir.empty()) dirs.push_back(search.fits_dir);
  if (search.data_path)
    for (const DataDir& d : data_search_path()) {
      const fs::path f = fs::path(d.path) / "fits";
      std::error_code ec;
      if (fs::is_directory(f, ec)) dirs.push_back(f.string());
    }
  const std::string cache = search.use_cache ? (search.cache_dir.empty() ? fits_cache_dir() : search.cache_dir) : "";

  std::string searched = "in";
  for (const std::string& d : dirs) searched += " " + d + ",";
  if (search.built_in) searched += " the built-in fits,";
  if (!cache.empty()) searched += " the cache " + cache + ",";
  if (searched == "in") searched = "in no directory";
  else searched.pop_back();

  const opt::FitFinder find = [&](const FitNeed& need, std::string* why_not) -> std::optional<FitText> {
    for (const std::string& d : dirs)
      if (auto f = opt::find_fit_in_dir(d, need, why_not)) return f;
    if (search.built_in)
      if (auto f = built_in_fit(need)) return f;
    std::string cache_file, stale;
    if (!cache.empty()) {
      cache_file = fit_cache_file(cache, need.kind, need.content_hash);
      std::error_code ec;
      if (fs::exists(cache_file, ec)) {
        try {
          std::string text = read_user_file(cache_file, "cached fit");
          if (is_fit_of(text, cache_file, need, &stale)) return FitText{cache_file, std::move(text)};
        } catch (const InputError& e) {
          stale = e.what();
        }
      }
    }
    if (!search.make_missing) return std::nullopt;

    const auto t0 = std::chrono::steady_clock::now();
    bool converged = false;
    std::string text = make_fit(need, &converged);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char took[64];
    std::snprintf(took, sizeof took, " in %.2g s", seconds);
    std::string line = "fitted " + describe(need) + " (" + need.content_hash + ", " + need.case_key + ")" + took +
                       (converged ? "" : " (the fit did NOT converge)");
    if (!stale.empty()) line += ", replacing the unusable cache entry (" + stale + ")";
    if (cache.empty()) {
      note(line + "; not cached (neither XDG_CACHE_HOME nor HOME is set)");
      return FitText{"fit of " + need.name + " (not cached)", std::move(text)};
    }
    if (!converged) {
      note(line + "; not cached");
      return FitText{"fit of " + need.name + " (not cached)", std::move(text)};
    }
    try {
      std::error_code ec;
      fs::create_directories(cache, ec);
      if (ec) throw InputError(cache, "", "cannot create the cache directory: " + ec.message());
      write_user_file(cache_file, text, "cached fit");
      note(line + "; cached in " + cache_file);
      return FitText{cache_file, std::move(text)};
    } catch (const InputError& e) {
      note(line + "; not cached: " + e.what());
      return FitText{"fit of " + need.name + " (not cached)", std::move(text)};
    }
  };
  return opt::load_optimiser_models(mission, find, searched, [&](const FitNeed& need) {
    return search.make_missing ? std::string()
                               : "run `ascendo fit " +
                                     (need.kind == "atmosphere" ? "--density " + need.name : "--cd " + need.name) +
                                     "` (it writes into the cache) or pass --fits DIR";
  });
}

}  // namespace ascendo
