#pragma once
/// \file
/// The documents of an optimisation (opt/optimize.hpp): the `ascendo optimize --json`
/// report, its CSV files, its text summary, and the problem export
/// `ascendo-ascent-problem/1` read by independent implementations of the same
/// transcription (bench/peers/casadi_ascent.py).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ascendo/io/trajectory_csv.hpp"
#include "ascendo/opt/optimize.hpp"

namespace ascendo {

/// The report as JSON. `hessian` names the Hessian mode the request used.
nlohmann::json optimize_json(const std::string& case_name, const opt::OptimizeRequest& request,
                             const opt::OptimizeReport& report);

/// The target of a request as JSON (injection: r_km, inertial speed and flight
/// angle; orbit: the requested elements, altitudes in km, angles in degrees).
nlohmann::json target_json(const opt::OptimizeRequest& request);

/// pitch_program.csv and states.csv (the collocation points of the burns),
/// resimulated_vehicle.csv and resimulated_events.csv (the CVODE re-flight).
/// Requires a re-flown report.
std::vector<CsvFile> optimize_csv_files(const opt::OptimizeReport& report);

/// The guess of `ascendo optimize --guess DIR`, read back from the files
/// optimize_csv_files writes: states.csv (t_s, burn, mass_kg, x_m, y_m, z_m, vx_mps,
/// vy_mps, vz_mps) and pitch_program.csv (t_s, burn, pitch_deg, yaw_deg), row by row
/// the same points; one sampled phase per burn, the thrust direction rebuilt from
/// pitch and yaw in the local axes of each row's position. Any number of rows per
/// burn (the program interpolates them onto its own mesh). Free coasts are not in the
/// files: the program's own coast guess fills them. Throws InputError(file, key,
/// problem) for a missing or unreadable file, a missing column, a value that is not a
/// number, rows of the two files that differ in time or burn, times that decrease,
/// or burns other than 1, 2, ..., `burn_phases`.
opt::AscentGuess read_optimize_guess(const std::string& dir, const EarthModel& earth, std::size_t burn_phases);

/// A readable summary of the report: solve, objective, orbit and injection next to
/// the re-flight, and the verification table.
std::string optimize_summary(const std::string& case_name, const opt::OptimizeRequest& request,
                             const opt::OptimizeReport& report);

/// The problem definition and initial guess of a one-solve request (minimum steering,
/// or maximum payload from lift-off), format `ascendo-ascent-problem/2`: Earth, one
/// entry per burn phase (stage, thrust, mass flow, duration, mass dropped after it,
/// segments), payload, the objective's weights and payload bounds, azimuth, reference
/// area, the start (kick or lift-off, with the lift-off reference speed), yaw, start
/// time and state, the target (inertial injection state, or orbital elements in SI),
/// models, solver options, and the samples per burn that the program interpolates onto
/// its mesh (the request's guess when it has one, else the simulated guess). Throws
/// InputError (file "command line", key --export-guess) for a request the format cannot
/// describe (a maximum final mass, a maximum payload after the kick, path limits,
/// coasts, cut-offs, throttles, triggered jettisons, an exit area, wind, lift, an
/// ellipsoidal Earth, a constant Cd, an Earth-relative injection, mesh refinement,
/// Radau or the compressed form, a non-uniform mesh, a user's pieces, a warm start).
nlohmann::json ascent_problem_json(const Mission& mission, const opt::OptimizeRequest& request,
                                   const opt::OptimizeSetup& setup);

}  // namespace ascendo
