#pragma once
/// \file
/// Calibration of the unknown start of the gravity turn. The paper gives neither
/// the vertical-rise time nor the pitch-over; ascendo holds the rise and the kick
/// duration fixed and finds the kick angle that puts the injection (the burnout of
/// the last stage) at a target: its radius (the paper's Table 3: 6649.7 km), its
/// altitude above the reference sphere, or the perigee radius of the orbit it
/// starts.
///
/// The search does not need a bracket from the caller. It scans the kick angle over
/// a wide range on a geometric grid of whole simulations, takes a sign change of the
/// residual (achieved minus target) and closes it with Brent's method. Every flight
/// orders itself on that grid, also one that does not reach orbit: a flight whose
/// last stage burns out on a suborbital or escape trajectory still has an injection
/// radius, altitude and (two-body) perigee radius; a flight that hits the ground
/// before the last burnout (too large a kick: the gravity turn bends it into the
/// ground) counts as an injection at the surface with its perigee at the centre.

#include <functional>
#include <string>

#include "ascendo/sim/mission.hpp"
#include "ascendo/sim/simulator.hpp"

namespace ascendo {

enum class CalibrationTargetKind {
  kRadius,    ///< injection radius from the Earth's centre
  kAltitude,  ///< injection altitude above the surface (the sphere's r − Re; geodetic on the ellipsoid)
  kPerigee,   ///< perigee radius of the osculating two-body orbit at injection
};
/// "radius", "altitude", "perigee".
const char* to_string(CalibrationTargetKind k);

/// What the calibrated flight must reach; SI (metres).
struct CalibrationTarget {
  CalibrationTargetKind kind = CalibrationTargetKind::kRadius;
  double value_m = 0.0;  ///< the radius, the altitude or the perigee radius

  static CalibrationTarget radius(double r_m) { return {CalibrationTargetKind::kRadius, r_m}; }
  static CalibrationTarget altitude(double h_m) { return {CalibrationTargetKind::kAltitude, h_m}; }
  static CalibrationTarget perigee(double rp_m) { return {CalibrationTargetKind::kPerigee, rp_m}; }

  /// The achieved value of this kind in a simulated flight (see the file comment for
  /// a flight that never reaches its last burnout).
  double achieved_m(const EarthModel& earth, const SimulationResult& r) const;
  /// Throws InputError(source, key, ...) for a target below the surface (radius or
  /// perigee at most the Earth's radius, altitude at most 0) or a value over 100 000 km.
  void validate(const EarthModel& earth, const std::string& source, const std::string& key) const;
};

/// Which solution to return where several kicks reach the target (a perigee target
/// usually has two: the perigee rises with the kick to a maximum and falls again).
enum class KickBranch {
  kLofted,     ///< the smallest kick: the higher, steeper trajectory
  kDepressed,  ///< the largest kick: the lower, flatter trajectory
};
const char* to_string(KickBranch b);  ///< "lofted", "depressed"

/// One simulation of the search, as `calibrate_kick` reports it to a progress callback.
struct CalibrationStep {
  int simulation = 0;           ///< 1, 2, ... (the scan for a bracket, then the root find)
  double kick_angle_deg = 0.0;
  double residual_m = 0.0;      ///< achieved minus target (see CalibrationTarget::achieved_m)
  CalibrationTargetKind kind = CalibrationTargetKind::kRadius;
};

struct CalibrationOptions {
  double min_kick_deg = 0.01;  ///< the scanned range of kick angles
  double max_kick_deg = 45.0;
  int scan_points = 40;        ///< grid intervals, geometric from min to max
  double tol_deg = 1e-9;       ///< Brent's tolerance on the kick angle
  double tol_m = 1.0;          ///< the calibrated flight must be this close to the target
  KickBranch branch = KickBranch::kLofted;
  /// Called after each simulation of the scan and of the root find, when set (the
  /// check flight of the calibrated kick is not reported).
  std::function<void(const CalibrationStep&)> progress;

  /// Throws InputError("calibration options", key, ...) unless 0 < min < max < 90,
  /// 2 <= scan_points <= 10000, tol_deg > 0 and tol_m > 0.
  void validate() const;
};

struct KickCalibration {
  CalibrationTarget target;
  double kick_angle_deg = 0.0;
  FlightPoint injection;      ///< the injection of the calibrated flight
  double achieved_m = 0.0;    ///< the target quantity the calibrated flight reaches
  double error_m = 0.0;       ///< achieved_m - target.value_m
  int simulations = 0;        ///< whole simulations run
  bool converged = false;
  /// Why it did not converge (empty when it did): the root find stopped, the
  /// calibrated flight does not reach orbit, or it misses the target by more than
  /// `tol_m`.
  std::string failure;
};

/// The kick angle for which the flight reaches `target`, found without a bracket
/// (see the file comment). Throws InputError for an invalid target, options or
/// mission, and SolveError when no kick in the scanned range reaches the target
/// (its message gives the range of the achieved quantity over the scan).
/// `converged` is true only for a flight that reaches orbit within `tol_m` of the
/// target; otherwise `failure` says why (a caller must not present the kick as
/// calibrated).
KickCalibration calibrate_kick(const Mission& mission, const SimOptions& sim, const CalibrationTarget& target,
                               const CalibrationOptions& options = {});

/// The kick angle in [lo_deg, hi_deg] for which the injection radius equals
/// `target_radius_m`: calibrate_kick with a radius target over that range.
KickCalibration calibrate_kick_angle(const Mission& mission, const SimOptions& options,
                                     double target_radius_m, double lo_deg = 0.01,
                                     double hi_deg = 45.0, double tol_deg = 1e-9);

}  // namespace ascendo
