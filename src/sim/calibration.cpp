#include "ascendo/sim/calibration.hpp"

#include <cmath>
#include <cstdio>

#include "ascendo/core/error.hpp"
#include "ascendo/core/root_find.hpp"

namespace ascendo {

KickCalibration calibrate_kick_angle(const Mission& mission, const SimOptions& options,
                                     double target_radius_m, double lo_deg, double hi_deg,
                                     double tol_deg) {
  if (!(lo_deg > 0.0 && hi_deg > lo_deg && hi_deg < 90.0)) {
    throw InputError("", "kick angle range", "needs 0 < lo < hi < 90 degrees");
  }
  SimOptions o = options;
  o.propagate_stages = false;
  o.output_step_s = 0.0;
  Mission m = mission;
  KickCalibration cal;
  auto residual = [&](double kick_deg) {
    m.pitch.kick_angle_deg = kick_deg;
    ++cal.simulations;
    const SimulationResult r = simulate(m, o);
    const double radius = r.injection ? r.injection->r_m : m.earth.radius_m;
    return radius - target_radius_m;
  };
  // Scan upwards for the first sign change (+ too shallow a kick, - too steep).
  const int n = 48;
  const double ratio = std::pow(hi_deg / lo_deg, 1.0 / n);
  double a = lo_deg, fa = residual(a);
  double b = a, fb = fa;
  bool bracketed = false;
  for (int k = 1; k <= n; ++k) {
    b = lo_deg * std::pow(ratio, k);
    fb = residual(b);
    if (fa > 0.0 && fb <= 0.0) {
      bracketed = true;
      break;
    }
    a = b;
    fa = fb;
  }
  if (!bracketed) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "no kick angle in [%g, %g] deg puts the injection at r = %.1f km",
                  lo_deg, hi_deg, target_radius_m / 1e3);
    throw SolveError(buf);
  }
  const RootResult root = brent_root(residual, a, b, tol_deg);
  m.pitch.kick_angle_deg = root.x;
  const SimulationResult r = simulate(m, o);
  ++cal.simulations;
  cal.kick_angle_deg = root.x;
  // Converged only for a flight that reaches orbit at the target radius (Brent's
  // bracket can also close on a jump of the residual, e.g. the edge of a crash).
  cal.converged = root.converged && r.reached_orbit() && r.injection.has_value() &&
                  std::fabs(r.injection->r_m - target_radius_m) <= 1.0;
  if (r.injection) {
    cal.injection = *r.injection;
    cal.radius_error_m = r.injection->r_m - target_radius_m;
  }
  char buf[256];
  if (!root.converged) {
    std::snprintf(buf, sizeof buf, "the root find stopped after %d simulations without converging", cal.simulations);
    cal.failure = buf;
  } else if (!r.reached_orbit() || !r.injection) {
    cal.failure = "the calibrated flight does not reach orbit: " + r.termination;
  } else if (!cal.converged) {
    std::snprintf(buf, sizeof buf, "the calibrated flight misses the radius by %.3g m (more than 1 m)",
                  cal.radius_error_m);
    cal.failure = buf;
  }
  return cal;
}

}  // namespace ascendo
