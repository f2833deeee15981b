#pragma once
/// \file
/// Calibration of the unknown start of the gravity turn. The paper gives neither
/// the vertical-rise time nor the pitch-over; ascendo holds the rise and the kick
/// duration fixed and finds the kick angle that puts the injection at a given
/// radius (the paper's Table 3: 6649.7 km), by a bracketed root find over whole
/// simulations.

#include <functional>
#include <string>

#include "ascendo/sim/mission.hpp"
#include "ascendo/sim/simulator.hpp"

namespace ascendo {

struct KickCalibration {
  double kick_angle_deg = 0.0;
  FlightPoint injection;      ///< the injection of the calibrated flight
  double radius_error_m = 0.0;
  int simulations = 0;        ///< whole simulations run
  bool converged = false;
  /// Why it did not converge (empty when it did): the root find stopped, the
  /// calibrated flight does not reach orbit, or it misses the radius by more than 1 m.
  std::string failure;
};

/// One simulation of the search, as `calibrate_kick_angle` reports it to `progress`.
struct CalibrationStep {
  int simulation = 0;          ///< 1, 2, ... (the scan for a bracket, then the root find)
  double kick_angle_deg = 0.0;
  double radius_error_m = 0.0;  ///< injection radius − target (no injection: surface − target)
};

/// The kick angle in [lo_deg, hi_deg] for which the injection radius equals
/// `target_radius_m`. A flight that does not reach injection counts as an
/// injection radius at the surface (too steep a kick). The bracket is found by
/// scanning from `lo_deg` upwards; throws SolveError if no kick in the range
/// reaches the target radius. `converged` is true only for a flight that reaches
/// orbit within 1 m of the radius; otherwise `failure` says why (a caller must not
/// present the kick as calibrated). `progress`, when set, is called after each simulation.
KickCalibration calibrate_kick_angle(const Mission& mission, const SimOptions& options,
                                     double target_radius_m, double lo_deg = 0.05,
                                     double hi_deg = 5.0, double tol_deg = 1e-9,
                                     const std::function<void(const CalibrationStep&)>& progress = {});

}  // namespace ascendo
