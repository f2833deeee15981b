// `ascendo payload-map`: the maximum payload over a grid of circular orbits
// (opt/payload_map.hpp), printed as a table or JSON, with a CSV file.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/io/optimiser_fits.hpp"
#include "ascendo/io/payload_map_report.hpp"
#include "ascendo/opt/payload_map.hpp"
#include "cli_input.hpp"
#include "commands.hpp"
#include "help_text.hpp"
#include "progress.hpp"
#include "report.hpp"

namespace ascendo::cli {
namespace {

struct PayloadMapArgs {
  std::string case_path, altitudes, inclinations, csv_dir, fits_dir, steer_from = "kick", hessian = "exact";
  ProgramForm form;
  int segments = 20, max_iterations = 500;
  double max_q_kpa = 0.0, max_aoa_deg = 0.0;
  bool json = false, cold = false, no_secant = false;
  ProgressChoice progress;
};

// A:B:STEP in km.
std::vector<double> altitudes_of(const std::string& text) {
  const char* key = "--altitudes-km";
  const std::size_t p1 = text.find(':'), p2 = p1 == std::string::npos ? p1 : text.find(':', p1 + 1);
  if (p2 == std::string::npos || text.find(':', p2 + 1) != std::string::npos)
    throw InputError("command line", key, "expected A:B:STEP in km, got '" + text + "'");
  return opt::altitude_range(number_value(text.substr(0, p1), key), number_value(text.substr(p1 + 1, p2 - p1 - 1), key),
                             number_value(text.substr(p2 + 1), key), "command line", key);
}

// The library's field names as the options that set them.
[[noreturn]] void rethrow_as_option(const InputError& e) {
  static const std::pair<const char*, const char*> kFields[] = {
      {"circular_altitude", "--altitudes-km"}, {"altitudes_km", "--altitudes-km"},
      {"inclinations_deg", "--inclinations-deg"}, {"inclination", "--inclinations-deg"},
      {"points", "--altitudes-km and --inclinations-deg"}, {"segments_per_burn", "--segments"},
      {"max_dynamic_pressure_pa", "--max-q-kpa"}, {"max_angle_of_attack_deg", "--max-aoa-deg"}};
  for (const auto& [field, option] : kFields)
    if (e.key().rfind(field, 0) == 0) throw InputError("command line", option, e.problem());
  throw e;
}

opt::PayloadMapRequest make_request(const PayloadMapArgs& a, const CaseFile& c) {
  opt::PayloadMapRequest rq;
  rq.altitudes_km = altitudes_of(a.altitudes);
  if (!a.inclinations.empty()) rq.inclinations_deg = number_list(a.inclinations, "--inclinations-deg");
  rq.warm_start = !a.cold;
  rq.secant_predictor = !a.no_secant;
  opt::OptimizeRequest& b = rq.base;
  if (a.hessian == "lbfgs") b.solver.hessian = opt::HessianMode::kLimitedMemory;
  else if (a.hessian != "exact") throw InputError("command line", "--hessian", "expected exact or lbfgs, got '" + a.hessian + "'");
  set_program_form(a.form, b.solver, b.program);
  b.solver.max_iterations = a.max_iterations;
  b.program.steer_from = opt::steer_from_string(a.steer_from, "command line", "--steer-from");
  b.program.segments_per_burn = a.segments;
  b.limits.max_dynamic_pressure_pa = a.max_q_kpa * 1e3;
  b.limits.max_angle_of_attack_deg = a.max_aoa_deg;
  b.sim = c.sim;
  try {
    rq.validate(c.mission);
  } catch (const InputError& e) {
    if (e.file() == "command line") throw;
    rethrow_as_option(e);
  }
  return rq;
}

std::string status_word(const opt::PayloadMapPoint& p) { return p.payload_kg ? "solved" : p.status; }

void run(const PayloadMapArgs& a) {
  const CaseFile c = load_case_or_default(a.case_path);
  opt::PayloadMapRequest rq = make_request(a, c);
  FitSearch search;
  search.fits_dir = a.fits_dir;
  rq.base.models = optimiser_models(c.mission, search);
  const std::size_t total = rq.altitudes_km.size() * std::max<std::size_t>(1, rq.inclinations_deg.size());
  ProgressLine progress(a.progress, "ascendo payload-map");
  std::size_t done = 0;
  const opt::PayloadMap map = opt::payload_map(c.mission, rq, [&](const opt::PayloadMapPoint& p) {
    ++done;
    progress.show("point %zu of %zu: %g km, %s, %d iterations", done, total, p.altitude_km,
                  p.payload_kg ? (number_text(*p.payload_kg) + " kg").c_str() : p.status.c_str(), p.iterations);
  });
  progress.finish();
  if (!a.csv_dir.empty()) write_files_atomically(a.csv_dir, {payload_map_csv(map, c.mission.earth)});
  if (a.json) {
    std::cout << json_text(payload_map_json(c.mission.name, rq, map, c.mission.earth)) << "\n";
  } else {
    std::printf("%s: maximum payload to circular orbits (%s starts)\n", c.mission.name.c_str(),
                rq.warm_start ? "warm" : "cold");
    std::printf("  %10s %10s %12s %6s %8s  %s\n", "alt_km", "incl_deg", "payload_kg", "iter", "solve_s", "status");
    const nlohmann::json j = payload_map_json(c.mission.name, rq, map, c.mission.earth);
    for (std::size_t k = 0; k < map.points.size(); ++k) {
      const opt::PayloadMapPoint& p = map.points[k];
      const nlohmann::json& ji = j["points"][k]["inclination_deg"];
      std::printf("  %10s %10s %12s %6d %8.3f  %s\n", number_text(p.altitude_km).c_str(),
                  ji.is_null() ? "-" : number_text(ji.get<double>(), 5).c_str(),
                  p.payload_kg ? number_text(*p.payload_kg).c_str() : "-", p.iterations, p.solve_s,
                  status_word(p).c_str());
    }
    for (const opt::PayloadMapPoint& p : map.points)
      if (!p.message.empty()) std::printf("  %s km: %s\n", number_text(p.altitude_km).c_str(), p.message.c_str());
    if (!a.csv_dir.empty()) std::printf("  written to %s/payload_map.csv\n", a.csv_dir.c_str());
  }
  std::size_t failed = 0;
  for (const opt::PayloadMapPoint& p : map.points) failed += p.payload_kg ? 0 : 1;
  if (failed > 0)
    throw SolveError(std::to_string(failed) + " of " + std::to_string(map.points.size()) +
                     " points have no verified payload (their status is in the output)");
}

}  // namespace

void add_payload_map_command(CLI::App& app) {
  auto a = std::make_shared<PayloadMapArgs>();
  auto* cmd = app.add_subcommand("payload-map", "Maximum payload over circular orbits (altitude x inclination), "
                                                "warm-started along the sweep, every point verified by a CVODE re-flight");
  cmd->add_option("case", a->case_path, "Case file (TOML); default: the embedded paper case");
  cmd->add_option("--altitudes-km", a->altitudes, "A:B:STEP circular altitudes in km (A <= B, STEP > 0, at most " +
                                                      std::to_string(opt::PayloadMapRequest::kMaxPoints) + " points)")
      ->required();
  cmd->add_option("--inclinations-deg", a->inclinations, "A,B,C target inclinations in degrees, one curve each (the "
                  "ascent may yaw); default: the plane of the case's launch azimuth");
  cmd->add_flag("--json", a->json, "Print one JSON document on stdout");
  cmd->add_option("--csv", a->csv_dir, "Write payload_map.csv into this directory");
  cmd->add_flag("--cold", a->cold, "Solve every point from the simulated guess, as a lone `ascendo optimize` would "
                "(no warm start from the neighbouring point)");
  cmd->add_flag("--no-secant", a->no_secant, "Start each warm point from its neighbour's solution alone, not from the "
                "last two solutions extrapolated to its altitude");
  cmd->add_option("--segments", a->segments, "Collocation segments per burn (default 20)")->check(integer_in(-1000000000, 1000000000));
  cmd->add_option("--hessian", a->hessian, "exact | lbfgs (default exact)");
  add_program_form_options(cmd, a->form);
  cmd->add_option("--steer-from", a->steer_from, "kick | liftoff (default kick)");
  cmd->add_option("--max-iterations", a->max_iterations, "Ipopt iteration limit per solve (default 500)")
      ->check(integer_in(0, 100000));
  cmd->add_option("--max-q-kpa", a->max_q_kpa, "Dynamic pressure limit in every burn and coast [kPa]")->check(decimal_number());
  cmd->add_option("--max-aoa-deg", a->max_aoa_deg, "Angle-of-attack bound in every burn [deg]")->check(decimal_number());
  cmd->add_option("--fits", a->fits_dir, "Directory searched first for the smooth model fits (as optimize)");
  add_progress_options(cmd, a->progress);
  cmd->footer(kPayloadMapHelp);
  cmd->callback([a] { run(*a); });
}

}  // namespace ascendo::cli
