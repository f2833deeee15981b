#pragma once
/// \file
/// Payload capability over a grid of circular target orbits:
///
///     PayloadMap map = opt::payload_map(mission, request);
///
/// Every point (altitude, inclination) is a maximum-payload run of the optimisation
/// pipeline (opt/optimize.hpp) to that circular orbit, verified by its CVODE re-flight
/// exactly as `optimize` verifies it; a point whose re-flight misses the target has its
/// status and no payload. The points are solved along each inclination's altitudes in
/// increasing order and each one starts from its neighbour's primal-dual solution
/// (WarmStart, opt/solver.hpp): the previous altitude's (from the third verified point
/// of a curve on, the last two solutions extrapolated to this altitude), or for the
/// first altitude the previous inclination's first point, with the payload extrapolated
/// from the last two answers. A warm start from which Ipopt does not converge falls back to the simulated
/// guess inside the pipeline. The warm points share one Ipopt application
/// (SolverSession, opt/solver.hpp; PayloadMapRequest::base.solver.session, made when
/// none is given): a solve of the same layout re-optimises it with its spaces and MUMPS's
/// symbolic analysis instead of building them again. With `warm_start` false every
/// point is solved as a lone `optimize` would solve it (the measure of what the warm
/// starts save).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ascendo/opt/optimize.hpp"

namespace ascendo::opt {

struct PayloadMapRequest {
  /// Everything but the target and the objective (set per point: a circular orbit,
  /// maximum payload). Its models are loaded once for all points when empty.
  OptimizeRequest base;
  std::vector<double> altitudes_km;      ///< circular altitudes, above the Earth model's radius
  /// Target inclinations (the ascent may yaw, ProgramOptions::allow_yaw); empty: the
  /// plane the launch azimuth gives, one curve.
  std::vector<double> inclinations_deg;
  bool warm_start = true;
  /// With `warm_start`: a point after the second verified point of its curve starts
  /// from the last two solutions extrapolated linearly in the altitude (primal and
  /// multipliers, the bound multipliers kept non-negative), a secant predictor of the
  /// continuation along the curve; false: from the last solution alone.
  bool secant_predictor = true;
  /// The most points one map may ask for (altitudes × inclinations).
  static constexpr std::size_t kMaxPoints = 2000;

  /// Throws InputError (file "payload map", key the field) for an empty or non-finite
  /// list, too many points, and every point's target the pipeline would reject.
  void validate(const Mission& mission) const;
};

struct PayloadMapPoint {
  double altitude_km = 0.0;
  std::optional<double> inclination_deg;  ///< the target's; none without an inclination list
  /// OptimizeReport::status ("solved" when verified), or "not_started" when the point's
  /// start or guess could not be made (a flight that never meets the program's
  /// assumptions at this orbit); `message` then says why.
  std::string status;
  std::string message;
  std::optional<double> payload_kg;       ///< only for a verified point
  std::optional<OrbitalElements> reflown_orbit;  ///< the re-flight's, when there is one
  int iterations = 0;                     ///< Ipopt iterations, summed over the point's solves
  int solves = 0;
  bool warm_started = false;              ///< the point's first solve started from a neighbour
  /// Solves that re-optimised the map's kept Ipopt application (SolverSession) instead of
  /// setting one up; 0 with `warm_start` false.
  int reused_solves = 0;
  double solve_s = 0.0;                   ///< Ipopt's wall time, summed
  double wall_s = 0.0;                    ///< the whole point: guesses, solves, re-flight
};

struct PayloadMap {
  std::vector<PayloadMapPoint> points;    ///< inclination-major, altitudes increasing
  double total_wall_s = 0.0;
};

/// Solves every point (see the file comment); `on_point`, when set, is called after each.
/// Throws InputError for invalid input; a point that fails is a point, not an exception.
PayloadMap payload_map(const Mission& mission, const PayloadMapRequest& request,
                       const std::function<void(const PayloadMapPoint&)>& on_point = {});

/// The altitudes A, A+STEP, ... up to B (B included within 1e-9 STEP). Throws
/// InputError(file, key) when A or B or STEP is not finite, STEP <= 0, A > B, or the
/// list would exceed PayloadMapRequest::kMaxPoints.
std::vector<double> altitude_range(double first, double last, double step, const std::string& file,
                                   const std::string& key);

}  // namespace ascendo::opt
