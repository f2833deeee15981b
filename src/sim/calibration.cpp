#include "ascendo/sim/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/core/root_find.hpp"

namespace ascendo {

const char* to_string(CalibrationTargetKind k) {
  switch (k) {
    case CalibrationTargetKind::kRadius: return "radius";
    case CalibrationTargetKind::kAltitude: return "altitude";
    case CalibrationTargetKind::kPerigee: return "perigee";
  }
  return "?";
}

const char* to_string(KickBranch b) { return b == KickBranch::kLofted ? "lofted" : "depressed"; }

double CalibrationTarget::achieved_m(const EarthModel& earth, const SimulationResult& r) const {
  // A flight that never reaches its last burnout was bent into the ground by too
  // large a kick: it counts as an injection at the surface, perigee at the centre.
  switch (kind) {
    case CalibrationTargetKind::kRadius: return r.injection ? r.injection->r_m : earth.radius_m;
    // The reported altitude: r - Re on the sphere, geodetic on the ellipsoid.
    case CalibrationTargetKind::kAltitude: return r.injection ? r.injection->altitude_m : 0.0;
    case CalibrationTargetKind::kPerigee: return r.injection && r.orbit ? r.orbit->perigee_radius_m() : 0.0;
  }
  return 0.0;
}

void CalibrationTarget::validate(const EarthModel& earth, const std::string& source, const std::string& key) const {
  constexpr double kMaxRadius_m = 1e8;  // 100 000 km: far beyond any injection a pitch kick can reach
  if (!std::isfinite(value_m)) throw InputError(source, key, "must be a finite number");
  const double r = kind == CalibrationTargetKind::kAltitude ? earth.radius_m + value_m : value_m;
  if (!(r > earth.radius_m)) {
    throw InputError(source, key,
                     kind == CalibrationTargetKind::kAltitude ? "must be above 0 (the surface of the reference sphere)"
                                                              : "must exceed the Earth radius");
  }
  if (!(value_m <= kMaxRadius_m)) {
    throw InputError(source, key, "must not exceed 100000 km, got " + number_text(value_m / 1e3));
  }
}

void CalibrationOptions::validate() const {
  const std::string src = "calibration options";
  if (!(min_kick_deg > 0.0 && max_kick_deg > min_kick_deg && max_kick_deg < 90.0)) {
    throw InputError(src, "kick angle range", "needs 0 < min < max < 90 degrees");
  }
  if (!(scan_points >= 2 && scan_points <= 10000)) {
    throw InputError(src, "scan_points", "must lie in [2, 10000], got " + std::to_string(scan_points));
  }
  if (!(tol_deg > 0.0)) throw InputError(src, "tol_deg", "must be positive");
  if (!(tol_m > 0.0)) throw InputError(src, "tol_m", "must be positive");
}

namespace {

struct ScanPoint {
  double kick_deg;
  double residual_m;
};

// The bracket [a, b] of one sign change of the scan, on the branch asked for.
struct Bracket {
  ScanPoint a, b;
};

}  // namespace

KickCalibration calibrate_kick(const Mission& mission, const SimOptions& sim, const CalibrationTarget& target,
                               const CalibrationOptions& options) {
  options.validate();
  target.validate(mission.earth, "calibration target", to_string(target.kind));
  SimOptions o = sim;
  o.propagate_stages = false;
  o.output_step_s = 0.0;
  Mission m = mission;
  KickCalibration cal;
  cal.target = target;
  auto residual = [&](double kick_deg) {
    m.pitch.kick_angle_deg = kick_deg;
    ++cal.simulations;
    const double res = target.achieved_m(m.earth, simulate(m, o)) - target.value_m;
    if (options.progress) options.progress({cal.simulations, kick_deg, res, target.kind});
    return res;
  };

  // The scan, from the smallest kick upwards. The lofted branch stops at the first
  // sign change; the depressed branch needs the whole range for the last one.
  const int n = options.scan_points;
  const double ratio = std::pow(options.max_kick_deg / options.min_kick_deg, 1.0 / n);
  std::vector<ScanPoint> scan;
  std::vector<Bracket> brackets;
  for (int k = 0; k <= n; ++k) {
    const double kick = k == n ? options.max_kick_deg : options.min_kick_deg * std::pow(ratio, k);
    scan.push_back({kick, residual(kick)});
    if (k > 0) {
      const ScanPoint& p = scan[scan.size() - 2];
      const ScanPoint& q = scan.back();
      if ((p.residual_m > 0.0) != (q.residual_m > 0.0)) brackets.push_back({p, q});
    }
    if (!brackets.empty() && options.branch == KickBranch::kLofted) break;
  }
  if (brackets.empty()) {
    const auto [lo, hi] = std::minmax_element(scan.begin(), scan.end(), [](const ScanPoint& x, const ScanPoint& y) {
      return x.residual_m < y.residual_m;
    });
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "no kick angle in [%g, %g] deg reaches the injection %s %.3f km: over %d kicks it ranges from "
                  "%.3f km (kick %.4g deg) to %.3f km (kick %.4g deg)",
                  options.min_kick_deg, options.max_kick_deg, to_string(target.kind), target.value_m / 1e3, n + 1,
                  (lo->residual_m + target.value_m) / 1e3, lo->kick_deg, (hi->residual_m + target.value_m) / 1e3,
                  hi->kick_deg);
    throw SolveError(buf);
  }
  const Bracket& br = options.branch == KickBranch::kLofted ? brackets.front() : brackets.back();
  const RootResult root = brent_root(residual, br.a.kick_deg, br.b.kick_deg, options.tol_deg);
  m.pitch.kick_angle_deg = root.x;
  const SimulationResult r = simulate(m, o);
  ++cal.simulations;
  cal.kick_angle_deg = root.x;
  cal.achieved_m = target.achieved_m(m.earth, r);
  cal.error_m = cal.achieved_m - target.value_m;
  if (r.injection) cal.injection = *r.injection;
  // Converged only for a flight that reaches orbit at the target (Brent's bracket can
  // also close on a jump of the residual, e.g. the edge of a crash).
  cal.converged = root.converged && r.reached_orbit() && r.injection.has_value() && std::fabs(cal.error_m) <= options.tol_m;
  char buf[256];
  if (!root.converged) {
    std::snprintf(buf, sizeof buf, "the root find stopped after %d simulations without converging", cal.simulations);
    cal.failure = buf;
  } else if (!r.reached_orbit() || !r.injection) {
    cal.failure = "the calibrated flight does not reach orbit: " + r.termination;
  } else if (!cal.converged) {
    std::snprintf(buf, sizeof buf, "the calibrated flight misses the %s by %.3g m (more than %g m)",
                  to_string(target.kind), cal.error_m, options.tol_m);
    cal.failure = buf;
  }
  return cal;
}

KickCalibration calibrate_kick_angle(const Mission& mission, const SimOptions& options, double target_radius_m,
                                     double lo_deg, double hi_deg, double tol_deg) {
  CalibrationOptions co;
  co.min_kick_deg = lo_deg;
  co.max_kick_deg = hi_deg;
  co.tol_deg = tol_deg;
  return calibrate_kick(mission, options, CalibrationTarget::radius(target_radius_m), co);
}

}  // namespace ascendo
