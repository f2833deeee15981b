// KML of the impact footprints of a dispersion run (include/ascendo/io/footprint_kml.hpp).
#include "ascendo/io/footprint_kml.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ascendo/core/error.hpp"
#include "io/xml_text.hpp"

namespace ascendo {
namespace {

using detail::xml_text;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Longitude in [-180, 180).
double wrap180(double lon_deg) {
  double x = std::fmod(lon_deg + 180.0, 360.0);
  if (x < 0.0) x += 360.0;
  return x - 180.0;
}

// One edge's crossing of the meridian x = m (longitudes continuous along the edge).
GroundPoint crossing(const GroundPoint& p, const GroundPoint& q, double m) {
  const double f = (m - p.lon_deg) / (q.lon_deg - p.lon_deg);
  return {p.lat_deg + f * (q.lat_deg - p.lat_deg), m};
}

// Sutherland-Hodgman against one half-plane: keep lon <= m (keep_west) or lon >= m.
std::vector<GroundPoint> clip(const std::vector<GroundPoint>& open_ring, double m, bool keep_west) {
  std::vector<GroundPoint> out;
  const auto inside = [&](const GroundPoint& p) { return keep_west ? p.lon_deg <= m : p.lon_deg >= m; };
  for (std::size_t k = 0; k < open_ring.size(); ++k) {
    const GroundPoint& p = open_ring[k];
    const GroundPoint& q = open_ring[(k + 1) % open_ring.size()];
    if (inside(p)) out.push_back(p);
    if (inside(p) != inside(q)) out.push_back(crossing(p, q, m));
  }
  return out;
}

void close_ring(std::vector<GroundPoint>& ring) {
  if (!ring.empty()) ring.push_back(ring.front());
}

std::string coordinates(const std::vector<GroundPoint>& points, double alt_m) {
  std::string out;
  char buf[96];
  for (const GroundPoint& p : points) {
    std::snprintf(buf, sizeof buf, "%.9f,%.9f,%.1f\n", p.lon_deg, p.lat_deg, alt_m);
    out += buf;
  }
  return out;
}

// ---- statistics.json ---------------------------------------------------------
double number_at(const nlohmann::json& j, const std::string& name, const std::string& file, const std::string& key) {
  if (!j.contains(name)) throw InputError(file, key + "." + name, "missing");
  const nlohmann::json& v = j.at(name);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw InputError(file, key + "." + name, "must be a finite number, got " + v.dump());
  }
  return v.get<double>();
}

GroundPoint point_at(const nlohmann::json& j, const std::string& prefix, const std::string& file,
                     const std::string& key) {
  const GroundPoint p{number_at(j, prefix + "_lat_deg", file, key), number_at(j, prefix + "_lon_deg", file, key)};
  if (std::fabs(p.lat_deg) > 90.0) {
    throw InputError(file, key + "." + prefix + "_lat_deg", "must be within [-90, 90], got " + std::to_string(p.lat_deg));
  }
  if (std::fabs(p.lon_deg) > 360.0) {
    throw InputError(file, key + "." + prefix + "_lon_deg",
                     "must be within [-360, 360], got " + std::to_string(p.lon_deg));
  }
  return p;
}

// ---- samples.csv -----------------------------------------------------------------
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else if (c != '\r') out.back() += c;
  }
  return out;
}

int column_of(const std::vector<std::string>& header, const std::string& name, const std::string& file) {
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == name) return static_cast<int>(k);
  }
  throw InputError(file, name, "no such column in the header");
}

}  // namespace

std::vector<GroundPoint> ellipse_outline(const GroundPoint& centre, const FootprintEllipse& e, double radius_m,
                                         int vertices) {
  if (vertices < 3) throw std::invalid_argument("ellipse_outline: at least 3 vertices");
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) throw std::invalid_argument("ellipse_outline: radius must be > 0");
  if (!(e.semi_minor_km >= 0.0) || !(e.semi_major_km >= e.semi_minor_km) || !std::isfinite(e.semi_major_km) ||
      !std::isfinite(e.orientation_deg)) {
    throw std::invalid_argument("ellipse_outline: need finite semi-axes with semi_major >= semi_minor >= 0");
  }
  const double radius_km = radius_m / 1e3;
  if (e.semi_major_km >= 0.5 * kPi * radius_km) {
    throw std::invalid_argument("ellipse_outline: a semi-axis of a quarter of the Earth's circumference or more");
  }
  const double phi = e.orientation_deg * kDeg;
  const double lat1 = centre.lat_deg * kDeg;
  std::vector<GroundPoint> ring;
  ring.reserve(static_cast<std::size_t>(vertices) + 1);
  for (int j = 0; j < vertices; ++j) {
    const double theta = 2.0 * kPi * j / vertices;
    const double u = e.semi_major_km * std::cos(theta), v = e.semi_minor_km * std::sin(theta);
    // Major axis along bearing phi, minor axis along phi + 90 deg; east, north in km.
    const double east = u * std::sin(phi) + v * std::cos(phi);
    const double north = u * std::cos(phi) - v * std::sin(phi);
    const double d = std::hypot(east, north) / radius_km;  // central angle
    const double bearing = std::atan2(east, north);
    const double lat2 =
        std::asin(std::sin(lat1) * std::cos(d) + std::cos(lat1) * std::sin(d) * std::cos(bearing));
    const double dlon = std::atan2(std::sin(bearing) * std::sin(d) * std::cos(lat1),
                                   std::cos(d) - std::sin(lat1) * std::sin(lat2));
    ring.push_back({lat2 / kDeg, centre.lon_deg + dlon / kDeg});
  }
  ring.push_back(ring.front());
  return ring;
}

std::vector<std::vector<GroundPoint>> split_ring_at_antimeridian(const std::vector<GroundPoint>& ring) {
  std::vector<GroundPoint> open(ring);
  if (open.size() > 1 && open.front().lon_deg == open.back().lon_deg && open.front().lat_deg == open.back().lat_deg) {
    open.pop_back();
  }
  if (open.size() < 3) throw std::invalid_argument("split_ring_at_antimeridian: a ring needs 3 points");
  // Continuous longitudes from the first point; a ring around a pole turns by 360 deg.
  double turned = 0.0;
  for (std::size_t k = 1; k <= open.size(); ++k) {
    const double d = wrap180(open[k % open.size()].lon_deg - open[k - 1].lon_deg);
    if (k < open.size()) open[k].lon_deg = open[k - 1].lon_deg + d;
    turned += d;
  }
  if (std::fabs(turned) > 180.0) {
    throw std::invalid_argument("split_ring_at_antimeridian: the ring winds around a pole");
  }
  // Shift by whole turns so that the westernmost point is in [-180, 180).
  double west = open.front().lon_deg, east = west;
  for (const GroundPoint& p : open) {
    west = std::min(west, p.lon_deg);
    east = std::max(east, p.lon_deg);
  }
  const double shift = wrap180(west) - west;
  for (GroundPoint& p : open) p.lon_deg += shift;
  east += shift;
  std::vector<std::vector<GroundPoint>> out;
  if (east <= 180.0) {
    out.push_back(open);
  } else {
    out.push_back(clip(open, 180.0, true));
    std::vector<GroundPoint> beyond = clip(open, 180.0, false);
    for (GroundPoint& p : beyond) p.lon_deg -= 360.0;
    out.push_back(beyond);
  }
  for (std::vector<GroundPoint>& r : out) close_ring(r);
  return out;
}

std::vector<ImpactFootprint> impact_footprints(const nlohmann::json& statistics, const std::string& file) {
  if (!statistics.is_object() || !statistics.contains("impacts")) throw InputError(file, "impacts", "missing");
  const nlohmann::json& impacts = statistics.at("impacts");
  if (!impacts.is_array()) throw InputError(file, "impacts", "must be an array, got " + impacts.dump());
  std::vector<ImpactFootprint> out;
  for (std::size_t k = 0; k < impacts.size(); ++k) {
    const std::string key = "impacts[" + std::to_string(k) + "]";
    const nlohmann::json& j = impacts[k];
    if (!j.is_object()) throw InputError(file, key, "must be an object");
    ImpactFootprint f;
    if (!j.contains("body") || !j.at("body").is_string() || j.at("body").get<std::string>().empty()) {
      throw InputError(file, key + ".body", "must be a body name");
    }
    f.body = j.at("body").get<std::string>();
    const double count = number_at(j, "count", file, key);
    if (count < 0.0 || count != std::floor(count)) {
      throw InputError(file, key + ".count", "must be a whole number >= 0, got " + j.at("count").dump());
    }
    f.count = static_cast<std::size_t>(count);
    if (j.contains("nominal_lat_deg") && !j.at("nominal_lat_deg").is_null()) {
      f.nominal = point_at(j, "nominal", file, key);
      f.has_nominal = true;
    }
    if (f.count == 0) {  // no impact in any sample: no centre, no ellipses
      out.push_back(f);
      continue;
    }
    f.mean = point_at(j, "mean", file, key);
    if (!j.contains("ellipses") || !j.at("ellipses").is_array()) {
      throw InputError(file, key + ".ellipses", "must be an array");
    }
    const nlohmann::json& ellipses = j.at("ellipses");
    for (std::size_t m = 0; m < ellipses.size(); ++m) {
      const std::string ekey = key + ".ellipses[" + std::to_string(m) + "]";
      const nlohmann::json& ej = ellipses[m];
      if (!ej.is_object()) throw InputError(file, ekey, "must be an object");
      FootprintEllipse e;
      e.sigma = number_at(ej, "sigma", file, ekey);
      e.semi_major_km = number_at(ej, "semi_major_km", file, ekey);
      e.semi_minor_km = number_at(ej, "semi_minor_km", file, ekey);
      e.orientation_deg = number_at(ej, "orientation_deg", file, ekey);
      if (!(e.sigma > 0.0)) throw InputError(file, ekey + ".sigma", "must be > 0");
      if (e.semi_minor_km < 0.0) throw InputError(file, ekey + ".semi_minor_km", "must be >= 0");
      if (e.semi_major_km < e.semi_minor_km) {
        throw InputError(file, ekey + ".semi_major_km", "must be >= semi_minor_km");
      }
      if (e.semi_major_km >= 5000.0) {
        throw InputError(file, ekey + ".semi_major_km", "must be below 5000 km (a footprint, not a hemisphere)");
      }
      if (ej.contains("fraction_inside") && !ej.at("fraction_inside").is_null()) {
        e.fraction_inside = number_at(ej, "fraction_inside", file, ekey);
        if (e.fraction_inside < 0.0 || e.fraction_inside > 1.0) {
          throw InputError(file, ekey + ".fraction_inside", "must be within [0, 1]");
        }
      }
      f.ellipses.push_back(e);
    }
    out.push_back(f);
  }
  return out;
}

void add_sample_impacts(const std::string& csv_text, const std::string& file, std::vector<ImpactFootprint>& footprints) {
  std::istringstream in(csv_text);
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    header = split_fields(line);
    break;
  }
  if (header.empty()) throw InputError(file, "header", "no header line");
  struct Columns {
    int lat, lon;
  };
  std::vector<Columns> cols;
  for (const ImpactFootprint& f : footprints) {
    cols.push_back({column_of(header, f.body + "_impact_lat_deg", file), column_of(header, f.body + "_impact_lon_deg", file)});
  }
  std::vector<std::vector<GroundPoint>> found(footprints.size());
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    const std::vector<std::string> fields = split_fields(line);
    if (fields.size() != header.size()) {
      throw InputError(file, "line " + std::to_string(line_no),
                       std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    }
    for (std::size_t b = 0; b < footprints.size(); ++b) {
      const std::string& lat = fields[static_cast<std::size_t>(cols[b].lat)];
      const std::string& lon = fields[static_cast<std::size_t>(cols[b].lon)];
      if (lat.empty() && lon.empty()) continue;
      GroundPoint p;
      const std::string* text[2] = {&lat, &lon};
      double* value[2] = {&p.lat_deg, &p.lon_deg};
      const double limit[2] = {90.0, 360.0};
      for (int c = 0; c < 2; ++c) {
        const std::string name = footprints[b].body + (c == 0 ? "_impact_lat_deg" : "_impact_lon_deg");
        char* end = nullptr;
        errno = 0;
        *value[c] = text[c]->empty() ? NAN : std::strtod(text[c]->c_str(), &end);
        if (text[c]->empty() || errno != 0 || *end != '\0' || !std::isfinite(*value[c]) ||
            std::fabs(*value[c]) > limit[c]) {
          throw InputError(file, "line " + std::to_string(line_no) + ": " + name,
                           "must be a number within ±" + std::to_string(static_cast<int>(limit[c])) + ", got \"" +
                               *text[c] + "\"");
        }
      }
      found[b].push_back(p);
    }
  }
  for (std::size_t b = 0; b < footprints.size(); ++b) footprints[b].impacts = std::move(found[b]);
}

std::string footprint_kml_text(const std::string& title, double earth_radius_m,
                               const std::vector<ImpactFootprint>& footprints, int vertices) {
  // Body colours as the flight's KML cycles them (aabbggrr); ellipses fade with sigma.
  static const char* const colours[] = {"00a5ff", "ff7f00", "3cb44b", "e632f0", "0000e6", "d4be46", "2882f5", "75a0a0"};
  const std::size_t n_colours = sizeof colours / sizeof colours[0];
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.3f", earth_radius_m / 1e3);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
      "  <Document>\n"
      "    <name>" + xml_text(title) + "</name>\n"
      "    <description>Impact points of every dropped body over the samples, the nominal and mean impacts and "
      "the 1, 2 and 3 sigma ellipses (azimuthal equidistant about the mean impact). Geocentric latitude on the "
      "model's spherical Earth (radius " + std::string(buf) + " km).</description>\n";
  for (std::size_t b = 0; b < footprints.size(); ++b) {
    const std::string c = colours[b % n_colours];
    const std::string id = "fp-" + std::to_string(b);
    out += "    <Style id=\"" + id + "-point\">\n      <IconStyle>\n        <color>ff" + c +
           "</color>\n        <scale>0.4</scale>\n        <Icon><href>"
           "http://maps.google.com/mapfiles/kml/shapes/shaded_dot.png</href></Icon>\n      </IconStyle>\n"
           "      <LabelStyle><scale>0</scale></LabelStyle>\n    </Style>\n";
    out += "    <Style id=\"" + id + "-centre\">\n      <IconStyle>\n        <color>ff" + c +
           "</color>\n        <scale>1.1</scale>\n        <Icon><href>"
           "http://maps.google.com/mapfiles/kml/shapes/cross-hairs.png</href></Icon>\n      </IconStyle>\n"
           "    </Style>\n";
    out += "    <Style id=\"" + id + "-ellipse\">\n      <LineStyle>\n        <color>ff" + c +
           "</color>\n        <width>2</width>\n      </LineStyle>\n      <PolyStyle>\n        <color>30" + c +
           "</color>\n      </PolyStyle>\n    </Style>\n";
  }
  const auto point = [](const std::string& name, const std::string& style, const GroundPoint& p,
                        const std::string& description) {
    char c[96];
    std::snprintf(c, sizeof c, "%.9f,%.9f,0", p.lon_deg, p.lat_deg);
    return "      <Placemark>\n        <name>" + xml_text(name) + "</name>\n" +
           (description.empty() ? "" : "        <description>" + xml_text(description) + "</description>\n") +
           "        <styleUrl>#" + style + "</styleUrl>\n        <Point><coordinates>" + c +
           "</coordinates></Point>\n      </Placemark>\n";
  };
  for (std::size_t b = 0; b < footprints.size(); ++b) {
    const ImpactFootprint& f = footprints[b];
    const std::string id = "fp-" + std::to_string(b);
    out += "    <Folder>\n      <name>" + xml_text(f.body) + " impacts</name>\n      <description>" +
           std::to_string(f.count) + " samples impact</description>\n";
    if (f.has_nominal) {
      out += point(f.body + " nominal impact", id + "-centre", {f.nominal.lat_deg, wrap180(f.nominal.lon_deg)}, "");
    }
    if (f.count > 0) {
      out += point(f.body + " mean impact", id + "-centre", {f.mean.lat_deg, wrap180(f.mean.lon_deg)}, "");
    }
    if (!f.impacts.empty()) {
      out += "      <Placemark>\n        <name>" + xml_text(f.body) + " sampled impacts (" +
             std::to_string(f.impacts.size()) + ")</name>\n        <styleUrl>#" + id +
             "-point</styleUrl>\n        <MultiGeometry>\n";
      for (const GroundPoint& p : f.impacts) {
        std::snprintf(buf, sizeof buf, "          <Point><coordinates>%.7f,%.7f,0</coordinates></Point>\n",
                      wrap180(p.lon_deg), p.lat_deg);
        out += buf;
      }
      out += "        </MultiGeometry>\n      </Placemark>\n";
    }
    for (const FootprintEllipse& e : f.ellipses) {
      // Share of a 2-D normal inside k sigma: 1 - exp(-k^2 / 2).
      const double normal = 1.0 - std::exp(-0.5 * e.sigma * e.sigma);
      std::string desc;
      std::snprintf(buf, sizeof buf, "semi-axes %.3f km x %.3f km, major axis at %.2f deg from north; %.1f %% of a 2-D normal",
                    e.semi_major_km, e.semi_minor_km, e.orientation_deg, 100.0 * normal);
      desc = buf;
      if (e.fraction_inside >= 0.0) {
        std::snprintf(buf, sizeof buf, ", %.1f %% of the samples inside", 100.0 * e.fraction_inside);
        desc += buf;
      }
      std::snprintf(buf, sizeof buf, "%g", e.sigma);
      out += "      <Placemark>\n        <name>" + xml_text(f.body) + " " + buf + " sigma ellipse</name>\n" +
             "        <description>" + xml_text(desc) + "</description>\n        <styleUrl>#" + id +
             "-ellipse</styleUrl>\n        <MultiGeometry>\n";
      std::vector<std::vector<GroundPoint>> rings;
      try {
        rings = split_ring_at_antimeridian(ellipse_outline(f.mean, e, earth_radius_m, vertices));
      } catch (const std::invalid_argument& x) {
        throw std::invalid_argument("footprint_kml_text: the " + std::string(buf) + " sigma ellipse of " + f.body +
                                    ": " + x.what());
      }
      for (const std::vector<GroundPoint>& ring : rings) {
        out += "          <Polygon>\n            <tessellate>1</tessellate>\n            <altitudeMode>clampToGround"
               "</altitudeMode>\n            <outerBoundaryIs><LinearRing><coordinates>\n" +
               coordinates(ring, 0.0) + "            </coordinates></LinearRing></outerBoundaryIs>\n          </Polygon>\n";
      }
      out += "        </MultiGeometry>\n      </Placemark>\n";
    }
    out += "    </Folder>\n";
  }
  out += "  </Document>\n</kml>\n";
  return out;
}

}  // namespace ascendo
