// `ascendo calibrate`: the pitch-kick angle that puts the injection at a target radius,
// altitude or perigee.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/io/simulation_json.hpp"
#include "ascendo/sim/calibration.hpp"
#include "cli_input.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "report.hpp"

namespace ascendo::cli {

void add_calibrate_command(CLI::App& app) {
  struct Args {
    std::string case_path;
    std::string vehicle_path;
    double radius_km = NAN, altitude_km = NAN, perigee_km = NAN;
    std::string branch = "lofted";
    bool json = false;
    ProgressChoice progress;
    CLI::Option* radius = nullptr;
    CLI::Option* altitude = nullptr;
    CLI::Option* perigee = nullptr;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "calibrate", "Find the pitch-kick angle that puts the injection at a given radius, altitude or perigee");
  cmd->add_option("case", a->case_path, "Case file (TOML); default: the embedded paper case");
  cmd->add_option("--vehicle", a->vehicle_path,
                  "TOML file whose [vehicle] table replaces the case's, key by key (e.g. from `ascendo size --toml`)");
  a->radius = cmd->add_option("--radius-km", a->radius_km,
                              "Target injection radius, km (default: the case's [target] radius_km; "
                              "paper Table 3, 6649.7, for the embedded case)")
                  ->check(decimal_number());
  a->altitude = cmd->add_option("--altitude-km", a->altitude_km,
                                "Target injection altitude above the Earth model's sphere, km")
                    ->check(decimal_number());
  a->perigee = cmd->add_option("--perigee-km", a->perigee_km,
                               "Target perigee radius of the injection orbit, km (from the Earth's centre)")
                   ->check(decimal_number());
  cmd->add_option("--branch", a->branch,
                  "lofted | depressed: the smallest or the largest kick where several reach the target "
                  "(a perigee usually has two; default lofted)");
  cmd->add_flag("--json", a->json, "Print one JSON document on stdout");
  add_progress_options(cmd, a->progress);
  cmd->callback([a] {
    const CaseFile c = a->vehicle_path.empty() ? load_case_or_default(a->case_path)
                                                : load_case_with_vehicle(a->case_path, a->vehicle_path);
    const int given = static_cast<int>(a->radius->count() + a->altitude->count() + a->perigee->count());
    if (given > 1) {
      throw InputError("command line", "--radius-km/--altitude-km/--perigee-km", "give only one target");
    }
    CalibrationTarget target;
    std::string key;
    if (a->altitude->count() > 0) {
      target = CalibrationTarget::altitude(a->altitude_km * 1e3);
      key = "--altitude-km";
    } else if (a->perigee->count() > 0) {
      target = CalibrationTarget::perigee(a->perigee_km * 1e3);
      key = "--perigee-km";
    } else if (a->radius->count() > 0) {
      target = CalibrationTarget::radius(a->radius_km * 1e3);
      key = "--radius-km";
    } else if (c.target) {
      target = CalibrationTarget::radius(c.target->radius_m);
      key = "target.radius_km";
    } else {
      throw InputError("command line", "--radius-km/--altitude-km/--perigee-km",
                       "give one target: the case has no [target] radius to default to");
    }
    target.validate(c.mission.earth, key.front() == '-' ? "command line" : "case", key);
    CalibrationOptions options;
    if (a->branch == "lofted") {
      options.branch = KickBranch::kLofted;
    } else if (a->branch == "depressed") {
      options.branch = KickBranch::kDepressed;
    } else {
      throw InputError("command line", "--branch", "expected lofted or depressed, got '" + a->branch + "'");
    }
    ProgressLine progress(a->progress, "ascendo calibrate");
    options.progress = [&progress](const CalibrationStep& s) {
      progress.show("simulation %d: kick %.9f deg, %s error %.6g m", s.simulation, s.kick_angle_deg, to_string(s.kind),
                    s.residual_m);
    };
    const KickCalibration cal = calibrate_kick(c.mission, c.sim, target, options);
    progress.finish();
    if (a->json) {
      std::cout << json_text(calibration_json(cal)) << "\n";
    } else if (!cal.converged) {
      std::printf("calibration FAILED: %s (last kick tried %.9f deg: injection r = %.4f km, V = %.3f m/s, "
                  "altitude %.3f km, %s %.4f km; %d simulations)\n",
                  cal.failure.c_str(), cal.kick_angle_deg, cal.injection.r_m / 1e3, cal.injection.speed_mps,
                  cal.injection.altitude_m / 1e3, to_string(target.kind), cal.achieved_m / 1e3, cal.simulations);
    }
    if (!cal.converged) {
      throw SolveError(std::string("calibrate: no kick angle puts the flight in orbit at the ") +
                       to_string(target.kind) + ": " + cal.failure);
    }
    if (a->json) return;
    std::printf("kick angle %.9f deg (rise %.3f s, kick %.3f s): injection r = %.4f km, altitude %.4f km,"
                " V = %.3f m/s, inertial V = %.3f m/s, flight angle %.4f deg, inertial %.4f deg;"
                " %s %.4f km (error %.3g m); %d simulations\n",
                cal.kick_angle_deg, c.mission.pitch.rise_duration_s, c.mission.pitch.kick_duration_s,
                cal.injection.r_m / 1e3, cal.injection.altitude_m / 1e3, cal.injection.speed_mps,
                cal.injection.inertial_speed_mps, cal.injection.flight_angle_deg,
                cal.injection.inertial_flight_angle_deg, to_string(target.kind), cal.achieved_m / 1e3, cal.error_m,
                cal.simulations);
  });
}

}  // namespace ascendo::cli
