// `ascendo calibrate`: the pitch-kick angle that puts the injection at a given radius.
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
    double radius_km = 6649.7;
    bool json = false;
    ProgressChoice progress;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "calibrate", "Find the pitch-kick angle that puts the injection at a given radius");
  cmd->add_option("case", a->case_path, "Case file (TOML); default: the embedded paper case");
  cmd->add_option("--radius-km", a->radius_km, "Target injection radius, km (default: paper Table 3, 6649.7)")
      ->check(decimal_number());
  cmd->add_flag("--json", a->json, "Print one JSON document on stdout");
  add_progress_options(cmd, a->progress);
  cmd->callback([a] {
    const CaseFile c = load_case_or_default(a->case_path);
    if (!(a->radius_km > c.mission.earth.radius_m / 1e3)) {
      throw InputError("command line", "--radius-km", "must exceed the Earth radius");
    }
    if (!(a->radius_km <= 1e5)) {  // far beyond any injection a pitch kick can reach
      throw InputError("command line", "--radius-km", "must not exceed 100000 km, got " + number_text(a->radius_km));
    }
    ProgressLine progress(a->progress, "ascendo calibrate");
    // The default kick range [0.05, 5] deg and tolerance 1e-9 deg, with a progress line.
    const KickCalibration cal = calibrate_kick_angle(
        c.mission, c.sim, a->radius_km * 1e3, 0.05, 5.0, 1e-9, [&progress](const CalibrationStep& s) {
          progress.show("simulation %d: kick %.9f deg, radius error %.6g m", s.simulation, s.kick_angle_deg,
                        s.radius_error_m);
        });
    progress.finish();
    if (a->json) {
      std::cout << json_text(calibration_json(cal)) << "\n";
    } else if (!cal.converged) {
      std::printf("calibration FAILED: %s (last kick tried %.9f deg: injection r = %.4f km, V = %.3f m/s, "
                  "altitude %.3f km; %d simulations)\n",
                  cal.failure.c_str(), cal.kick_angle_deg, cal.injection.r_m / 1e3, cal.injection.speed_mps,
                  cal.injection.altitude_m / 1e3, cal.simulations);
    }
    if (!cal.converged) throw SolveError("calibrate: no kick angle puts the flight in orbit at the radius: " + cal.failure);
    if (a->json) return;
    std::printf("kick angle %.9f deg (rise %.3f s, kick %.3f s): injection r = %.4f km (error %.3g m),"
                " V = %.3f m/s, inertial V = %.3f m/s, flight angle %.4f deg, inertial %.4f deg;"
                " %d simulations\n",
                cal.kick_angle_deg, c.mission.pitch.rise_duration_s, c.mission.pitch.kick_duration_s,
                cal.injection.r_m / 1e3, cal.radius_error_m, cal.injection.speed_mps,
                cal.injection.inertial_speed_mps, cal.injection.flight_angle_deg,
                cal.injection.inertial_flight_angle_deg, cal.simulations);
  });
}

}  // namespace ascendo::cli
