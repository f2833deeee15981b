// The documents of a payload map (io/payload_map_report.hpp).
#include "ascendo/io/payload_map_report.hpp"

#include <sstream>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/numbers.hpp"

namespace ascendo {
namespace {

struct Reflown {
  double perigee_km, apogee_km, inclination_deg;
};
std::optional<Reflown> reflown(const opt::PayloadMapPoint& p, const EarthModel& earth) {
  if (!p.reflown_orbit) return std::nullopt;
  const OrbitalElements& el = *p.reflown_orbit;
  return Reflown{(el.perigee_radius_m() - earth.radius_m) / 1e3, (el.apogee_radius_m() - earth.radius_m) / 1e3,
                 el.i_rad * kDegPerRad};
}
std::optional<double> inclination(const opt::PayloadMapPoint& p, const std::optional<Reflown>& r) {
  if (p.inclination_deg) return p.inclination_deg;
  if (r) return r->inclination_deg;
  return std::nullopt;
}
// A JSON number, or null for none (never a NaN: a bound orbit's elements are finite).
template <class T>
nlohmann::json or_null(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json payload_map_json(const std::string& case_name, const opt::PayloadMapRequest& request,
                                const opt::PayloadMap& map, const EarthModel& earth) {
  nlohmann::json points = nlohmann::json::array();
  for (const opt::PayloadMapPoint& p : map.points) {
    const std::optional<Reflown> r = reflown(p, earth);
    nlohmann::json j = {{"altitude_km", p.altitude_km},
                        {"inclination_deg", or_null(inclination(p, r))},
                        {"payload_kg", or_null(p.payload_kg)},
                        {"status", p.status},
                        {"message", p.message.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.message)},
                        {"iterations", p.iterations},
                        {"solves", p.solves},
                        {"warm_started", p.warm_started},
                        {"solve_s", p.solve_s},
                        {"wall_s", p.wall_s}};
    j["reflown"] = r ? nlohmann::json{{"perigee_alt_km", r->perigee_km},
                                      {"apogee_alt_km", r->apogee_km},
                                      {"inclination_deg", r->inclination_deg}}
                     : nlohmann::json(nullptr);
    points.push_back(std::move(j));
  }
  return {{"case", case_name},
          {"warm_start", request.warm_start},
          {"secant_predictor", request.warm_start && request.secant_predictor},
          {"inclination_targets", !request.inclinations_deg.empty()},
          {"total_wall_s", map.total_wall_s},
          {"points", std::move(points)}};
}

CsvFile payload_map_csv(const opt::PayloadMap& map, const EarthModel& earth) {
  std::ostringstream os;
  os << "altitude_km,inclination_deg,payload_kg,status,iterations,solves,warm_started,solve_s,wall_s,"
        "reflown_perigee_alt_km,reflown_apogee_alt_km,reflown_inclination_deg\n";
  const auto cell = [](const std::optional<double>& v) { return v ? round_trip_text(*v) : std::string(); };
  for (const opt::PayloadMapPoint& p : map.points) {
    const std::optional<Reflown> r = reflown(p, earth);
    os << round_trip_text(p.altitude_km) << ',' << cell(inclination(p, r)) << ',' << cell(p.payload_kg) << ','
       << p.status << ',' << p.iterations << ',' << p.solves << ',' << (p.warm_started ? 1 : 0) << ','
       << round_trip_text(p.solve_s) << ',' << round_trip_text(p.wall_s) << ','
       << cell(r ? std::optional<double>(r->perigee_km) : std::nullopt) << ','
       << cell(r ? std::optional<double>(r->apogee_km) : std::nullopt) << ','
       << cell(r ? std::optional<double>(r->inclination_deg) : std::nullopt) << '\n';
  }
  return {"payload_map.csv", os.str()};
}

}  // namespace ascendo
