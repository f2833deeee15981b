// KML 2.2 ground tracks, events and impacts (include/ascendo/io/kml.hpp).
#include "ascendo/io/kml.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "io/xml_text.hpp"

namespace ascendo {
namespace {

using detail::xml_text;

struct Coordinate {
  double lon_deg, lat_deg, alt_m;
};

void append(std::string& out, const Coordinate& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.9f,%.9f,%.3f\n", c.lon_deg, c.lat_deg, c.alt_m);
  out += buf;
}

// The track of one body as runs of coordinates that do not cross the 180° meridian.
// Between two samples whose longitudes differ by more than 180°, the shorter way
// round crosses it: the point on the meridian, linear in longitude between the two,
// ends one run and (on the other side, -180 for +180) starts the next.
std::vector<std::vector<Coordinate>> split_at_antimeridian(const std::vector<FlightPoint>& samples) {
  std::vector<std::vector<Coordinate>> runs(1);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const FlightPoint& q = samples[k];
    const Coordinate cq{q.longitude_deg, q.latitude_deg, q.altitude_m};
    if (k > 0) {
      const FlightPoint& p = samples[k - 1];
      const double d = q.longitude_deg - p.longitude_deg;
      if (std::fabs(d) > 180.0) {
        const double side = p.longitude_deg > 0.0 ? 180.0 : -180.0;  // the meridian on p's side
        const double unwrapped = q.longitude_deg + (d < 0.0 ? 360.0 : -360.0);
        const double f = (side - p.longitude_deg) / (unwrapped - p.longitude_deg);
        const double lat = p.latitude_deg + f * (q.latitude_deg - p.latitude_deg);
        const double alt = p.altitude_m + f * (q.altitude_m - p.altitude_m);
        runs.back().push_back({side, lat, alt});
        runs.emplace_back();
        runs.back().push_back({-side, lat, alt});
      }
    }
    runs.back().push_back(cq);
  }
  return runs;
}

// KML colours are aabbggrr. One per body, cycling.
constexpr const char* kBodyColours[] = {"ff00a5ff", "ffff7f00", "ff3cb44b", "ffe632f0", "ff0000e6",
                                         "ffd4be46", "ff2882f5", "ff75a0a0"};

std::string event_title(const Mission& m, const SimulationResult& r, const FlightEvent& e) {
  std::string who;
  if (e.booster > 0) {
    const auto& groups = m.vehicle.boosters;
    who = "booster " + (e.booster <= static_cast<int>(groups.size()) ? groups[e.booster - 1].name
                                                                       : std::to_string(e.booster));
  } else if ((e.kind == EventKind::kBurnout || e.kind == EventKind::kSeparation || e.kind == EventKind::kIgnition) &&
             e.stage > 0) {
    who = "stage " + std::to_string(e.stage);
  } else {
    who = r.bodies[e.body].name;
  }
  std::string what = to_string(e.kind);
  for (char& c : what) c = c == '_' ? ' ' : c;
  return who + " " + what;
}

std::string point_placemark(const std::string& title, const char* style, const FlightPoint& p) {
  char desc[256];
  std::snprintf(desc, sizeof desc, "t = %.3f s, altitude %.3f km, speed %.1f m/s (Earth-relative), downrange %.1f km",
                p.t_s, p.altitude_m / 1e3, p.speed_mps, p.downrange_km);
  std::string out = "      <Placemark>\n        <name>" + xml_text(title) + "</name>\n        <description>" + desc +
                    "</description>\n        <styleUrl>#" + style +
                    "</styleUrl>\n        <Point>\n          <altitudeMode>absolute</altitudeMode>\n"
                    "          <coordinates>";
  std::string c;
  append(c, {p.longitude_deg, p.latitude_deg, p.altitude_m});
  c.pop_back();  // the newline
  return out + c + "</coordinates>\n        </Point>\n      </Placemark>\n";
}

}  // namespace

std::string kml_text(const Mission& mission, const SimulationResult& result) {
  const std::string title = "ascendo: " + (mission.name.empty() ? std::string("simulated ascent") : mission.name);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
      "  <Document>\n"
      "    <name>" + xml_text(title) + "</name>\n"
      "    <description>Ground tracks with altitude of every body, events and impact points. " +
      (mission.earth.is_sphere()
           ? "Geocentric latitude and altitude above the model's spherical Earth (radius " +
                 std::to_string(mission.earth.radius_m / 1e3) + " km)."
           : std::string("Geodetic latitude and height above the model's ellipsoid.")) +
      "</description>\n";
  const std::size_t n_colours = sizeof kBodyColours / sizeof kBodyColours[0];
  for (std::size_t b = 0; b < result.bodies.size(); ++b) {
    out += "    <Style id=\"body-" + std::to_string(b) + "\">\n      <LineStyle>\n        <color>" +
           kBodyColours[b % n_colours] + "</color>\n        <width>" + (b == 0 ? "3" : "2") +
           "</width>\n      </LineStyle>\n    </Style>\n";
  }
  out +=
      "    <Style id=\"event\">\n      <IconStyle>\n        <scale>0.7</scale>\n        <Icon><href>"
      "http://maps.google.com/mapfiles/kml/shapes/placemark_circle.png</href></Icon>\n      </IconStyle>\n"
      "    </Style>\n"
      "    <Style id=\"impact\">\n      <IconStyle>\n        <color>ff0000ff</color>\n        <scale>1.1</scale>\n"
      "        <Icon><href>http://maps.google.com/mapfiles/kml/shapes/cross-hairs.png</href></Icon>\n"
      "      </IconStyle>\n    </Style>\n";

  out += "    <Folder>\n      <name>Tracks</name>\n";
  for (std::size_t b = 0; b < result.bodies.size(); ++b) {
    const BodyTrajectory& body = result.bodies[b];
    if (body.samples.empty()) continue;
    out += "      <Placemark>\n        <name>" + xml_text(body.name) + "</name>\n";
    if (body.count > 1) {
      out += "        <description>" + std::to_string(body.count) +
             " boosters separated together; one track stands for all</description>\n";
    }
    out += "        <styleUrl>#body-" + std::to_string(b) + "</styleUrl>\n        <MultiGeometry>\n";
    for (const std::vector<Coordinate>& run : split_at_antimeridian(body.samples)) {
      out += "          <LineString>\n            <altitudeMode>absolute</altitudeMode>\n            <coordinates>\n";
      for (const Coordinate& c : run) append(out, c);
      out += "            </coordinates>\n          </LineString>\n";
    }
    out += "        </MultiGeometry>\n      </Placemark>\n";
  }
  out += "    </Folder>\n";

  std::string events, impacts;
  for (const FlightEvent& e : result.events) {
    if (e.kind == EventKind::kEndOfRise || e.kind == EventKind::kEndOfKick) continue;
    if (e.kind == EventKind::kImpact) {
      impacts += point_placemark(result.bodies[e.body].name + " impact", "impact", e.at);
    } else {
      events += point_placemark(event_title(mission, result, e), "event", e.at);
    }
  }
  out += "    <Folder>\n      <name>Events</name>\n" + events + "    </Folder>\n";
  out += "    <Folder>\n      <name>Impacts</name>\n" + impacts + "    </Folder>\n";
  out += "  </Document>\n</kml>\n";
  return out;
}

}  // namespace ascendo
