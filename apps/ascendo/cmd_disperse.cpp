// `ascendo disperse`: a Monte Carlo run over the case's [dispersions].
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/io/data_path.hpp"
#include "ascendo/io/dispersion_json.hpp"
#include "ascendo/io/footprint_kml.hpp"
#include "ascendo/io/territories.hpp"
#include "ascendo/sim/dispersion_run.hpp"
#include "commands.hpp"
#include "disperse_processes.hpp"
#include "exports.hpp"
#include "help_text.hpp"
#include "progress.hpp"
#include "report.hpp"

namespace ascendo::cli {
namespace {

namespace fs = std::filesystem;

struct DisperseArgs {
  std::string case_path;
  long long samples = 0;
  long long seed = 1;
  unsigned threads = 0;
  bool json = false;
  std::string out_dir;
  double min_perigee_km = 150.0;
  std::string territories;
  std::string dispersions_path;
  std::string kml_path;
  ProgressChoice progress;
};

DispersionSetup make_setup(const DisperseArgs& a, TerritoryMap& map) {
  CaseFile c = load_case_or_default(a.case_path);
  if (!a.dispersions_path.empty()) c.dispersions = load_dispersions_file(a.dispersions_path, c.mission);
  if (c.dispersions.empty())
    throw InputError(a.case_path.empty() ? default_case_name() : a.case_path, "dispersions.parameters",
                     "the case has no dispersed parameters: add [[dispersions.parameters]] tables (docs/dispersions.md)");
  if (!(std::isfinite(a.min_perigee_km) && a.min_perigee_km >= 0.0 && a.min_perigee_km <= 1e5))
    throw InputError("command line", "--min-perigee-km", "must lie in [0, 1e5] km, got " + number_text(a.min_perigee_km));
  DispersionSetup s;
  s.case_name = c.mission.name;
  s.nominal = c.mission;
  s.sim = c.sim;
  s.parameters = c.dispersions;
  s.seed = static_cast<std::uint64_t>(a.seed);
  s.samples = static_cast<std::size_t>(a.samples);
  s.min_perigee_km = a.min_perigee_km;
  std::string path = a.territories;
  if (path.empty()) path = find_data_file("geo/territories_caribbean.txt");
  if (!path.empty() && path != "none") {
    map = TerritoryMap::from_file(path);
    s.territory_names = map.names();
    const TerritoryMap* m = &map;
    s.territory_of = [m](double lat, double lon) { return m->territory_at(lat, lon); };
  }
  return s;
}

void print_summary(const DispersionSummary& s) {
  std::printf("ascendo disperse: %s, %zu samples, seed %llu\n\n", s.case_name.c_str(), s.samples,
              static_cast<unsigned long long>(s.seed));
  std::printf("  probability of orbit (perigee >= %g km): %.4f\n", s.min_perigee_km, s.orbit_probability);
  for (const auto& [name, n] : s.outcomes) std::printf("    %-15s %ld\n", name.c_str(), n);
  std::printf("\n  %-27s %12s %12s %12s %12s %12s\n", "injection", "mean", "sigma", "p05", "p50", "p95");
  for (const auto& [name, st] : s.injection) {
    if (st.count() == 0) continue;
    std::printf("  %-27s %12.4f %12.4f %12.4f %12.4f %12.4f\n", name.c_str(), st.mean(), st.sigma(), st.percentile(1),
                st.percentile(2), st.percentile(3));
  }
  for (const BodyFootprint& b : s.impacts) {
    std::printf("\n  %s: %ld impacts, mean %.4f N %.4f E\n", b.body.name.c_str(), b.impacts.count,
                b.impacts.mean_lat_deg, b.impacts.mean_lon_deg);
    for (const ImpactEllipse& e : b.impacts.ellipses)
      std::printf("    %g-sigma ellipse: %.2f x %.2f km, major axis %.1f deg from north, %.1f %% inside\n", e.sigma,
                  e.semi_major_km, e.semi_minor_km, e.orientation_deg, 100.0 * e.fraction_inside);
    if (!b.has_land) continue;
    std::printf("    on land: %.2f %%", 100.0 * b.land.fraction);
    if (b.land.outside_map > 0) std::printf(" (%ld impacts outside the territory map, not counted)", b.land.outside_map);
    std::printf("\n");
    for (const auto& [t, f] : b.land.territories) std::printf("      %-28s %.2f %%\n", t.c_str(), 100.0 * f);
  }
}

}  // namespace

void add_disperse_command(CLI::App& app) {
  auto a = std::make_shared<DisperseArgs>();
  auto* cmd = app.add_subcommand("disperse", "Monte Carlo dispersions: impact footprints and the probability of orbit");
  cmd->add_option("case", a->case_path, "Case file (TOML); default: the embedded paper case");
  cmd->add_option("--dispersions", a->dispersions_path, "TOML file whose [dispersions] replaces the case's");
  cmd->add_option("--samples", a->samples, "Number of samples")->required()->check(CLI::Range(1LL, 100000000LL));
  cmd->add_option("--seed", a->seed, "Seed of the counter-based generator (default 1)")
      ->check(CLI::Range(0LL, 9007199254740992LL));
  cmd->add_option("--threads", a->threads, "Worker threads (default: all cores)")->check(CLI::Range(1u, 1024u));
  cmd->add_flag("--json", a->json, "Print the statistics as one JSON document on stdout");
  cmd->add_option("--out", a->out_dir, "Write samples.csv and statistics.json into this directory");
  cmd->add_option("--kml", a->kml_path, "Write the impact footprints (sampled impacts, 1/2/3-sigma ellipses) as KML");
  cmd->add_option("--min-perigee-km", a->min_perigee_km, "An orbit counts with its perigee at least this high (default 150)");
  cmd->add_option("--territories", a->territories,
                  "Territory polygons for land fractions (default data/geo/territories_caribbean.txt; none: no land)");
  add_progress_options(cmd, a->progress);
  cmd->footer(kDisperseHelp);
  cmd->callback([a] {
    TerritoryMap map;
    const DispersionSetup setup = make_setup(*a, map);
    const SampleFlight flight(setup);  // flies the nominal mission: invalid input stops here
    const Processes procs;
    std::unique_ptr<PendingFile> csv;
    std::optional<InputError> out_error;
    if (!a->kml_path.empty() && procs.root()) {
      try {
        check_output_path(a->kml_path, "--kml");
      } catch (const InputError& e) {
        out_error = e;
      }
    }
    if (!a->out_dir.empty() && procs.root() && !out_error) {
      try {
        std::error_code ec;
        fs::create_directories(a->out_dir, ec);
        if (ec || !fs::is_directory(a->out_dir))
          throw InputError(a->out_dir, "", "cannot create the output directory" + (ec ? ": " + ec.message() : std::string()));
        csv = std::make_unique<PendingFile>(fs::path(a->out_dir) / "samples.csv");
        csv->stream() << samples_csv_header(flight.bodies()) << "\n";
      } catch (const InputError& e) {
        out_error = e;
      }
    }
    if (!procs.all(!out_error)) {
      if (out_error) throw *out_error;
      throw InputError(a->out_dir.empty() ? a->kml_path : a->out_dir, "", "the first process cannot write its output");
    }
    ProgressChoice shown = a->progress;
    if (!procs.root()) shown = ProgressChoice{false, true};
    ProgressLine progress(shown, "ascendo disperse");
    const std::size_t every = std::max<std::size_t>(1, setup.samples / 100);
    // The sampled impact points of every body, kept only for --kml.
    std::vector<std::vector<GroundPoint>> impacts(a->kml_path.empty() ? 0 : flight.bodies().size());
    auto row = [&](std::size_t i, const double* rec) {
      for (std::size_t b = 0; b < impacts.size(); ++b) {
        const double lat = rec[record::kFields + 3 * b], lon = rec[record::kFields + 3 * b + 1];
        if (std::isfinite(lat) && std::isfinite(lon)) impacts[b].push_back({lat, lon});
      }
      if (csv) csv->stream() << samples_csv_row(i, rec, flight.record_length()) << "\n";
      if ((i + 1) % every == 0 || i + 1 == setup.samples) progress.show("sample %zu of %zu", i + 1, setup.samples);
    };
    const DispersionSummary s = run_dispersions(setup, flight, a->threads, row, procs.executor(a->threads));
    progress.finish();
    if (!procs.root()) return;
    const std::string text = json_text(dispersion_json(s));
    if (!a->kml_path.empty()) {
      std::vector<ImpactFootprint> footprints = impact_footprints(nlohmann::json::parse(text), "statistics");
      for (ImpactFootprint& f : footprints)
        for (std::size_t b = 0; b < impacts.size(); ++b)
          if (flight.bodies()[b].name == f.body) f.impacts = impacts[b];
      write_user_file(a->kml_path, footprint_kml_text(s.case_name + " impact footprints", setup.nominal.earth.radius_m,
                                                      footprints),
                      "KML file");
    }
    if (csv) {
      PendingFile stats(fs::path(a->out_dir) / "statistics.json");
      stats.stream() << text << "\n";
      csv->commit();
      stats.commit();
    }
    if (a->json) {
      std::cout << text << "\n";
    } else {
      print_summary(s);
      if (csv) std::printf("\n  samples.csv and statistics.json written to %s/\n", a->out_dir.c_str());
      if (!a->kml_path.empty()) std::printf("  impact footprints written to %s\n", a->kml_path.c_str());
    }
  });
}

}  // namespace ascendo::cli
