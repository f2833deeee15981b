// `ascendo models`: prints the physical constants, or tabulates the atmosphere and
// drag models of a case (the data behind the paper's Figures 1 and 4).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"
#include "ascendo/environment/atmosphere.hpp"
#include "ascendo/vehicle/smooth_cd.hpp"
#include "ascendo/io/case_file.hpp"
#include "cli_input.hpp"
#include "commands.hpp"
#include "report.hpp"

namespace ascendo::cli {
namespace {

struct ModelsArgs {
  std::string table;
  std::string csv_path;
  std::string case_path;
  std::string cd_fit_path;
  double max_altitude_km = 700.0;
  double step_km = 1.0;
  double max_mach = 10.0;
  double step_mach = 0.01;
};

// Number of grid steps from 0 to `top` by `step`, with the key named in errors.
int grid_steps(double top, double step, const char* top_key, const char* step_key) {
  if (!(std::isfinite(step) && step > 0.0)) {
    throw InputError("command line", step_key, "must be positive and finite");
  }
  if (!(std::isfinite(top) && top > 0.0)) {
    throw InputError("command line", top_key, "must be positive and finite");
  }
  const double n = std::round(top / step);
  if (n > 1e6) throw InputError("command line", step_key, "gives more than 10^6 rows");
  return static_cast<int>(n);
}

// Density, pressure and temperature of ARDC 1959 and US 1976 on a geometric-altitude grid.
std::string atmosphere_table(const ModelsArgs& a) {
  const int n = grid_steps(a.max_altitude_km, a.step_km, "--max-altitude-km", "--step-km");
  const AtmosphereModel ardc = atmosphere_from_name("ardc1959");
  const AtmosphereModel us76 = atmosphere_from_name("us1976");
  std::string out =
      "# ascendo models --table atmosphere: geometric altitude grid; density, pressure and "
      "temperature of ARDC 1959 (Ardc1959) and the US Standard Atmosphere 1976 (UsStandard1976)\n"
      "altitude_km,ardc1959_density_kgpm3,us1976_density_kgpm3,ardc1959_pressure_pa,"
      "us1976_pressure_pa,ardc1959_temperature_k,us1976_temperature_k\n";
  char buf[256];
  for (int k = 0; k <= n; ++k) {
    const double z_km = std::min(k * a.step_km, a.max_altitude_km);
    const AtmosphereState<double> s1 = evaluate(ardc, z_km * 1e3);
    const AtmosphereState<double> s2 = evaluate(us76, z_km * 1e3);
    std::snprintf(buf, sizeof buf, "%.6f,%.9e,%.9e,%.9e,%.9e,%.6f,%.6f\n", z_km, s1.density_kgpm3,
                  s2.density_kgpm3, s1.pressure_Pa, s2.pressure_Pa, s1.temperature_K,
                  s2.temperature_K);
    out += buf;
  }
  return out;
}

// Cd vs Mach: the case's model (as the simulator evaluates it) on a Mach grid merged
// with the table nodes, the node flag, and the fitted smooth Cd when a fit file is given.
std::string cd_table(const ModelsArgs& a) {
  const int n = grid_steps(a.max_mach, a.step_mach, "--max-mach", "--step-mach");
  const CaseFile c = load_case_or_default(a.case_path);
  const AeroModel& aero = c.mission.vehicle.aero;
  std::vector<double> nodes;
  if (const CdTable* t = std::get_if<CdTable>(&aero.cd_model)) nodes = t->mach();
  SmoothCd smooth;
  const bool with_fit = !a.cd_fit_path.empty();
  if (with_fit) smooth = SmoothCd::from_json(a.cd_fit_path);

  // The grid and the table's nodes are both increasing: one merge, linear in
  // their lengths (a node within 1e-9 of a grid point takes its place).
  std::vector<std::pair<double, bool>> grid;
  grid.reserve(static_cast<std::size_t>(n) + 1 + nodes.size());
  std::size_t j = 0;
  const auto node_ok = [&] { return j < nodes.size() && nodes[j] <= a.max_mach; };
  for (int k = 0; k <= n; ++k) {
    const double g = std::min(k * a.step_mach, a.max_mach);
    while (node_ok() && nodes[j] < g - 1e-9) grid.emplace_back(nodes[j++], true);
    if (node_ok() && std::abs(nodes[j] - g) < 1e-9) grid.emplace_back(nodes[j++], true);
    else grid.emplace_back(g, false);
  }
  while (node_ok()) grid.emplace_back(nodes[j++], true);

  std::string out = "# ascendo models --table cd: case " +
                    (a.case_path.empty() ? std::string(default_case_name()) : a.case_path) +
                    "; cd_model is the case's Cd model as the simulator evaluates it";
  if (with_fit) out += "; cd_smooth is the fit " + a.cd_fit_path;
  out += "; node = 1 on a row of the Cd table\n";
  out += with_fit ? "mach,cd_model,node,cd_smooth\n" : "mach,cd_model,node\n";
  char buf[128];
  for (const auto& [m, is_node] : grid) {
    if (with_fit) {
      std::snprintf(buf, sizeof buf, "%.6f,%.9f,%d,%.9f\n", m, aero.cd(m), is_node ? 1 : 0, smooth(m));
    } else {
      std::snprintf(buf, sizeof buf, "%.6f,%.9f,%d\n", m, aero.cd(m), is_node ? 1 : 0);
    }
    out += buf;
  }
  return out;
}

void print_constants() {
  const EarthModel earth = EarthModel::paper();
  std::printf("Earth model (paper)\n");
  std::printf("  Re    = %.3f km\n", earth.radius_m / 1e3);
  std::printf("  mu    = %.9e m^3/s^2\n", earth.mu_m3ps2);
  std::printf("  J2    = %.8f\n", earth.j2);
  std::printf("  omega = %.9e rad/s\n", earth.omega_radps);
}

}  // namespace

void add_models_command(CLI::App& app) {
  auto a = std::make_shared<ModelsArgs>();
  auto* cmd = app.add_subcommand("models", "Print the Earth constants and model tables");
  cmd->add_option("--table", a->table,
                  "atmosphere: density/pressure/temperature of ARDC 1959 and US 1976 vs geometric "
                  "altitude; cd: Cd vs Mach of the case (with the table nodes flagged)")
      ->check(CLI::IsMember({"atmosphere", "cd"}));
  cmd->add_option("--csv", a->csv_path, "Write the table to this file instead of stdout");
  cmd->add_option("--case", a->case_path, "Case file for --table cd (default: the embedded paper case)");
  cmd->add_option("--cd-fit", a->cd_fit_path,
                  "Smooth Cd fit (JSON written by `ascendo fit`, e.g. data/fits/cd_paper.json) to "
                  "tabulate beside the case's Cd");
  cmd->add_option("--max-altitude-km", a->max_altitude_km, "Top of the altitude grid, km (default 700)")
      ->check(decimal_number());
  cmd->add_option("--step-km", a->step_km, "Altitude step, km (default 1)")
      ->check(decimal_number());
  cmd->add_option("--max-mach", a->max_mach, "Top of the Mach grid (default 10)")
      ->check(decimal_number());
  cmd->add_option("--step-mach", a->step_mach, "Mach step (default 0.01)")
      ->check(decimal_number());
  cmd->callback([a] {
    if (a->table.empty()) {
      if (!a->csv_path.empty()) throw InputError("command line", "--csv", "needs --table");
      print_constants();
      return;
    }
    const std::string text = a->table == "atmosphere" ? atmosphere_table(*a) : cd_table(*a);
    if (a->csv_path.empty()) {
      std::cout << text;
      return;
    }
    write_user_file(a->csv_path, text, "table file (--csv)");
  });
}

}  // namespace ascendo::cli
