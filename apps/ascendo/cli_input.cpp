#include "cli_input.hpp"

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

}  // namespace ascendo::cli
