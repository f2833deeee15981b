// Readers of steering tables and wind profiles (io/table_csv.hpp).
#include "ascendo/io/table_csv.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"
#include "ascendo/core/numbers.hpp"

namespace ascendo {
namespace {

constexpr double kVerticalPitchDeg = 1e-3;

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(trim(f));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

CsvColumns parse_csv_columns(const std::string& text, const std::string& source, const std::vector<std::string>& required,
                             const std::vector<std::string>& optional) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  std::vector<int> index;  // column of each wanted name in the header, -1 if absent
  std::vector<std::string> wanted = required;
  wanted.insert(wanted.end(), optional.begin(), optional.end());
  CsvColumns c;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::string where = "line " + std::to_string(line_no);
    const std::vector<std::string> fields = split(t);
    if (header.empty()) {
      header = fields;
      for (const std::string& w : wanted) {
        int at = -1;
        for (std::size_t i = 0; i < header.size(); ++i)
          if (header[i] == w) at = static_cast<int>(i);
        index.push_back(at);
      }
      for (std::size_t k = 0; k < required.size(); ++k)
        if (index[k] < 0)
          throw InputError(source, "column " + required[k],
                           "missing: the header (" + where + ") must name the columns " + [&] {
                             std::string l;
                             for (const std::string& r : required) l += (l.empty() ? "" : ", ") + r;
                             return l;
                           }());
      continue;
    }
    if (fields.size() != header.size())
      throw InputError(source, where,
                       "expected " + std::to_string(header.size()) + " comma-separated fields (as in the header), got " +
                           std::to_string(fields.size()));
    c.lines.push_back(line_no);
    const std::string row = "row " + std::to_string(c.lines.size()) + " (" + where + ")";
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      if (index[k] < 0) continue;
      const std::string& f = fields[static_cast<std::size_t>(index[k])];
      double v = 0.0;
      std::string lower;
      for (char ch : f) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (lower.find("nan") != std::string::npos)
        throw InputError(source, row + ", column " + wanted[k], "is NaN, not a number");
      if (!parse_decimal(f, v) || !std::isfinite(v))
        throw InputError(source, row + ", column " + wanted[k], "expected a finite decimal number");
      c.values[wanted[k]].push_back(v);
    }
  }
  if (header.empty()) throw InputError(source, "header", "no header line: the file holds no table");
  if (c.lines.empty()) throw InputError(source, "rows", "the table has a header but no rows");
  return c;
}

SteeringTable parse_steering_table(const std::string& text, const std::string& source) {
  const CsvColumns c = parse_csv_columns(text, source, {"t_s", "pitch_deg", "yaw_deg"}, {"burn", "throttle"});
  SteeringTable t;
  t.source = source;
  t.t_s = c.values.at("t_s");
  t.pitch_deg = c.values.at("pitch_deg");
  t.yaw_deg = c.values.at("yaw_deg");
  if (auto it = c.values.find("burn"); it != c.values.end()) {
    for (std::size_t i = 0; i < it->second.size(); ++i) {
      const double b = it->second[i];
      if (!(b >= 1.0 && b <= 1000.0 && b == std::floor(b)))
        throw InputError(source, "row " + std::to_string(i + 1) + " (line " + std::to_string(c.lines[i]) + "), column burn",
                         "must be a burn phase number 1, 2, ..., got " + number_text(b));
      t.burn.push_back(static_cast<int>(b));
    }
  }
  if (auto it = c.values.find("throttle"); it != c.values.end()) t.throttle = it->second;
  // Header comments `key = value` before the column names: `# payload_kg = X` states
  // the payload the table was made for; `# throttled_stage = K` names a stage that
  // flies the throttle column, `# throttle_bounds = K, MIN, MAX` its bounds;
  // `# interpolation = pchip|collocation` how the rows are interpolated. Other comments
  // are ignored.
  {
    std::istringstream in(text);
    std::string line;
    int line_no = 0;
    bool interpolation_given = false;
    const auto number = [](const std::string& v, double& x) {
      char* end = nullptr;
      x = std::strtod(v.c_str(), &end);
      return !v.empty() && end == v.c_str() + v.size() && std::isfinite(x);
    };
    while (std::getline(in, line)) {
      ++line_no;
      const std::string s = trim(line);
      if (s.empty()) continue;
      if (s[0] != '#') break;  // the header comments end at the column names
      const std::string body = trim(s.substr(1));
      const std::size_t eq = body.find('=');
      if (eq == std::string::npos) continue;
      const std::string key = trim(body.substr(0, eq)), value = trim(body.substr(eq + 1));
      const std::string where = "line " + std::to_string(line_no) + ", " + key;
      if (key == "throttled_stage") {
        char* end = nullptr;
        const long k = std::strtol(value.c_str(), &end, 10);
        if (value.empty() || end != value.c_str() + value.size() || k < 1 || k > 1000)
          throw InputError(source, where, "must be a stage number 1, 2, ..., got '" + value + "'");
        t.throttled_stages.push_back(static_cast<int>(k));
      } else if (key == "throttle_bounds") {
        const std::vector<std::string> f = split(value);
        double k = 0.0, lo = 0.0, hi = 0.0;
        if (f.size() != 3 || !number(f[0], k) || !(k >= 1.0 && k <= 1000.0 && k == std::floor(k)) ||
            !number(f[1], lo) || !number(f[2], hi))
          throw InputError(source, where, "must be STAGE, MIN, MAX (a stage number and two numbers), got '" + value + "'");
        t.throttle_bounds.push_back({static_cast<int>(k), lo, hi});
      } else if (key == "interpolation") {
        if (interpolation_given) throw InputError(source, where, "is stated twice");
        t.interpolation = table_interpolation_from_string(value, source, where);
        interpolation_given = true;
      } else if (key == "payload_kg") {
        double kg = 0.0;
        if (!number(value, kg) || !(kg >= 0.0 && kg <= 1e9))
          throw InputError(source, where, "must be a payload mass in [0, 1e9] kg, got '" + value + "'");
        if (t.payload_kg) throw InputError(source, where, "is stated twice");
        t.payload_kg = kg;
      }
    }
  }
  t.validate();
  // A thrust within 1e-3 deg of the vertical has no heading to speak of (the
  // optimiser's file prints whatever atan2 gave, e.g. 230 deg at the end of a small
  // kick): it takes the yaw of the nearest steeper row of its burn, so that the
  // interpolation does not swing the thrust through the undefined heading.
  const auto same_burn = [&](std::size_t i, std::size_t j) { return t.burn.empty() || t.burn[i] == t.burn[j]; };
  const std::size_t n = t.t_s.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (t.pitch_deg[i] >= kVerticalPitchDeg) continue;
    for (std::size_t d = 1; d < n; ++d) {
      if (i + d < n && same_burn(i, i + d) && t.pitch_deg[i + d] >= kVerticalPitchDeg) {
        t.yaw_deg[i] = t.yaw_deg[i + d];
        break;
      }
      if (d <= i && same_burn(i, i - d) && t.pitch_deg[i - d] >= kVerticalPitchDeg) {
        t.yaw_deg[i] = t.yaw_deg[i - d];
        break;
      }
      if ((i + d >= n || !same_burn(i, i + d)) && (d > i || !same_burn(i, i - d))) break;
    }
  }
  t.unwrap_yaw();
  return t;
}

SteeringTable read_steering_table(const std::string& path) {
  return parse_steering_table(read_user_file(path, "steering table"), path);
}

WindProfile parse_wind_profile(const std::string& text, const std::string& source) {
  const CsvColumns c = parse_csv_columns(text, source, {"altitude_m", "east_mps", "north_mps"}, {});
  WindProfile w;
  w.source = source;
  w.altitude_m = c.values.at("altitude_m");
  w.east_mps = c.values.at("east_mps");
  w.north_mps = c.values.at("north_mps");
  w.validate();
  return w;
}

WindProfile read_wind_profile(const std::string& path) {
  return parse_wind_profile(read_user_file(path, "wind profile"), path);
}

}  // namespace ascendo
