// TOML case-file reader with strict key checking.
#include "ascendo/io/case_file.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <variant>
#include <sstream>

#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/core/files.hpp"
#include "ascendo/io/case_keys.hpp"
#include "ascendo/io/oem.hpp"
#include "ascendo/io/table_csv.hpp"
#include "io/toml_limits.hpp"
#include "io/embedded_data.hpp"

namespace ascendo {
namespace {

// A view of one TOML table that remembers its dotted path and its section of the
// key table (case_keys(): "vehicle.stages" for the table at "vehicle.stages[1]").
class Table {
 public:
  Table(const toml::table& t, std::string path, const std::string& file)
      : t_(t), path_(std::move(path)), section_(path_), file_(file) {}
  Table(const toml::table& t, std::string path, std::string section, const std::string& file)
      : t_(t), path_(std::move(path)), section_(std::move(section)), file_(file) {}

  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  // Rejects every key that has no row of this section in the key table.
  void allow_known_keys() const {
    for (const auto& [k, v] : t_) {
      const std::string name(k.str());
      if (!find_case_key(section_, name)) {
        std::set<std::string> ok;
        for (const CaseKey& row : case_keys())
          if (row.section == section_) ok.insert(row.name);
        std::string list;
        for (const auto& a : ok) list += (list.empty() ? "" : ", ") + a;
        throw InputError(file_, key(name), "unknown key (allowed here: " + list + "; see docs/case-file.md)");
      }
    }
  }

  // The row of `k` in this section (an index suffix, "coast_before_s[2]", is dropped).
  const CaseKey& row(const std::string& k) const {
    const CaseKey* r = find_case_key(section_, k.substr(0, k.find('[')));
    ASCENDO_CHECK(r != nullptr, "a key the reader reads has no row in the key table");
    return *r;
  }
  // The key's default from the key table.
  double default_number(const char* k) const {
    const CaseKey& r = row(k);
    ASCENDO_CHECK(r.default_number.has_value(), "a key read with its default has none in the key table");
    return *r.default_number;
  }
  double number_or(const char* k) const { return number_or(k, default_number(k)); }
  long integer_or(const char* k) const { return integer_or(k, static_cast<long>(default_number(k))); }

  bool has(const char* k) const { return t_.contains(k); }

  double number(const char* k) const {
    const toml::node* n = t_.get(k);
    if (!n) throw InputError(file_, key(k), "missing required key");
    return as_number(*n, key(k));
  }
  double number_or(const char* k, double def) const {
    const toml::node* n = t_.get(k);
    return n ? as_number(*n, key(k)) : def;
  }
  long integer_or(const char* k, long def) const {
    const toml::node* n = t_.get(k);
    if (!n) return def;
    if (auto v = n->value_exact<int64_t>()) return static_cast<long>(*v);
    throw InputError(file_, key(k), "expected an integer, found " + type_name(*n));
  }
  bool boolean_or(const char* k, bool def) const {
    const toml::node* n = t_.get(k);
    if (!n) return def;
    if (auto v = n->value_exact<bool>()) return *v;
    throw InputError(file_, key(k), "expected true or false, found " + type_name(*n));
  }
  std::string string(const char* k) const {
    const toml::node* n = t_.get(k);
    if (!n) throw InputError(file_, key(k), "missing required key");
    if (auto v = n->value_exact<std::string>()) return *v;
    throw InputError(file_, key(k), "expected a string, found " + type_name(*n));
  }
  std::string string_or(const char* k, const std::string& def) const {
    return t_.contains(k) ? string(k) : def;
  }
  Table table(const char* k) const {
    const toml::node* n = t_.get(k);
    if (!n) throw InputError(file_, key(k), "missing required table");
    if (!n->is_table()) throw InputError(file_, key(k), "expected a table, found " + type_name(*n));
    return Table(*n->as_table(), key(k), file_);
  }
  std::vector<double> numbers(const char* k) const {
    const toml::node* n = t_.get(k);
    if (!n) throw InputError(file_, key(k), "missing required key");
    const toml::array* a = n->as_array();
    if (!a) throw InputError(file_, key(k), "expected an array of numbers, found " + type_name(*n));
    std::vector<double> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      out.push_back(as_number(*a->get(i), key(k) + "[" + std::to_string(i) + "]"));
    }
    return out;
  }
  const toml::array* array_of_tables(const char* k) const {
    const toml::node* n = t_.get(k);
    if (!n) throw InputError(file_, key(k), "missing required array of tables ([[" + key(k) + "]])");
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) {
      throw InputError(file_, key(k), "expected an array of tables ([[" + key(k) + "]])");
    }
    return a;
  }
  const std::string& file() const { return file_; }

 private:
  double as_number(const toml::node& n, const std::string& k) const {
    double v;
    if (auto d = n.value_exact<double>()) {
      v = *d;
    } else if (auto i = n.value_exact<int64_t>()) {
      v = static_cast<double>(*i);
    } else {
      throw InputError(file_, k, "expected a number, found " + type_name(n));
    }
    if (!std::isfinite(v)) throw InputError(file_, k, "must be finite");
    return v;
  }
  static std::string type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a number";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::table: return "a table";
      case toml::node_type::array: return "an array";
      default: return "a date/time";
    }
  }
  const toml::table& t_;
  std::string path_;
  std::string section_;
  const std::string& file_;
};

// The range of a key as its row in the key table gives it (docs/case-file.md).
void need_range(const Table& t, const std::string& k, double v) {
  const CaseKey& r = t.row(k);
  if (!r.in_range(v)) {
    throw InputError(t.file(), t.key(k), "must lie in " + r.range_text() + (r.unit.empty() ? "" : " " + r.unit) +
                                             ", got " + number_text(v));
  }
}

// The key's value, or its default when absent, within its range.
double ranged_number_or(const Table& t, const char* k) {
  const double v = t.number_or(k);
  need_range(t, k, v);
  return v;
}

void need_positive(const Table& t, const char* k, double v) {
  if (!(v > 0.0)) throw InputError(t.file(), t.key(k), "must be positive, got " + number_text(v));
}

// The physical range of a key (docs/reliability.md lists them): wide enough for
// any launcher, narrow enough that nothing derived from it overflows.
void need_range(const Table& t, const char* k, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi)) {
    throw InputError(t.file(), t.key(k), "must lie in [" + number_text(lo) + ", " + number_text(hi) + "]" + (*unit ? " " : "") + unit +
                                             ", got " + number_text(v));
  }
}

// A duration that the simulator turns into a flight segment: 0, or at least
// Vehicle::kMinGapS (1 ms; a subnormal segment stops the integrator).
void need_duration(const Table& t, const char* k, double v, double hi) {
  if (v == 0.0) return;
  if (!(std::fabs(v) >= Vehicle::kMinGapS && std::fabs(v) <= hi)) {
    throw InputError(t.file(), t.key(k), "must be 0 or lie between " + number_text(Vehicle::kMinGapS) + " and " + number_text(hi) +
                                             " s in magnitude, got " + number_text(v));
  }
}

// The thrust a motor's keys imply (ve x propellant / burn time) stays below this
// (docs/reliability.md); the keys' own ranges are in the key table.
constexpr double kMaxThrustN = Vehicle::kMaxThrustN;

std::string join_path(const std::string& dir, const std::string& rel) {
  if (rel.empty() || rel[0] == '/' || dir.empty()) return rel;
  return dir + "/" + rel;
}

// Normalises "a/b/../c" to "a/c" for lookups in the embedded data.
std::string normalise(const std::string& p) {
  std::vector<std::string> parts;
  std::stringstream ss(p);
  std::string part;
  while (std::getline(ss, part, '/')) {
    if (part.empty() || part == ".") continue;
    if (part == ".." && !parts.empty() && parts.back() != "..") {
      parts.pop_back();
    } else {
      parts.push_back(part);
    }
  }
  std::string out;
  for (const auto& s : parts) out += (out.empty() ? "" : "/") + s;
  return out;
}

CdTable read_cd_table(const Table& t, const char* k, const std::string& base_dir, bool embedded) {
  const std::string rel = t.string(k);
  const std::string path = join_path(base_dir, rel);
  if (embedded) {
    if (const std::string* text = detail::embedded_file(normalise(path))) {
      std::istringstream in(*text);
      return CdTable::from_csv_stream(in, "<embedded>/" + normalise(path));
    }
  }
  std::istringstream in(read_user_file(path, "Cd table"));
  return CdTable::from_csv_stream(in, path);
}

// toml++'s descriptions quote what it saw ("expected '=', saw ':'"); a case or
// vehicle file may be something else entirely (a password file), so the bytes it
// saw are dropped and longer quoted text is replaced. Grammar tokens the parser
// expected ("'='") are one or two characters and stay.
std::string toml_problem(std::string_view description) {
  std::string d(description);
  const std::size_t saw = d.find(", saw ");
  if (saw != std::string::npos) d.erase(saw);
  std::string out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] == '\'') {
      const std::size_t close = d.find('\'', i + 1);
      if (close != std::string::npos && close - i - 1 > 2) {
        out += "(text omitted)";
        i = close;
        continue;
      }
    }
    out += d[i];
  }
  return out;
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  detail::check_toml_limits(text, source);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << "line " << e.source().begin.line << ", column " << e.source().begin.column;
    throw InputError(source, msg.str(), "TOML syntax error: " + toml_problem(e.description()));
  }
}

// One [[dispersions.parameters]] table; the checks against the vehicle follow in
// validate_dispersions.
DispersedParameter read_dispersed_parameter(const Table& s) {
  DispersedParameter p;
  const std::string q = s.string("quantity");
  bool known = false;
  for (int k = 0; k <= static_cast<int>(DispersedQuantity::kPitchBias); ++k) {
    if (q == to_string(static_cast<DispersedQuantity>(k))) {
      p.quantity = static_cast<DispersedQuantity>(k);
      known = true;
    }
  }
  if (!known) throw InputError(s.file(), s.key("quantity"), "must be " + s.row("quantity").range_text() + ", got \"" + q + "\"");
  for (const char* k : {"stage", "booster"}) {
    const long v = s.integer_or(k, 0);
    if (s.has(k)) need_range(s, k, static_cast<double>(v));
    (std::string(k) == "stage" ? p.stage : p.booster) = static_cast<int>(v);
  }
  const std::string d = s.string_or("distribution", "normal");
  Distribution& dist = p.distribution;
  if (d == "normal") dist.kind = DistributionKind::kNormal;
  else if (d == "uniform") dist.kind = DistributionKind::kUniform;
  else if (d == "truncated_normal") dist.kind = DistributionKind::kTruncatedNormal;
  else throw InputError(s.file(), s.key("distribution"), "must be " + s.row("distribution").range_text() + ", got \"" + d + "\"");
  const bool normal = dist.kind != DistributionKind::kUniform, bounded = dist.kind != DistributionKind::kNormal;
  const struct {
    const char* key;
    bool wanted;
    double& value;
  } fields[] = {{"sigma", normal, dist.sigma}, {"lower", bounded, dist.lower}, {"upper", bounded, dist.upper}};
  for (const auto& f : fields) {
    if (!f.wanted && s.has(f.key))
      throw InputError(s.file(), s.key(f.key), "is not used by the " + d + " distribution");
    if (!f.wanted) continue;
    f.value = s.number(f.key);
    need_range(s, f.key, f.value);
  }
  const bool cd = p.quantity == DispersedQuantity::kCdScale, profile = p.quantity == DispersedQuantity::kDensityProfile;
  for (const char* k : {"mach_min", "mach_max", "altitudes_km", "correlation_km"}) {
    const bool wanted = k[0] == 'm' ? cd : profile;
    if (s.has(k) && !wanted)
      throw InputError(s.file(), s.key(k), std::string("belongs to ") + (k[0] == 'm' ? "cd_scale" : "density_profile") +
                                               ", not to " + q);
  }
  if (cd) {
    p.mach_min = s.number_or("mach_min", 0.0);
    if (s.has("mach_min")) need_range(s, "mach_min", p.mach_min);
    if (s.has("mach_max")) {
      p.mach_max = s.number("mach_max");
      need_range(s, "mach_max", p.mach_max);
    }
  }
  if (profile) {
    p.altitudes_km = s.numbers("altitudes_km");
    if (s.has("correlation_km")) {
      p.correlation_km = s.number("correlation_km");
      need_range(s, "correlation_km", p.correlation_km);
    }
  }
  return p;
}

// The [dispersions] table of `root`, checked against the mission.
std::vector<DispersedParameter> read_dispersions(const Table& root, const Mission& m, const std::string& source) {
  std::vector<DispersedParameter> out;
  const Table t = root.table("dispersions");
  t.allow_known_keys();
  if (t.has("parameters")) {
    const toml::array* params = t.array_of_tables("parameters");
    for (std::size_t i = 0; i < params->size(); ++i) {
      const Table s(*params->get(i)->as_table(), "dispersions.parameters[" + std::to_string(i) + "]",
                    "dispersions.parameters", source);
      s.allow_known_keys();
      out.push_back(read_dispersed_parameter(s));
    }
  }
  validate_dispersions(out, m, source);
  return out;
}

CaseFile build(const toml::table& doc, const std::string& source, const std::string& base_dir,
               bool embedded) {
  const Table root(doc, "", source);
  root.allow_known_keys();
  if (root.has("format")) {
    const std::string format = root.string("format");
    if (format != kCaseFormat) {
      throw InputError(source, "format", "unsupported case format \"" + format + "\" (this version of ascendo reads \"" +
                                            kCaseFormat + "\")");
    }
  }
  CaseFile c;
  Mission& m = c.mission;
  m.source = source;

  if (root.has("case")) {
    const Table t = root.table("case");
    t.allow_known_keys();
    m.name = t.string_or("name", "");
  }
  m.earth = EarthModel::paper();  // the case format's default: the keys of [earth] override it
  if (root.has("earth")) {
    const Table t = root.table("earth");
    t.allow_known_keys();
    const std::string shape = t.string_or("shape", "sphere");
    if (shape == "wgs84") {
      // The ellipsoid comes with its own constants: none of them can be given beside it.
      for (const char* k : {"radius_m", "mu_m3ps2", "j2", "omega_radps"})
        if (t.has(k)) throw InputError(source, t.key(k), "is fixed by earth.shape = \"wgs84\" (WGS 84 constants); remove it");
      m.earth = EarthModel::wgs84();
    } else if (shape == "sphere") {
      m.earth.radius_m = ranged_number_or(t, "radius_m");
      m.earth.mu_m3ps2 = ranged_number_or(t, "mu_m3ps2");
      m.earth.j2 = ranged_number_or(t, "j2");
      m.earth.omega_radps = ranged_number_or(t, "omega_radps");
    } else {
      throw InputError(source, t.key("shape"), "unknown shape \"" + shape + "\" (expected \"sphere\" or \"wgs84\")");
    }
    if (!m.earth.is_valid()) throw InputError(source, "earth", "constants out of physical range");
  }
  {
    const Table t = root.table("site");
    t.allow_known_keys();
    m.site.latitude_deg = t.number("latitude_deg");
    m.site.longitude_deg = t.number("longitude_deg");
    need_range(t, "latitude_deg", m.site.latitude_deg);
    need_range(t, "longitude_deg", m.site.longitude_deg);
    m.site.height_m = ranged_number_or(t, "height_m");
  }
  {
    const Table t = root.table("flight");
    t.allow_known_keys();
    m.azimuth_deg = t.number("azimuth_deg");
    need_range(t, "azimuth_deg", m.azimuth_deg);
    if (t.has("launch_epoch_utc")) {
      set_launch_epoch(c, parse_utc_epoch(t.string("launch_epoch_utc"), source, t.key("launch_epoch_utc")), source,
                       t.key("launch_epoch_utc"));
    }
    if (t.has("pitch_table")) {
      try {
        m.steering_table = read_steering_table(join_path(base_dir, t.string("pitch_table")));
      } catch (const InputError& e) {
        if (e.file() == source) throw;
        throw InputError(source, "flight.pitch_table", e.what());
      }
      m.steering_table->after_end =
          table_end_from_string(t.string_or("pitch_table_end", "hold"), source, t.key("pitch_table_end"));
    } else if (t.has("pitch_table_end")) {
      throw InputError(source, t.key("pitch_table_end"), "only with flight.pitch_table");
    }
  }
  if (root.has("pitch_program")) {
    const Table t = root.table("pitch_program");
    t.allow_known_keys();
    m.pitch.initial_speed_mps = t.number_or("initial_speed_mps");
    m.pitch.initial_flight_angle_deg = t.number_or("initial_flight_angle_deg");
    m.pitch.rise_duration_s = ranged_number_or(t, "rise_duration_s");
    m.pitch.kick_angle_deg = t.number_or("kick_angle_deg");
    m.pitch.kick_duration_s = ranged_number_or(t, "kick_duration_s");
    need_duration(t, "rise_duration_s", m.pitch.rise_duration_s, 1e4);
    need_duration(t, "kick_duration_s", m.pitch.kick_duration_s, 1e4);
  }
  if (root.has("staging")) {
    const Table t = root.table("staging");
    t.allow_known_keys();
    m.staging.separation_offset_s = ranged_number_or(t, "separation_offset_s");
    need_duration(t, "separation_offset_s", m.staging.separation_offset_s, 1e4);
    if (t.has("coast_before_s")) m.staging.coast_before_s = t.numbers("coast_before_s");
    for (std::size_t k = 0; k < m.staging.coast_before_s.size(); ++k) {
      const std::string key = "coast_before_s[" + std::to_string(k) + "]";
      need_range(t, key, m.staging.coast_before_s[k]);
      need_duration(t, key.c_str(), m.staging.coast_before_s[k], 1e6);
    }
  }
  if (root.has("winds")) {
    const Table t = root.table("winds");
    t.allow_known_keys();
    if (t.has("altitude_m") == t.has("file"))
      throw InputError(source, "winds", "give exactly one of altitude_m (with east_mps, north_mps) and file");
    WindProfile w;
    if (t.has("file")) {
      if (t.has("east_mps") || t.has("north_mps"))
        throw InputError(source, t.key(t.has("east_mps") ? "east_mps" : "north_mps"), "not with winds.file");
      try {
        w = read_wind_profile(join_path(base_dir, t.string("file")));
      } catch (const InputError& e) {
        throw InputError(source, "winds.file", e.what());
      }
    } else {
      w.source = source;
      w.altitude_m = t.numbers("altitude_m");
      w.east_mps = t.numbers("east_mps");
      w.north_mps = t.numbers("north_mps");
    }
    w.scale = ranged_number_or(t, "scale");
    w.rotation_deg = ranged_number_or(t, "rotation_deg");
    if (!t.has("file")) {
      try {
        w.validate();
      } catch (const InputError& e) {
        throw InputError(source, t.key(e.key()), e.problem());
      }
    }
    m.wind = std::move(w);
  }
  // The case format's default model (models.atmosphere in docs/case-file.md); the
  // library's Mission has none.
  m.atmosphere = Ardc1959{};
  if (root.has("models")) {
    const Table t = root.table("models");
    t.allow_known_keys();
    if (t.has("atmosphere") && t.has("atmosphere_fit")) {
      throw InputError(source, "models", "give at most one of atmosphere and atmosphere_fit");
    }
    if (t.has("atmosphere_fit")) {  // a smooth fit written by `ascendo fit`
      const std::string path = join_path(base_dir, t.string("atmosphere_fit"));
      try {
        m.atmosphere = SmoothAtmosphere::from_json(path);
      } catch (const InputError& e) {
        throw InputError(source, "models.atmosphere_fit", e.what());
      }
    } else {
      const std::string name = t.string_or("atmosphere", "ardc1959");
      try {
        m.atmosphere = atmosphere_from_name(name);
      } catch (const InputError& e) {
        throw InputError(source, "models.atmosphere", e.problem());
      }
    }
    // The parameters of the exponential atmosphere rho0 exp(-z/H) at temperature T,
    // each within its physical range (docs/reliability.md); the model's defaults
    // where a key is absent.
    const bool exponential = std::holds_alternative<ExponentialAtmosphere>(m.atmosphere_model());
    struct Parameter {
      const char* key;
      double value;
    } parameters[] = {{"exponential_rho0_kgpm3", t.default_number("exponential_rho0_kgpm3")},
                      {"exponential_scale_height_m", t.default_number("exponential_scale_height_m")},
                      {"exponential_temperature_K", t.default_number("exponential_temperature_K")}};
    for (Parameter& p : parameters) {
      if (!t.has(p.key)) continue;
      if (!exponential) {
        const std::string what = t.has("atmosphere_fit") ? std::string("the fit of atmosphere_fit")
                                                         : "\"" + std::string(atmosphere_name(m.atmosphere_model())) + "\"";
        throw InputError(source, t.key(p.key), "only with atmosphere = \"exponential\" (this case's atmosphere is " + what + ")");
      }
      p.value = t.number(p.key);
      need_range(t, p.key, p.value);
    }
    if (exponential) {
      m.atmosphere = ExponentialAtmosphere(parameters[0].value, parameters[1].value, parameters[2].value);
    }
  }
  {
    const Table v = root.table("vehicle");
    v.allow_known_keys();
    m.vehicle.payload_kg = v.number("payload_kg");
    if (m.vehicle.payload_kg < 0.0) throw InputError(source, "vehicle.payload_kg", "must be non-negative, got " + number_text(m.vehicle.payload_kg));
    need_range(v, "payload_kg", m.vehicle.payload_kg);
    if (v.has("diameter_m") == v.has("reference_area_m2")) {
      throw InputError(source, "vehicle", "give exactly one of diameter_m and reference_area_m2");
    }
    if (v.has("diameter_m")) {
      const double d = v.number("diameter_m");
      need_positive(v, "diameter_m", d);
      need_range(v, "diameter_m", d);
      m.vehicle.aero.reference_area_m2 = reference_area_from_diameter(d);
    } else {
      m.vehicle.aero.reference_area_m2 = v.number("reference_area_m2");
      need_positive(v, "reference_area_m2", m.vehicle.aero.reference_area_m2);
      need_range(v, "reference_area_m2", m.vehicle.aero.reference_area_m2);
    }
    m.vehicle.aero.cl = ranged_number_or(v, "cl");
    if (int(v.has("cd_table")) + int(v.has("cd_constant")) + int(v.has("cd_fit")) != 1) {
      throw InputError(source, "vehicle",
                       "give exactly one of cd_table (a CSV file), cd_fit (a fit file) and cd_constant");
    }
    try {
      if (v.has("cd_fit")) {
        m.vehicle.aero.cd_model = SmoothCd::from_json(join_path(base_dir, v.string("cd_fit")));
      } else if (v.has("cd_table")) {
        m.vehicle.aero.cd_model = read_cd_table(v, "cd_table", base_dir, embedded);
      } else {
        const double cd = v.number("cd_constant");
        need_range(v, "cd_constant", cd);
        m.vehicle.aero.cd_model = CdTable({0.0, 1.0}, {cd, cd}, source + ": vehicle.cd_constant");
      }
    } catch (const InputError& e) {
      if (e.file() == source) throw;
      throw InputError(source,
                       v.has("cd_fit") ? "vehicle.cd_fit" : v.has("cd_table") ? "vehicle.cd_table" : "vehicle.cd_constant",
                       e.what());
    }
    // The motor of a stage or of a booster: masses, exhaust velocity (or Isp), burn
    // time (or vacuum thrust per engine), the nozzle exit area of all its engines.
    const auto read_motor = [&](const Table& s, double& propellant, double& structure, double& ve, double& burn,
                                double& exit_area, int& engines) {
      propellant = s.number("propellant_kg");
      structure = s.number("structure_kg");
      if (int(s.has("exhaust_velocity_mps")) + int(s.has("isp_s")) + int(s.has("isp_vac_s")) != 1) {
        throw InputError(source, s.key("exhaust_velocity_mps"),
                         s.has("isp_vac_s") || s.has("isp_sl_s") || s.has("nozzle_exit_area_m2")
                             ? "give exactly one of exhaust_velocity_mps, isp_s and isp_vac_s"
                             : "give exactly one of exhaust_velocity_mps and isp_s");
      }
      const char* ve_key = s.has("isp_vac_s") ? "isp_vac_s" : s.has("isp_s") ? "isp_s" : "exhaust_velocity_mps";
      const double ve_in = s.number(ve_key);
      const long n_engines = s.integer_or("engines");
      need_range(s, "engines", static_cast<double>(n_engines));
      engines = static_cast<int>(n_engines);
      // The sea-level side of the engine: a sea-level Isp or the exit area of one engine.
      double isp_sl = 0.0, area_per_engine = 0.0;
      for (const char* k : {"isp_sl_s", "nozzle_exit_area_m2"}) {
        if (!s.has(k)) continue;
        (std::string(k) == "isp_sl_s" ? isp_sl : area_per_engine) = s.number(k);
        need_range(s, k, s.number(k));
        if (!s.has("isp_vac_s"))
          throw InputError(source, s.key(k), "needs isp_vac_s: the pressure term is defined against the vacuum Isp");
      }
      if (s.has("isp_sl_s") && s.has("nozzle_exit_area_m2"))
        throw InputError(source, s.key("isp_sl_s"), "give at most one of isp_sl_s and nozzle_exit_area_m2");
      if (s.has("isp_sl_s") && !(isp_sl <= ve_in))
        throw InputError(source, s.key("isp_sl_s"), "is " + number_text(isp_sl) + " s, more than isp_vac_s (" +
                                                        number_text(ve_in) + " s): a nozzle delivers least at sea level");
      if (s.has("burn_time_s") == s.has("thrust_vac_n"))
        throw InputError(source, s.key("burn_time_s"), "give exactly one of burn_time_s and thrust_vac_n");
      need_positive(s, "propellant_kg", propellant);
      need_positive(s, "structure_kg", structure);
      need_positive(s, ve_key, ve_in);
      need_range(s, "propellant_kg", propellant);
      need_range(s, "structure_kg", structure);
      need_range(s, ve_key, ve_in);
      ve = s.has("isp_s") || s.has("isp_vac_s") ? ve_in * kG0_mps2 : ve_in;
      if (s.has("thrust_vac_n")) {
        // Mass flow T_vac / (g0 Isp_vac) per engine; the propellant lasts propellant / mdot.
        const double thrust_vac = s.number("thrust_vac_n");
        need_positive(s, "thrust_vac_n", thrust_vac);
        need_range(s, "thrust_vac_n", thrust_vac);
        burn = propellant * ve / (engines * thrust_vac);
        if (!(burn >= 1e-3 && burn <= 1e6))
          throw InputError(source, s.key("thrust_vac_n"), "gives a full-thrust burn time (propellant_kg x g0 Isp / (engines x thrust_vac_n)) of " +
                                                              number_text(burn) + " s, outside [0.001, 1e6] s");
      } else {
        burn = s.number("burn_time_s");
        need_positive(s, "burn_time_s", burn);
        need_range(s, "burn_time_s", burn);
      }
      // A_e from the two Isp values: T_vac - T_sl = p_sl A_e with T = g0 Isp mdot (engine.hpp).
      exit_area = s.has("isp_sl_s") ? exit_area_from_isp_m2(ve_in, isp_sl, propellant / burn) : engines * area_per_engine;
      // Thrust = ve * propellant / burn time, derived here: name the key it came from.
      const double thrust = ve * propellant / burn;
      if (!(std::isfinite(thrust) && thrust <= kMaxThrustN)) {
        throw InputError(source, s.key("burn_time_s"),
                         "gives a thrust (" + std::string(ve_key) + " x propellant_kg / burn_time_s) of " + number_text(thrust) +
                             " N, more than the limit of " + number_text(kMaxThrustN) + " N");
      }
    };
    const toml::array* stages = v.array_of_tables("stages");
    if (stages->empty()) throw InputError(source, "vehicle.stages", "at least one stage is required");
    for (std::size_t i = 0; i < stages->size(); ++i) {
      const Table s(*stages->get(i)->as_table(), "vehicle.stages[" + std::to_string(i) + "]", "vehicle.stages", source);
      s.allow_known_keys();
      Stage st;
      st.name = s.string_or("name", std::to_string(i + 1));
      read_motor(s, st.propellant_kg, st.structure_kg, st.exhaust_velocity_mps, st.burn_time_s, st.exit_area_m2, st.engines);
      if (s.has("throttle") || s.has("throttle_t_s")) {
        // The schedule, then the burn time: the propellant of burn_time_s seconds at
        // full throttle lasts until the throttle's integral reaches that.
        const char* missing = s.has("throttle") ? "throttle_t_s" : "throttle";
        if (!s.has(missing)) throw InputError(source, s.key(missing), "throttle and throttle_t_s go together");
        const std::vector<double> f = s.numbers("throttle"), tt = s.numbers("throttle_t_s");
        if (f.size() != tt.size() || f.empty())
          throw InputError(source, s.key("throttle_t_s"), "needs one time per throttle entry (" + std::to_string(f.size()) +
                                                              "), got " + std::to_string(tt.size()));
        std::vector<std::pair<double, double>> points;
        for (std::size_t j = 0; j < f.size(); ++j) {
          if (!(f[j] > 0.0 && f[j] <= 1.0))
            throw InputError(source, s.key("throttle[" + std::to_string(j) + "]"),
                             "must lie in (0, 1] (a fraction of full thrust), got " + number_text(f[j]));
          if (j == 0 && tt[j] != 0.0)
            throw InputError(source, s.key("throttle_t_s[0]"), "must be 0 (the ignition), got " + number_text(tt[j]));
          if (j > 0 && !(tt[j] > tt[j - 1]))
            throw InputError(source, s.key("throttle_t_s[" + std::to_string(j) + "]"),
                             "must be later than the time before it (" + number_text(tt[j - 1]) + " s), got " + number_text(tt[j]));
          if (!(tt[j] <= 1e6))
            throw InputError(source, s.key("throttle_t_s[" + std::to_string(j) + "]"), "must be at most 1e6 s, got " + number_text(tt[j]));
          points.emplace_back(tt[j], f[j]);
        }
        st.throttle = ThrottleSchedule(std::move(points), source, s.key("throttle"));
        st.burn_time_s = st.throttle.time_for_integral(st.burn_time_s);
      }
      st.liquid = s.has("thrust_vac_n");
      if (s.has("throttle_min") || s.has("throttle_max")) {
        // Bounds of a throttle the optimiser chooses (Stage::throttle_min).
        const char* missing = s.has("throttle_min") ? "throttle_max" : "throttle_min";
        if (!s.has(missing)) throw InputError(source, s.key(missing), "throttle_min and throttle_max go together");
        st.throttle_min = s.number("throttle_min");
        st.throttle_max = s.number("throttle_max");
        Vehicle one;
        one.stages.push_back(st);
        one.validate_throttle_bounds(source, 0, s.key(st.throttle_min > st.throttle_max || !(st.throttle_max <= 1.0) ? "throttle_max" : "throttle_min"));
      }
      const std::string kind = s.string_or("propellant_type", "liquid");
      if (kind != "liquid" && kind != "solid")
        throw InputError(source, s.key("propellant_type"), "expected \"liquid\" or \"solid\", got \"" + kind + "\"");
      st.solid = kind == "solid";
      // Restarts: cut-offs and the coasts after them (Vehicle::validate_restarts checks them).
      if (s.has("restart_cutoff_s") || s.has("restart_coast_s")) {
        const char* missing = s.has("restart_cutoff_s") ? "restart_coast_s" : "restart_cutoff_s";
        if (!s.has(missing))
          throw InputError(source, s.key(missing), "restart_cutoff_s and restart_coast_s go together");
        st.restart_cutoff_s = s.numbers("restart_cutoff_s");
        st.restart_coast_s = s.numbers("restart_coast_s");
        if (st.restart_cutoff_s.empty()) throw InputError(source, s.key("restart_cutoff_s"), "needs at least one cut-off");
      }
      m.vehicle.stages.push_back(st);
    }
    if (v.has("boosters")) {
      const toml::array* boosters = v.array_of_tables("boosters");
      for (std::size_t i = 0; i < boosters->size(); ++i) {
        const Table s(*boosters->get(i)->as_table(), "vehicle.boosters[" + std::to_string(i) + "]", "vehicle.boosters", source);
        s.allow_known_keys();
        BoosterGroup b;
        b.name = s.string_or("name", std::to_string(i + 1));
        const long count = s.integer_or("count");
        need_range(s, "count", static_cast<double>(count));
        b.count = static_cast<int>(count);
        int engines = 1;
        read_motor(s, b.propellant_kg, b.structure_kg, b.exhaust_velocity_mps, b.burn_time_s, b.exit_area_m2, engines);
        const long stage = s.integer_or("stage");
        if (stage < 1 || stage > static_cast<long>(m.vehicle.stages.size()))
          throw InputError(source, s.key("stage"), "must name a core stage, 1 to " +
                                                      std::to_string(m.vehicle.stages.size()) + ", got " + std::to_string(stage));
        b.stage = static_cast<int>(stage);
        b.ignition_delay_s = ranged_number_or(s, "ignition_delay_s");
        need_duration(s, "ignition_delay_s", b.ignition_delay_s, 1e6);
        m.vehicle.boosters.push_back(b);
      }
    }
    if (v.has("jettison")) {
      const toml::array* drops = v.array_of_tables("jettison");
      for (std::size_t i = 0; i < drops->size(); ++i) {
        const Table s(*drops->get(i)->as_table(), "vehicle.jettison[" + std::to_string(i) + "]", "vehicle.jettison", source);
        s.allow_known_keys();
        Jettison j;
        j.name = s.string_or("name", std::to_string(i + 1));
        j.mass_kg = s.number("mass_kg");
        need_range(s, "mass_kg", j.mass_kg);
        const char* trigger = nullptr;
        for (const char* k : {"time_s", "altitude_m", "dynamic_pressure_below_pa", "heat_flux_below_w_m2"})
          if (s.has(k)) {
            if (trigger)
              throw InputError(source, s.key(k), "give exactly one of time_s, altitude_m, dynamic_pressure_below_pa and heat_flux_below_w_m2");
            trigger = k;
          }
        if (!trigger)
          throw InputError(source, s.key("time_s"), "give exactly one of time_s, altitude_m, dynamic_pressure_below_pa and heat_flux_below_w_m2");
        j.value = s.number(trigger);
        need_range(s, trigger, j.value);
        const std::string t = trigger;
        for (const Jettison::Trigger k : {Jettison::Trigger::kTime, Jettison::Trigger::kAltitude,
                                          Jettison::Trigger::kDynamicPressureBelow, Jettison::Trigger::kHeatFluxBelow})
          if (t == Jettison::key_of(k)) j.trigger = k;
        if (s.has("stage") && j.trigger != Jettison::Trigger::kTime)
          throw InputError(source, s.key("stage"), "goes with time_s only (an altitude, a pressure or a heat flux needs no clock)");
        const long stage = s.integer_or("stage");
        need_range(s, "stage", static_cast<double>(stage));
        if (stage > static_cast<long>(m.vehicle.stages.size()))
          throw InputError(source, s.key("stage"), "must name a core stage, 1 to " + std::to_string(m.vehicle.stages.size()) +
                                                      ", got " + std::to_string(stage));
        j.stage = static_cast<int>(stage);
        for (const char* k : {"drag_area_m2", "cd"}) {
          if (!s.has(k)) continue;
          (std::string(k) == "cd" ? j.cd : j.drag_area_m2) = s.number(k);
          need_range(s, k, s.number(k));
        }
        if (s.has("drag_area_m2") != s.has("cd"))
          throw InputError(source, s.key(s.has("cd") ? "drag_area_m2" : "cd"),
                           "is missing: drag_area_m2 and cd go together (the dropped body is followed to impact)");
        m.vehicle.jettisons.push_back(j);
      }
    }
  }
  if (root.has("simulation")) {
    const Table t = root.table("simulation");
    t.allow_known_keys();
    c.sim.integrator = integrator_from_string(t.string_or("integrator", "adams"), source, "simulation.integrator");
    c.sim.max_coast_s = t.number_or("max_coast_s");
    c.sim.max_steps = t.integer_or("max_steps");
    c.sim.propagate_stages = t.boolean_or("propagate_stages", c.sim.propagate_stages);
  }
  if (root.has("tolerances")) {
    const Table t = root.table("tolerances");
    t.allow_known_keys();
    c.sim.rtol = t.number_or("rtol");
    c.sim.atol_position_m = t.number_or("atol_position_m");
    c.sim.atol_velocity_mps = t.number_or("atol_velocity_mps");
    c.sim.atol_mass_kg = t.number_or("atol_mass_kg");
  }
  if (root.has("output")) {
    const Table t = root.table("output");
    t.allow_known_keys();
    c.sim.output_step_s = t.number_or("step_s");
  }
  if (root.has("target")) {
    // The injection state `ascendo optimize` aims at when no --target is given.
    const Table t = root.table("target");
    t.allow_known_keys();
    InjectionConditions tg;
    tg.radius_m = t.number("radius_km") * 1e3;
    tg.inertial_speed_mps = t.number("inertial_speed_mps");
    tg.inertial_flight_angle_deg = t.number("inertial_flight_angle_deg");
    need_range(t, "radius_km", tg.radius_m / 1e3, m.earth.radius_m / 1e3 + 80.0, 1e6, "km");
    need_range(t, "inertial_speed_mps", tg.inertial_speed_mps);
    need_range(t, "inertial_flight_angle_deg", tg.inertial_flight_angle_deg);
    c.target = tg;
  }
  // A steering table that states its payload flies it ([vehicle] is read after [flight]).
  if (m.steering_table) m.set_steering_table(*m.steering_table);
  if (root.has("dispersions")) c.dispersions = read_dispersions(root, m, source);
  // Whole-mission checks (T/W at lift-off, pitch program against the burn, ...).
  c.sim.validate(source);
  m.vehicle.validate(source);
  return c;
}

std::string dir_of(const std::string& path) {
  const std::size_t s = path.find_last_of('/');
  return s == std::string::npos ? std::string(".") : path.substr(0, s);
}

std::string read_text(const std::string& path, const char* what) {
  return read_user_file(path, what);
}

const std::string& default_case_text() {
  const std::string* text = detail::embedded_file("data/cases/paper_guajira.toml");
  ASCENDO_CHECK(text != nullptr, "the default case is not embedded");
  return *text;
}

}  // namespace

void set_launch_epoch(CaseFile& c, const UtcEpoch& epoch, const std::string& file, const std::string& key) {
  c.mission.earth.liftoff_rotation_angle_rad = earth_rotation_angle_rad(epoch, file, key);
  c.launch_epoch = epoch;
}

CaseFile parse_case_text(const std::string& text, const std::string& source, const std::string& base_dir) {
  return build(parse_toml(text, source), source, base_dir, base_dir.empty());
}

std::vector<DispersedParameter> load_dispersions_file(const std::string& path, const Mission& mission) {
  const toml::table doc = parse_toml(read_text(path, "dispersions file"), path);
  const Table root(doc, "", path);
  for (const auto& [k, v] : doc) {
    const std::string name(k.str());
    if (name != "dispersions" && name != "format")
      throw InputError(path, name, "a dispersions file holds only [dispersions] (and format)");
  }
  if (root.has("format") && root.string("format") != kCaseFormat)
    throw InputError(path, "format", std::string("unsupported case format (this version of ascendo reads \"") + kCaseFormat + "\")");
  if (!root.has("dispersions")) throw InputError(path, "dispersions", "missing required table");
  return read_dispersions(root, mission, path);
}

CaseFile load_case_file(const std::string& path) {
  return build(parse_toml(read_text(path, "case file"), path), path, dir_of(path), false);
}

const char* default_case_name() { return "<embedded>/data/cases/paper_guajira.toml"; }

CaseFile load_default_case() {
  return build(parse_toml(default_case_text(), default_case_name()), default_case_name(), "data/cases", true);
}

CaseFile load_case_with_vehicle(const std::string& case_path, const std::string& vehicle_path) {
  const bool embedded = case_path.empty();
  const std::string case_name = embedded ? std::string(default_case_name()) : case_path;
  toml::table doc = parse_toml(embedded ? default_case_text() : read_text(case_path, "case file"), case_name);
  const toml::table veh = parse_toml(read_text(vehicle_path, "vehicle file"), vehicle_path);
  for (const auto& [k, v] : veh) {
    if (k.str() != "vehicle") {
      throw InputError(vehicle_path, std::string(k.str()), "a vehicle file holds only the [vehicle] table");
    }
  }
  const toml::table* vt = veh["vehicle"].as_table();
  if (!vt) throw InputError(vehicle_path, "vehicle", "missing [vehicle] table");
  toml::table* target = doc["vehicle"].as_table();
  if (!target) {
    doc.insert_or_assign("vehicle", toml::table{});
    target = doc["vehicle"].as_table();
  }
  {
    // The file's keys replace the case's; keys it lacks (aerodynamics, say) stay.
    // Its relative file paths are relative to the vehicle file itself; made
    // absolute, they pass through `build`'s join with the case's own directory.
    for (const auto& [k, v] : *vt) {
      const std::string key(k.str());
      if ((key == "cd_table" || key == "cd_fit") && v.is_string()) {
        const std::string rel = **v.as_string();
        const std::string path = join_path(dir_of(vehicle_path), rel);
        target->insert_or_assign(k, std::filesystem::absolute(path).lexically_normal().string());
      } else {
        target->insert_or_assign(k, v);
      }
    }
  }
  const std::string source = case_name + " with " + vehicle_path;
  return build(doc, source, embedded ? "data/cases" : dir_of(case_path), embedded);
}

}  // namespace ascendo
