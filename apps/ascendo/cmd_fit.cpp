// `ascendo fit`: turns the Cd table and a standard atmosphere into smooth C2 models
// (Ceres fits) and writes their coefficients, with metadata, to --out DIR or, without
// it, into the user cache of fits where `ascendo optimize` finds them
// (io/optimiser_fits.hpp). Nothing is written before the fit succeeded.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ascendo/core/error.hpp"
#include "ascendo/fit/fit_json.hpp"
#include "ascendo/io/data_path.hpp"
#include "ascendo/io/optimiser_fits.hpp"
#include "commands.hpp"

namespace ascendo::cli {

namespace {

struct FitCliOptions {
  std::string cd_table;  // empty: the paper's table, data/aero/cd_paper.csv (data search path or built in)
  std::string density_model = "ardc1959";
  std::string out_dir;   // empty: the user cache of fits
  bool cd_given = false, density_given = false;
  bool json = false;
};

// The fit file of `stem` (the name `ascendo fit` gives it in --out DIR) or, without
// --out, its cache entry by kind and content hash.
std::string output_path(const FitCliOptions& o, const std::string& stem, const char* kind,
                        const std::string& content_hash) {
  if (!o.out_dir.empty()) return (std::filesystem::path(o.out_dir) / (stem + ".json")).string();
  const std::string cache = fits_cache_dir();
  if (cache.empty())
    throw InputError("command line", "--out", "no output directory: neither XDG_CACHE_HOME nor HOME is set, give --out DIR");
  return fit_cache_file(cache, kind, content_hash);
}

// The command that makes the file, for its record.
std::string fit_command(const FitCliOptions& o, const std::string& what) {
  return "ascendo fit " + what + (o.out_dir.empty() ? std::string() : " --out " + o.out_dir);
}

void make_out_dir(const std::string& file) {
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "--out", "cannot create the directory: " + ec.message());
}

void print_bands(const nlohmann::ordered_json& bands, const char* rms_key, const char* max_key,
                 double scale, const char* unit) {
  for (const auto& b : bands) {
    std::printf("    %-12s rms %.3g%s  max %.3g%s\n", b.at("name").get<std::string>().c_str(),
                b.at(rms_key).get<double>() * scale, unit, b.at(max_key).get<double>() * scale,
                unit);
  }
}

void run(const FitCliOptions& o) {
  const bool do_cd = o.cd_given || !o.density_given;
  const bool do_density = o.density_given || !o.cd_given;
  nlohmann::ordered_json doc = nlohmann::ordered_json::object();

  if (do_cd) {
    const CdTable table = [&] {
      if (!o.cd_table.empty()) return CdTable::from_csv(o.cd_table);
      const DataText paper = read_data_file("aero/cd_paper.csv");
      std::istringstream in(paper.text);
      return CdTable::from_csv_stream(in, paper.name);
    }();
    const CdFitResult fit = fit_cd(table);
    const std::string path =
        output_path(o, std::filesystem::path(table.source()).stem().string(), "cd_mach", fit.content_hash);
    make_out_dir(path);
    write_text_file(path, cd_fit_json(fit, fit_command(o, "--cd " + table.source())));
    nlohmann::ordered_json s = nlohmann::ordered_json::parse(cd_fit_statistics_json(fit));
    nlohmann::ordered_json cd{{"table", table.source()}, {"file", path}, {"rms", s.at("rms")},
                      {"max_abs", s.at("max_abs")}, {"mach_at_max", s.at("mach_at_max")},
                      {"bands", s.at("bands")}, {"vs_interpolant", s.at("vs_interpolant")},
                      {"overshoot", s.at("overshoot")}, {"undershoot", s.at("undershoot")},
                      {"converged", fit.summary.converged}};
    if (!o.json) {
      std::printf("Cd(Mach) fit of %s -> %s\n", table.source().c_str(), path.c_str());
      std::printf("  nodes: rms %.3g  max |error| %.3g at M %.3g (%s)\n", fit.report.nodes.rms,
                  fit.report.nodes.max, fit.report.nodes.x_at_max,
                  fit.summary.converged ? "converged" : "NOT converged");
      print_bands(s.at("bands"), "rms", "max_abs", 1.0, "");
      std::printf("  vs PCHIP interpolant: max |error| %.3g at M %.3g; overshoot %.3g\n",
                  fit.report.vs_interpolant.max, fit.report.vs_interpolant.x_at_max,
                  fit.report.overshoot);
    }
    doc["cd"] = cd;
  }

  if (do_density) {
    const AtmosphereFitResult fit = fit_atmosphere(o.density_model);
    const std::string path = output_path(o, "atmosphere_" + o.density_model, "atmosphere", fit.content_hash);
    make_out_dir(path);
    write_text_file(path, atmosphere_fit_json(fit, fit_command(o, "--density " + o.density_model)));
    nlohmann::ordered_json s = nlohmann::ordered_json::parse(atmosphere_fit_statistics_json(fit));
    nlohmann::ordered_json d = s.at("density");
    d["model"] = o.density_model;
    d["file"] = path;
    d["converged"] = fit.converged();
    d["speed_of_sound"] = s.at("speed_of_sound");
    d["pressure"] = s.at("pressure");
    d["temperature"] = s.at("temperature");
    if (!o.json) {
      const auto& r = fit.report;
      std::printf("Atmosphere fit of %s -> %s\n", o.density_model.c_str(), path.c_str());
      std::printf("  density: rms %.3g %%  max %.3g %% (below 120 km: max %.3g %%, above: max "
                  "%.3g %%)\n",
                  100 * r.density.all.rms, 100 * r.density.all.max,
                  100 * r.density.below_split.max, 100 * r.density.above_split.max);
      print_bands(s.at("density").at("bands"), "rms_rel", "max_rel", 100.0, " %");
      std::printf("  speed of sound: rms %.3g %%  max %.3g %% at %.1f km\n",
                  100 * r.speed_of_sound.all.rms, 100 * r.speed_of_sound.all.max,
                  r.speed_of_sound.all.x_at_max / 1e3);
      std::printf("  pressure: rms %.3g %%  max %.3g %% at %.1f km\n", 100 * r.pressure.all.rms,
                  100 * r.pressure.all.max, r.pressure.all.x_at_max / 1e3);
    }
    doc["density"] = d;
  }
  if (o.json) std::printf("%s\n", doc.dump(2).c_str());
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto opts = std::make_shared<FitCliOptions>();
  auto* cmd = app.add_subcommand(
      "fit", "Fit smooth C2 models to a Cd table and an atmosphere; write them to --out DIR or the user cache");
  auto* cd = cmd->add_option("--cd", opts->cd_table,
                             "Cd(Mach) table to fit (CSV 'mach,cd'; default: the paper's data/aero/cd_paper.csv)");
  auto* dens = cmd->add_option("--density", opts->density_model,
                               "atmosphere model to fit: ardc1959 or us1976")->capture_default_str();
  cmd->add_option("--out", opts->out_dir, "output directory (default: the user cache of fits, where `ascendo optimize` "
                  "finds them)");
  cmd->add_flag("--json", opts->json, "print the fit statistics as one JSON document");
  cmd->footer(
      "With neither --cd nor --density, fits both defaults. Output files: OUT/<table stem>.json and "
      "OUT/atmosphere_<model>.json, or without --out $XDG_CACHE_HOME/ascendo/fits/<kind>-<hash>.json "
      "(~/.cache/ascendo/fits/ when XDG_CACHE_HOME is unset).");
  cmd->callback([opts, cd, dens] {
    opts->cd_given = cd->count() > 0;
    opts->density_given = dens->count() > 0;
    run(*opts);
  });
}

}  // namespace ascendo::cli
