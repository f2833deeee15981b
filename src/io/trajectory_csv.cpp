#include "ascendo/io/trajectory_csv.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <system_error>

#include "ascendo/core/error.hpp"

namespace ascendo {
namespace {

void row(std::string& out, const FlightPoint& p) {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "%.6f,%.6f,%.6f,%.6f,%.9f,%.9f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.3f,%.5f,"
                "%.3f,%.3f,%.3f,%.6f,%.6f,%.6f,%s\n",
                p.t_s, p.altitude_m / 1e3, p.r_m / 1e3, p.downrange_km, p.latitude_deg, p.longitude_deg,
                p.speed_mps, p.flight_angle_deg, p.azimuth_deg, p.inertial_speed_mps,
                p.inertial_flight_angle_deg, p.mass_kg, p.dynamic_pressure_pa, p.mach, p.x_eci(0), p.x_eci(1), p.x_eci(2), p.x_eci(3), p.x_eci(4), p.x_eci(5),
                p.event ? to_string(*p.event) : "");
  out += buf;
}

const char* kHeader =
    "t_s,altitude_km,r_km,downrange_km,latitude_deg,longitude_deg,speed_mps,flight_angle_deg,"
    "azimuth_deg,inertial_speed_mps,inertial_flight_angle_deg,mass_kg,q_pa,mach,"
    "x_eci_m,y_eci_m,z_eci_m,vx_eci_mps,vy_eci_mps,vz_eci_mps,event\n";

}  // namespace

std::string trajectory_csv(const BodyTrajectory& body) {
  std::string out = std::string("# ascendo trajectory: ") + body.name +
                    "\n# rows naming an event are recorded at it; burnout, separation and ignition share a time,"
                    " with the mass dropping between them\n" + kHeader;
  for (const FlightPoint& p : body.samples) row(out, p);
  return out;
}

namespace {
// A text field as RFC 4180 wants it: quoted when it holds a comma, a quote or a
// line break (booster names come from the case file).
std::string csv_text(const std::string& v) {
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) {
    if (c == '"') q += '"';  // a quote is doubled
    q += c;
  }
  return q + "\"";
}
}  // namespace

std::string events_csv(const SimulationResult& r) {
  std::string out = "body,stage,event,t_s,altitude_km,speed_mps,inertial_speed_mps,flight_angle_deg,"
                    "latitude_deg,longitude_deg,downrange_km,q_pa,mach,mass_kg,booster\n";
  char buf[512];
  for (const FlightEvent& e : r.events) {
    const FlightPoint& p = e.at;
    std::snprintf(buf, sizeof buf, ",%d,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.9f,%.9f,%.6f,%.3f,%.5f,%.6f,%d\n",
                  e.stage, to_string(e.kind), p.t_s, p.altitude_m / 1e3, p.speed_mps, p.inertial_speed_mps,
                  p.flight_angle_deg, p.latitude_deg, p.longitude_deg, p.downrange_km, p.dynamic_pressure_pa,
                  p.mach, p.mass_kg, e.booster);
    out += csv_text(r.bodies[e.body].name);  // any length: the name is not formatted into buf
    out += buf;
  }
  return out;
}

std::vector<CsvFile> simulation_csv_files(const SimulationResult& r, const std::string& prefix) {
  std::vector<CsvFile> files;
  for (const BodyTrajectory& b : r.bodies) {
    const std::string name = b.booster > 0 ? "booster_" + std::to_string(b.booster)
                             : b.stage == 0 ? "vehicle"
                                            : "stage_" + std::to_string(b.stage);
    files.push_back({prefix + name + ".csv", trajectory_csv(b)});
  }
  files.push_back({prefix + "events.csv", events_csv(r)});
  return files;
}

void write_files_atomically(const std::string& dir, const std::vector<CsvFile>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target(dir);
  fs::create_directories(target, ec);
  if (ec || !fs::is_directory(target)) {
    throw InputError(dir, "", "cannot create the output directory: " + ec.message());
  }
  std::random_device rd;
  const fs::path scratch = target / (".ascendo-tmp-" + std::to_string(rd()));
  fs::create_directory(scratch, ec);
  if (ec) throw InputError(dir, "", "cannot write into the output directory: " + ec.message());
  try {
    for (const CsvFile& f : files) {
      std::ofstream out(scratch / f.name, std::ios::binary);
      out << f.text;
      out.close();
      if (!out) throw InputError(dir, f.name, "write failed");
    }
    for (const CsvFile& f : files) {
      fs::rename(scratch / f.name, target / f.name, ec);
      if (ec) throw InputError(dir, f.name, "cannot move into place: " + ec.message());
    }
  } catch (...) {
    fs::remove_all(scratch, ec);
    throw;
  }
  fs::remove_all(scratch, ec);
}

}  // namespace ascendo
