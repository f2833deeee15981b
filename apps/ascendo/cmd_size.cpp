// `ascendo size`: optimal stage masses for an ideal Delta-V (the paper's Section 4),
// then thrust, mass flow and burn time from T/W. Prints a table, JSON, or the
// [vehicle] section of a case file.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/io/sizing_json.hpp"
#include "ascendo/io/vehicle_toml.hpp"
#include "ascendo/vehicle/staging.hpp"
#include "cli_input.hpp"
#include "commands.hpp"
#include "report.hpp"

namespace ascendo::cli {

namespace {

constexpr const char* kWhere = "ascendo size";
// Stages accepted by --stages and by the lists (the paper's rocket has three).
constexpr int kMaxStages = 20;

struct SizeOptions {
  double delta_v_mps = 9700.0;                  // paper, Section 4
  double payload_kg = 200.0;
  std::vector<double> sigma{0.1};               // one value: every stage
  std::vector<double> ve_mps{2160.0};
  std::vector<double> isp_s;
  std::vector<double> thrust_to_weight{1.3, 0.9, 1.1};
  double g0_mps2 = kG0_mps2;
  double diameter_m = 2.0;
  std::size_t stage_count = 0;                  // 0: from the lists
  // The lists as typed (comma-separated), read by number_list.
  std::string sigma_text = "0.1", ve_text = "2160.0", isp_text, tw_text = "1.3,0.9,1.1";
  bool json = false, toml = false;
  // Which options the user gave (CLI11 counts).
  bool sigma_given = false, ve_given = false, isp_given = false, tw_given = false, stages_given = false;
};

std::string list_text(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + round_trip_text(v[i]);
  return s;
}

// The number of stages the lists describe; every list of length > 1 must have it.
std::size_t stage_count(const SizeOptions& o) {
  std::optional<std::size_t> n;
  const char* n_from = "";
  if (o.stages_given) {
    if (o.stage_count == 0) throw InputError(kWhere, "--stages", "must be at least 1, got 0");
    n = o.stage_count;
    n_from = "--stages";
  }
  struct Entry { const char* name; const std::vector<double>* v; bool given; };
  const Entry lists[] = {{"--sigma", &o.sigma, o.sigma_given},
                         {o.isp_given ? "--isp" : "--ve", o.isp_given ? &o.isp_s : &o.ve_mps, o.isp_given || o.ve_given},
                         {"--tw", &o.thrust_to_weight, o.tw_given}};
  for (const Entry& e : lists) {
    if (!e.given || e.v->size() <= 1) continue;
    if (n && *n != e.v->size()) {
      throw InputError(kWhere, e.name, "has " + std::to_string(e.v->size()) + " values but " + n_from + " implies " +
                                           std::to_string(*n) + " stages");
    }
    n = e.v->size();
    n_from = e.name;
  }
  const std::size_t count = n.value_or(3);  // the paper's three stages
  if (count > static_cast<std::size_t>(kMaxStages))
    throw InputError(kWhere, n_from,
                     "gives " + std::to_string(count) + " stages, more than " + std::to_string(kMaxStages));
  for (const Entry& e : lists) {
    if (e.given || e.v->size() <= 1 || e.v->size() == count) continue;
    throw InputError(kWhere, e.name, "the default (" + list_text(*e.v) + ") is for " + std::to_string(e.v->size()) +
                                         " stages but the vehicle has " + std::to_string(count) + ": give " + e.name +
                                         " explicitly");
  }
  return count;
}

double pick(const std::vector<double>& v, std::size_t k, const char* option) {
  if (v.empty()) throw InputError(kWhere, option, "needs at least one value");
  return v.size() == 1 ? v[0] : v[k];
}

// The CLI option that sets a library field, so that errors name what the user typed.
std::string option_for(const std::string& key, const SizeOptions& o) {
  struct Map { const char* field; const char* option; };
  static const Map map[] = {{"delta_v_mps", "--dv"},      {"payload_kg", "--payload"},
                            {"structural_ratio", "--sigma"}, {"thrust_to_weight", "--tw"},
                            {"g0_mps2", "--g0"},          {"stages", "--stages"}};
  if (key.find("exhaust_velocity_mps") != std::string::npos) return o.isp_given ? "--isp" : "--ve";
  for (const Map& m : map)
    if (key.find(m.field) != std::string::npos) return m.option;
  return key;
}

void print_table(const StagingResult& r, const PropulsionSizing& p) {
  std::printf("Optimal staging (Lagrange multiplier), ideal Delta-V %.3f m/s, payload %.3f kg\n",
              r.requested_delta_v_mps, r.payload_kg);
  std::printf("T/W at ignition with g0 = %.5f m/s^2\n\n", p.g0_mps2);
  std::printf("%-5s %8s %6s %14s %13s %14s %10s %5s %12s %10s %9s\n", "stage", "ve m/s", "sigma", "propellant kg",
              "structure kg", "total kg", "dV m/s", "T/W", "thrust N", "mdot kg/s", "burn s");
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    const auto& s = r.stages[k];
    const auto& q = p.stages[k];
    std::printf("%-5zu %8.2f %6.4f %14.2f %13.2f %14.2f %10.2f %5.2f %12.1f %10.3f %9.2f\n", k + 1,
                s.exhaust_velocity_mps, s.structural_ratio, s.propellant_kg, s.structure_kg, s.total_kg, s.delta_v_mps,
                q.thrust_to_weight, q.thrust_N, q.mdot_kgps, q.burn_time_s);
  }
  std::printf("%-5s %8s %6s %14.2f %13.2f %14.2f\n", "pay", "", "", 0.0, r.payload_kg, r.payload_kg);
  std::printf("\nlift-off mass            %.3f kg\n", r.liftoff_mass_kg);
  std::printf("Delta-V of these masses  %.6f m/s\n", r.delta_v_mps);
  std::printf("Lagrange multiplier mu   %.9e s/m (d ln m0 / d dV)\n", r.lagrange_multiplier_spm);
}

void run_size(const SizeOptions& o) {
  const std::size_t n = stage_count(o);
  StagingRequest req;
  req.delta_v_mps = o.delta_v_mps;
  req.payload_kg = o.payload_kg;
  if (!(o.g0_mps2 > 0.0) || !std::isfinite(o.g0_mps2))
    throw InputError(kWhere, "--g0", "must be a positive finite number (m/s^2), got " + round_trip_text(o.g0_mps2));
  if (!(o.diameter_m > 0.0) || !std::isfinite(o.diameter_m))
    throw InputError(kWhere, "--diameter",
                     "must be a positive finite number (m), got " + round_trip_text(o.diameter_m));
  std::vector<double> tw;
  for (std::size_t k = 0; k < n; ++k) {
    const double ve = o.isp_given ? pick(o.isp_s, k, "--isp") * o.g0_mps2 : pick(o.ve_mps, k, "--ve");
    req.stages.push_back({ve, pick(o.sigma, k, "--sigma")});
    tw.push_back(pick(o.thrust_to_weight, k, "--tw"));
  }
  StagingResult r;
  PropulsionSizing p;
  try {
    r = size_stages(req);
    p = size_propulsion(r.vehicle(), tw, o.g0_mps2);
  } catch (const InputError& e) {
    throw InputError(kWhere, option_for(e.key(), o), e.key() + ": " + e.problem());
  }
  if (o.json) std::printf("%s\n", json_text(sizing_json(r, p, o.diameter_m)).c_str());
  else if (o.toml) std::fputs(vehicle_toml(r, p, o.diameter_m).c_str(), stdout);
  else print_table(r, p);
}

}  // namespace

void add_size_command(CLI::App& app) {
  auto opts = std::make_shared<SizeOptions>();
  auto* cmd = app.add_subcommand("size", "Optimal stage masses for an ideal Delta-V, then thrust, mdot and burn time "
                                         "from T/W (defaults: the paper's Section 4)");
  cmd->add_option("--dv", opts->delta_v_mps, "Ideal Delta-V of the stack, m/s")
      ->capture_default_str()->check(decimal_number());
  cmd->add_option("--payload", opts->payload_kg, "Payload mass, kg")->capture_default_str()->check(decimal_number());
  // Lists are taken as text and split by number_list, which refuses an empty
  // item (CLI11's own delimiter drops it silently).
  auto* sigma = cmd->add_option("--sigma", opts->sigma_text, "Structural ratio(s) m_s/(m_s+m_p), comma-separated; "
                                                             "one value applies to every stage")
                    ->type_name("LIST")->capture_default_str();
  auto* ve = cmd->add_option("--ve", opts->ve_text, "Exhaust velocity(ies), m/s, comma-separated; one value "
                                                    "applies to every stage")
                 ->type_name("LIST")->capture_default_str();
  auto* isp = cmd->add_option("--isp", opts->isp_text, "Specific impulse(s), s (ve = Isp g0), instead of --ve")
                  ->type_name("LIST");
  isp->excludes(ve);
  auto* tw = cmd->add_option("--tw", opts->tw_text, "Thrust-to-weight ratio(s) at ignition, comma-separated")
                 ->type_name("LIST")->capture_default_str();
  cmd->add_option("--g0", opts->g0_mps2, "Gravity for weights (T/W) and for Isp -> ve, m/s^2")
      ->capture_default_str()->check(decimal_number());
  auto* stages = cmd->add_option("--stages", opts->stage_count, "Number of stages, 1 to " + std::to_string(kMaxStages) +
                                                                    " (default: from the lists, else 3)")
                     ->check(integer_in(0, kMaxStages));
  cmd->add_option("--diameter", opts->diameter_m, "Vehicle diameter for --toml, m")
      ->capture_default_str()->check(decimal_number());
  auto* json = cmd->add_flag("--json", opts->json, "Print one JSON document");
  auto* toml = cmd->add_flag("--toml", opts->toml, "Print the [vehicle] section of a case file");
  json->excludes(toml);
  cmd->callback([opts, sigma, ve, isp, tw, stages] {
    opts->sigma_given = sigma->count() > 0;
    opts->ve_given = ve->count() > 0;
    opts->isp_given = isp->count() > 0;
    opts->tw_given = tw->count() > 0;
    opts->stages_given = stages->count() > 0;
    opts->sigma = number_list(opts->sigma_text, "--sigma");
    opts->ve_mps = number_list(opts->ve_text, "--ve");
    if (opts->isp_given) opts->isp_s = number_list(opts->isp_text, "--isp");
    opts->thrust_to_weight = number_list(opts->tw_text, "--tw");
    run_size(*opts);
  });
}

}  // namespace ascendo::cli
