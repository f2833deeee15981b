// Territory polygons and point-in-territory (include/ascendo/io/territories.hpp).
#include "ascendo/io/territories.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"

namespace ascendo {

TerritoryMap TerritoryMap::from_file(const std::string& path) {
  return from_text(read_user_file(path, "territory file"), path);
}

TerritoryMap TerritoryMap::from_text(const std::string& text, const std::string& source) {
  TerritoryMap m;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = "line " + std::to_string(n);
    if (line.rfind("# bbox:", 0) == 0) {
      std::istringstream b(line.substr(7));
      double v[4];
      if (!(b >> v[0] >> v[1] >> v[2] >> v[3]) || !(v[0] < v[2] && v[1] < v[3]))
        throw InputError(source, where, "expected '# bbox: LON_MIN LAT_MIN LON_MAX LAT_MAX'");
      for (int i = 0; i < 4; ++i) m.box_[i] = v[i];
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    std::size_t tabs[3];
    std::size_t at = 0;
    for (std::size_t& t : tabs) {
      t = line.find('\t', at);
      if (t == std::string::npos) throw InputError(source, where, "expected NAME<TAB>ADMIN<TAB>ISO<TAB>coordinates");
      at = t + 1;
    }
    const std::string name = line.substr(0, tabs[0]);
    if (name.empty()) throw InputError(source, where, "empty territory name");
    Ring r;
    std::istringstream xy(line.substr(tabs[2] + 1));
    std::string tok;
    std::vector<double> v;
    while (xy >> tok) {
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(d))
        throw InputError(source, where, "a coordinate is not a number");
      v.push_back(d);
    }
    if (v.size() % 2 != 0) throw InputError(source, where, "an odd number of coordinates (lon lat pairs expected)");
    if (v.size() < 6) throw InputError(source, where, "a ring needs at least three points");
    for (std::size_t i = 0; i < v.size(); i += 2) {
      if (!(v[i] >= -180.0 && v[i] <= 180.0 && v[i + 1] >= -90.0 && v[i + 1] <= 90.0))
        throw InputError(source, where, "a point lies outside longitude [-180, 180], latitude [-90, 90]");
      r.lon.push_back(v[i]);
      r.lat.push_back(v[i + 1]);
    }
    r.lon_min = *std::min_element(r.lon.begin(), r.lon.end());
    r.lon_max = *std::max_element(r.lon.begin(), r.lon.end());
    r.lat_min = *std::min_element(r.lat.begin(), r.lat.end());
    r.lat_max = *std::max_element(r.lat.begin(), r.lat.end());
    const auto it = std::find(m.names_.begin(), m.names_.end(), name);
    r.territory = static_cast<int>(it - m.names_.begin());
    if (it == m.names_.end()) m.names_.push_back(name);
    m.rings_.push_back(std::move(r));
  }
  return m;
}

namespace {
double wrapped_lon(double lon_deg) {
  double lon = std::fmod(lon_deg, 360.0);
  if (lon >= 180.0) lon -= 360.0;
  if (lon < -180.0) lon += 360.0;
  return lon;
}
}  // namespace

bool TerritoryMap::covers(double lat_deg, double lon_deg) const {
  const double lon = wrapped_lon(lon_deg);
  return lon >= box_[0] && lon <= box_[2] && lat_deg >= box_[1] && lat_deg <= box_[3];
}

int TerritoryMap::territory_at(double lat_deg, double lon_deg) const {
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg)) return -1;
  if (!covers(lat_deg, lon_deg)) return kOutsideMap;
  const double lon = wrapped_lon(lon_deg);
  std::vector<int> crossings(names_.size(), 0);
  for (const Ring& r : rings_) {
    if (lon < r.lon_min || lon > r.lon_max || lat_deg < r.lat_min || lat_deg > r.lat_max) continue;
    bool inside = false;
    const std::size_t n = r.lon.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const double yi = r.lat[i], yj = r.lat[j];
      if ((yi > lat_deg) != (yj > lat_deg)) {
        const double x = r.lon[j] + (lat_deg - yj) / (yi - yj) * (r.lon[i] - r.lon[j]);
        if (lon < x) inside = !inside;
      }
    }
    if (inside) crossings[static_cast<std::size_t>(r.territory)] ^= 1;
  }
  for (std::size_t t = 0; t < crossings.size(); ++t)
    if (crossings[t]) return static_cast<int>(t);
  return -1;
}

}  // namespace ascendo
