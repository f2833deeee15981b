#include "cli_input.hpp"

#include <cmath>

#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"

namespace ascendo::cli {

CLI::Validator decimal_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        if (parse_decimal(s, v)) return {};
        return "expected a finite decimal number (digits, optional '.', optional exponent; no hexadecimal, "
               "inf, nan, blanks or trailing text), got '" + s + "'";
      },
      "");  // the option's own type name (FLOAT) says enough in --help
}

CLI::Validator integer_in(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        long long v = 0;
        if (parse_integer(s, lo, hi, v)) return {};
        return "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" + s + "'";
      },
      "");
}

double number_value(const std::string& text, const std::string& option) {
  double v = 0.0;
  if (!parse_decimal(text, v)) {
    throw InputError("command line", option,
                     "expected a finite decimal number (no hexadecimal, inf, nan, blanks or trailing text), got '" +
                         text + "'");
  }
  return v;
}

std::vector<double> number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (item.empty()) {
      throw InputError("command line", option, "empty item in the list '" + text + "' (expected A,B,C)");
    }
    out.push_back(number_value(item, option));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

bool is_valid_utf8(const std::string& s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t len = 0;
    unsigned long cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      len = 2, cp = c & 0x1Fu;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3, cp = c & 0x0Fu;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4, cp = c & 0x07u;
    } else {
      return false;
    }
    if (i + len > n) return false;
    for (std::size_t k = 1; k < len; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3Fu);
    }
    static const unsigned long min_of_len[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < min_of_len[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += len;
  }
  return true;
}

void refuse_empty_values(CLI::App& app) {
  const CLI::Validator non_empty(
      [](std::string& s) -> std::string {
        if (s.empty()) return "the value is empty";
        // Paths and names end up in JSON output, which must be UTF-8: refused
        // here, before any work, rather than failing after it.
        if (!is_valid_utf8(s)) return "the value is not valid UTF-8";
        return {};
      },
      "");
  for (CLI::Option* o : app.get_options()) {
    if (o->get_type_size_max() > 0 && o->get_name() != "--help" && o->get_name() != "-h") o->check(non_empty);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) refuse_empty_values(*sub);
}

std::vector<std::pair<std::string, double>> key_values(const std::vector<std::string>& items,
                                                       const std::string& option) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("command line", option, "expected KEY=VALUE, got '" + item + "'");
    const std::string key = item.substr(0, eq), named = option + " " + key;
    const double value = number_value(item.substr(eq + 1), named);
    for (const auto& kv : out)
      if (kv.first == key) throw InputError("command line", named, "given twice");
    out.emplace_back(key, value);
  }
  return out;
}

// The most azimuths one sweep flies, and their range (degrees from north).
namespace {
constexpr std::size_t kMaxAzimuths = 1000;
}  // namespace

void check_azimuth(double a, const char* option) {
  if (!(a > -360.0 && a <= 360.0)) {
    throw InputError("command line", option, "an azimuth must lie in (-360, 360] deg, got " + number_text(a));
  }
}

std::vector<double> azimuth_list(const std::string& s) {
  std::vector<double> out;
  auto bad = [&] { return InputError("command line", "--azimuths", "expected START:STOP:STEP or a list A,B,C; got '" + s + "'"); };
  if (s.find(':') != std::string::npos) {
    const std::size_t p1 = s.find(':'), p2 = s.find(':', p1 + 1);
    if (p2 == std::string::npos || s.find(':', p2 + 1) != std::string::npos) throw bad();
    const double a = number_value(s.substr(0, p1), "--azimuths");
    const double b = number_value(s.substr(p1 + 1, p2 - p1 - 1), "--azimuths");
    const double st = number_value(s.substr(p2 + 1), "--azimuths");
    if (!(st > 0.0) || b < a) throw bad();
    check_azimuth(a, "--azimuths");
    check_azimuth(b, "--azimuths");
    // The count first, then a + k*st: the loop ends even where a + st == a.
    const double count = std::floor((b - a) / st + 1e-9) + 1.0;
    if (!(count <= static_cast<double>(kMaxAzimuths))) {
      throw InputError("command line", "--azimuths", "gives " + number_text(count) + " azimuths, more than " +
                                                         std::to_string(kMaxAzimuths));
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) out.push_back(a + static_cast<double>(k) * st);
  } else {
    out = number_list(s, "--azimuths");
    if (out.size() > kMaxAzimuths) {
      throw InputError("command line", "--azimuths", "lists " + std::to_string(out.size()) + " azimuths, more than " +
                                                         std::to_string(kMaxAzimuths));
    }
    for (double a : out) check_azimuth(a, "--azimuths");
  }
  if (out.empty()) throw bad();
  return out;
}

void set_throttle_bounds(const std::vector<std::string>& items, Vehicle& vehicle) {
  std::vector<bool> seen(vehicle.stages.size(), false);
  for (const std::string& item : items) {
    const auto eq = item.find('='), colon = item.find(':');
    const std::string ks = item.substr(0, eq);
    double lo = 0.0, hi = 0.0;
    if (eq == std::string::npos || colon == std::string::npos || colon < eq || ks.empty() ||
        ks.find_first_not_of("0123456789") != std::string::npos || !parse_decimal(item.substr(eq + 1, colon - eq - 1), lo) ||
        !parse_decimal(item.substr(colon + 1), hi))
      throw InputError("command line", "--throttle", "expected STAGE=MIN:MAX (numbers), got '" + item + "'");
    const unsigned long stage = ks.size() > 3 ? 0 : std::stoul(ks);
    if (stage < 1 || stage > vehicle.stages.size())
      throw InputError("command line", "--throttle",
                       "no stage " + ks + " (the vehicle has " + std::to_string(vehicle.stages.size()) + ")");
    if (seen[stage - 1]) throw InputError("command line", "--throttle " + ks, "given twice");
    seen[stage - 1] = true;
    Stage& st = vehicle.stages[stage - 1];
    st.throttle_min = lo;
    st.throttle_max = hi;
    vehicle.validate_throttle_bounds("command line", stage - 1, "--throttle " + ks);
  }
}

void add_program_form_options(CLI::App* cmd, ProgramForm& form) {
  cmd->add_option("--transcription", form.transcription,
                  "separated | compressed: every collocation point's state a variable (default), or the midpoint "
                  "states eliminated by their Hermite rows, a smaller and denser program (docs/optimizer.md)");
  cmd->add_option("--sparsity", form.sparsity,
                  "dense | structural: the dense per-point Jacobian and Hessian blocks (default, faster with "
                  "Debian's MUMPS in the separated form), or only their structural non-zeros (docs/optimizer.md)");
  cmd->add_option("--collocation", form.collocation,
                  "hermite-simpson | radau: Hermite–Simpson segments (default), or Legendre–Gauss–Radau segments of "
                  "--radau-points collocation points each (docs/optimizer.md, \"Radau collocation\")");
  cmd->add_option("--radau-points", form.radau_points,
                  "K collocation points per Radau segment, 1 to " + std::to_string(opt::kMaxRadauPoints) +
                      " (default 3; with --collocation radau)")
      ->check(integer_in(-1000000000, 1000000000));
}

void set_program_form(const ProgramForm& form, opt::SolverOptions& solver, opt::ProgramOptions& program) {
  if (form.transcription == "compressed") solver.transcription = opt::Transcription::kCompressed;
  else if (form.transcription == "separated") solver.transcription = opt::Transcription::kSeparated;
  else throw InputError("command line", "--transcription", "expected separated or compressed, got '" + form.transcription + "'");
  if (form.sparsity == "structural") solver.structural_sparsity = true;
  else if (form.sparsity == "dense") solver.structural_sparsity = false;
  else throw InputError("command line", "--sparsity", "expected dense or structural, got '" + form.sparsity + "'");
  if (form.collocation == "radau") {
    program.collocation = opt::Collocation::kRadau;
    if (solver.transcription == opt::Transcription::kCompressed)
      throw InputError("command line", "--transcription",
                       "compressed eliminates the Hermite–Simpson midpoints, which a Radau program does not have: "
                       "use separated with --collocation radau");
    program.radau_points = form.radau_points == ProgramForm::kNotGiven ? 3 : form.radau_points;
    if (program.radau_points < 1 || program.radau_points > opt::kMaxRadauPoints)
      throw InputError("command line", "--radau-points",
                       "expected 1 to " + std::to_string(opt::kMaxRadauPoints) + ", got " + std::to_string(form.radau_points));
  } else if (form.collocation == "hermite-simpson") {
    program.collocation = opt::Collocation::kHermiteSimpson;
    if (form.radau_points != ProgramForm::kNotGiven)
      throw InputError("command line", "--radau-points", "applies to --collocation radau only");
  } else {
    throw InputError("command line", "--collocation", "expected hermite-simpson or radau, got '" + form.collocation + "'");
  }
}

std::vector<double> stage_cutoffs(const std::vector<std::string>& items, double last_stage_min_s, std::size_t stages) {
  std::vector<double> mins;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    const std::string ks = item.substr(0, eq);
    double value = 0.0;
    if (eq == std::string::npos || ks.empty() || ks.find_first_not_of("0123456789") != std::string::npos ||
        !parse_decimal(item.substr(eq + 1), value))
      throw InputError("command line", "--cutoff", "expected STAGE=MIN_S (numbers), got '" + item + "'");
    const unsigned long stage = ks.size() > 3 ? 0 : std::stoul(ks);
    if (stage < 1 || stage > stages)
      throw InputError("command line", "--cutoff", "no stage " + ks + " (the vehicle has " + std::to_string(stages) + ")");
    mins.resize(stages, 0.0);
    if (mins[stage - 1] > 0.0) throw InputError("command line", "--cutoff " + ks, "given twice");
    mins[stage - 1] = value;
  }
  if (last_stage_min_s != 0.0) {
    mins.resize(stages, 0.0);
    if (mins.back() > 0.0) throw InputError("command line", "--cutoff", "the last stage's cut-off is given twice (--cutoff-min too)");
    mins.back() = last_stage_min_s;
  }
  return mins;
}

}  // namespace ascendo::cli
