#pragma once
/// \file
/// A tabulated steering program: time → pitch and yaw of the thrust, flown by the
/// simulator in place of the gravity turn (the file `ascendo optimize --csv` writes
/// as pitch_program.csv is one; io/table_csv.hpp reads them).
///
/// Angles: pitch from the local vertical (0: straight up), yaw the heading of the
/// thrust's horizontal part from north towards east, both at the vehicle's current
/// position: u = cos θ û + sin θ (sin ψ ê + cos ψ n̂), with the local axes of the
/// mission's Earth (local_axes_eci(earth, ...): radial on the sphere, the geodetic
/// vertical on the ellipsoid), the axes in which the optimiser writes its program.
///
/// Payload: a table may state the payload it was made for, in a header comment line
/// `# payload_kg = 252.4` (the pitch_program.csv of `ascendo optimize --csv` does).
/// A program optimised for one payload reaches its orbit only with that payload, so
/// a mission given such a table flies it (Mission::set_steering_table).
///
/// Interpolation: monotone piecewise-cubic Hermite (PCHIP) in time on pitch and on
/// yaw separately (the yaw unwrapped, so that 359° → 1° passes through north): node
/// slopes are the Fritsch–Butland weighted harmonic mean of the neighbouring secants
/// (zero where they change sign), the end nodes take their secant. It passes through
/// the rows, does not overshoot them, and is C1, so continuous as SteeringLaw requires
/// within a burn phase; on smooth programs its error falls as the cube of the row
/// spacing (linear interpolation's as the square). A table stating `# interpolation =
/// collocation` (TableInterpolation::kCollocation; the optimiser's file does) instead
/// holds the nodes and midpoints of collocation segments, three rows to a segment with
/// its end rows shared (2n + 1 rows per burn), and flies through each segment the
/// quadratic through its three rows, the Hermite–Simpson control interpolant the
/// optimiser's re-flight flies (PhaseTrajectory::control_at): continuous, with a kink at
/// the nodes. Rows may carry a burn phase number (the `burn` column of
/// the optimiser's file, Vehicle::burn_phases in firing order): phase k then flies
/// its own rows, and a time shared by the end of one burn and the start of the next
/// is not ambiguous. Without it one table serves every phase.
///
/// Where it starts: a table whose first row is at t = 0 is flown from lift-off at
/// rest (it replaces the vertical rise, the kick and any initial speed and flight
/// angle of the pitch program); otherwise the simulator flies the case's rise and
/// kick and hands the thrust to the table at the end of the kick. Before a phase's
/// first row its first direction holds; after its last row the last pitch and yaw
/// hold (`TableEnd::kHold`), or the thrust follows the Earth-relative velocity
/// (`kGravityTurn`: the gravity turn of the pitch program; the switch is a jump the
/// integrator steps through).

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/core/types.hpp"
#include "ascendo/dynamics/ascent.hpp"
#include "ascendo/dynamics/cartesian.hpp"

namespace ascendo {

enum class TableEnd { kHold, kGravityTurn };

/// How the rows of a steering table are interpolated in time (see above).
enum class TableInterpolation { kPchip, kCollocation };
/// "pchip" or "collocation"; throws InputError(file, key, ...) otherwise.
inline TableInterpolation table_interpolation_from_string(const std::string& s, const std::string& file,
                                                          const std::string& key) {
  if (s == "pchip") return TableInterpolation::kPchip;
  if (s == "collocation") return TableInterpolation::kCollocation;
  throw InputError(file, key, "unknown value '" + s + "' (expected pchip or collocation)");
}

/// The bounds the throttle of a stage was chosen within (`# throttle_bounds = K, MIN,
/// MAX` in the optimiser's file): the interpolated throttle is held within them, as the
/// optimiser's re-flight holds its control interpolant.
/// "hold" or "gravity_turn"; throws InputError(file, key, ...) otherwise.
inline TableEnd table_end_from_string(const std::string& s, const std::string& file, const std::string& key) {
  if (s == "hold") return TableEnd::kHold;
  if (s == "gravity_turn") return TableEnd::kGravityTurn;
  throw InputError(file, key, "unknown value '" + s + "' (expected hold or gravity_turn)");
}

struct SteeringTable {
  std::string source;             ///< the file, for messages
  std::vector<double> t_s;        ///< mission time
  std::vector<double> pitch_deg;  ///< from the local vertical
  std::vector<double> yaw_deg;    ///< heading, unwrapped (consecutive rows differ by at most 180°)
  std::vector<int> burn;          ///< 1-based burn phase of each row, or empty (every phase)
  std::optional<double> payload_kg;  ///< the payload the table was made for (none: not stated)
  /// Optional `throttle` column: the throttle τ of each row, flown by the stages named
  /// in `throttled_stages` (header comments `# throttled_stage = K`, 1-based), whose
  /// rows it replaces their schedule with (Mission::set_steering_table); the other
  /// stages keep theirs.
  std::vector<double> throttle;
  std::vector<int> throttled_stages;
  struct ThrottleBounds {
    int stage = 0;  ///< 1-based, one of throttled_stages
    double min = 0.0, max = 1.0;
  };
  std::vector<ThrottleBounds> throttle_bounds;  ///< none for a stage: (0, 1]
  TableInterpolation interpolation = TableInterpolation::kPchip;
  TableEnd after_end = TableEnd::kHold;

  /// Throws InputError(source, ...) for an empty table, columns of different
  /// lengths, a value that is not finite, a pitch outside [0°, 180°], burn numbers
  /// that do not start at 1 and rise by steps of 1, times that do not increase
  /// strictly within a burn or go back from one burn to the next, collocation rows not
  /// in segments of three, throttle bounds of a stage the table does not throttle or
  /// outside 0 < min <= max <= 1.
  void validate() const {
    const std::size_t n = t_s.size();
    if (n == 0) throw InputError(source, "rows", "a steering table needs at least one row");
    if (pitch_deg.size() != n || yaw_deg.size() != n || (!burn.empty() && burn.size() != n) ||
        (!throttle.empty() && throttle.size() != n))
      throw InputError(source, "rows", "the columns have different lengths");
    if (throttle.empty() != throttled_stages.empty() || (!throttle.empty() && burn.empty()))
      throw InputError(source, "column throttle",
                       "a throttle column needs the burn column and `# throttled_stage = K` header lines, and they it");
    for (const ThrottleBounds& b : throttle_bounds) {
      const std::string key = "throttle_bounds of stage " + std::to_string(b.stage);
      if (std::find(throttled_stages.begin(), throttled_stages.end(), b.stage) == throttled_stages.end())
        throw InputError(source, key, "the stage is not a throttled_stage of the table");
      if (!(b.min > 0.0 && b.min <= b.max && b.max <= 1.0))
        throw InputError(source, key, "must satisfy 0 < min <= max <= 1, got " + number_text(b.min) + ", " + number_text(b.max));
    }
    if (interpolation == TableInterpolation::kCollocation)
      for (std::size_t lo = 0; lo < n;) {
        std::size_t hi = lo + 1;
        while (hi < n && !burn.empty() && burn[hi] == burn[lo]) ++hi;
        if (burn.empty()) hi = n;
        if ((hi - lo) % 2 == 0 || hi - lo < 3)
          throw InputError(source, "interpolation",
                           "collocation rows come in segments of three (node, midpoint, node; 2n + 1 rows a burn), " +
                               (burn.empty() ? std::string("the table has ") : "burn " + std::to_string(burn[lo]) + " has ") +
                               std::to_string(hi - lo));
        lo = hi;
      }
    for (std::size_t i = 0; i < throttle.size(); ++i)
      if (!(throttle[i] > 0.0 && throttle[i] <= 1.0))
        throw InputError(source, "row " + std::to_string(i + 1) + ", column throttle",
                         "must lie in (0, 1], got " + number_text(throttle[i]));
    for (std::size_t i = 0; i < n; ++i) {
      const std::string row = "row " + std::to_string(i + 1);
      if (!std::isfinite(t_s[i])) throw InputError(source, row + ", column t_s", "is not a finite number");
      if (!std::isfinite(pitch_deg[i])) throw InputError(source, row + ", column pitch_deg", "is not a finite number");
      if (!std::isfinite(yaw_deg[i])) throw InputError(source, row + ", column yaw_deg", "is not a finite number");
      if (!(pitch_deg[i] >= 0.0 && pitch_deg[i] <= 180.0))
        throw InputError(source, row + ", column pitch_deg", "must lie in [0, 180] deg, got " + number_text(pitch_deg[i]));
      if (!(t_s[i] >= 0.0 && t_s[i] <= 1e7))
        throw InputError(source, row + ", column t_s", "must lie in [0, 1e7] s, got " + number_text(t_s[i]));
      const bool same_burn = i > 0 && (burn.empty() || burn[i] == burn[i - 1]);
      if (!burn.empty()) {
        const int expect = i == 0 ? 1 : burn[i - 1];
        if (!(burn[i] == expect || (i > 0 && burn[i] == expect + 1)))
          throw InputError(source, row + ", column burn",
                           "burn numbers must start at 1 and rise by 1, got " + std::to_string(burn[i]));
      }
      if (same_burn && !(t_s[i] > t_s[i - 1]))
        throw InputError(source, row + ", column t_s",
                         "times must increase strictly, got " + number_text(t_s[i]) + " after " + number_text(t_s[i - 1]));
      if (i > 0 && !same_burn && t_s[i] < t_s[i - 1])
        throw InputError(source, row + ", column t_s",
                         "burn " + std::to_string(burn[i]) + " starts before burn " + std::to_string(burn[i - 1]) + " ends");
    }
  }

  /// Makes each yaw differ from the previous row's by at most 180° (adding whole
  /// turns), so that interpolation takes the short way round.
  void unwrap_yaw() {
    for (std::size_t i = 1; i < yaw_deg.size(); ++i) {
      const double d = yaw_deg[i] - yaw_deg[i - 1];
      yaw_deg[i] -= 360.0 * std::round(d / 360.0);
    }
  }

  /// The number of burn phases the table names (0: one table for every phase).
  int burns() const { return burn.empty() ? 0 : burn.back(); }
  /// Flown from lift-off (first row at t = 0).
  bool from_liftoff() const { return !t_s.empty() && t_s.front() <= 0.0; }

  /// The thrust direction (ECI unit vector) for the vehicle in state x at time t
  /// during burn phase `phase` (1-based).
  Vec3<double> direction(const EarthModel& earth, double t, const Vec7<double>& x, int phase) const {
    std::size_t lo = 0, hi = t_s.size();  // the rows [lo, hi) of this phase
    if (!burn.empty()) {
      lo = static_cast<std::size_t>(std::lower_bound(burn.begin(), burn.end(), phase) - burn.begin());
      hi = static_cast<std::size_t>(std::upper_bound(burn.begin(), burn.end(), phase) - burn.begin());
      ASCENDO_CHECK(lo < hi, "a steering table without rows for a burn phase it is flown in");
    }
    const Vec3<double> r = x.head<3>();
    double pitch, yaw;
    if (t <= t_s[lo]) {
      pitch = pitch_deg[lo];
      yaw = yaw_deg[lo];
    } else if (t >= t_s[hi - 1]) {
      if (after_end == TableEnd::kGravityTurn) {
        const Vec3<double> v = relative_velocity(earth, r, Vec3<double>(x.segment<3>(3)));
        const double n = v.norm();
        return n > 0.0 ? Vec3<double>(v / n) : r.normalized();
      }
      pitch = pitch_deg[hi - 1];
      yaw = yaw_deg[hi - 1];
    } else {
      const std::size_t k =
          static_cast<std::size_t>(std::upper_bound(t_s.begin() + static_cast<long>(lo),
                                                    t_s.begin() + static_cast<long>(hi), t) - t_s.begin()) - 1;
      pitch = value(pitch_deg, lo, hi, k, t);
      yaw = value(yaw_deg, lo, hi, k, t);
    }
    Vec3<double> up, east, north;
    local_axes_eci(earth, r, up, east, north);
    const double th = deg_to_rad(pitch), ps = deg_to_rad(yaw);
    return std::cos(th) * up + std::sin(th) * (std::sin(ps) * east + std::cos(ps) * north);
  }

  /// The throttle column of rows [lo, hi) (one burn's, times increasing) interpolated
  /// like the angles and held within [tau_min, tau_max], sampled `per_interval` times
  /// between rows (collocation rows: 2 per_interval times a segment, evenly over it):
  /// (t, τ) pairs from t_s[lo] to t_s[hi − 1], for a dense ThrottleSchedule.
  std::vector<std::pair<double, double>> throttle_samples(std::size_t lo, std::size_t hi, int per_interval,
                                                          double tau_min = 1e-6, double tau_max = 1.0) const {
    std::vector<std::pair<double, double>> out;
    const std::size_t step = interpolation == TableInterpolation::kCollocation ? 2 : 1;
    const int n = per_interval * static_cast<int>(step);
    for (std::size_t k = lo; k + step < hi; k += step)
      for (int i = 0; i < n; ++i) {
        const double t = t_s[k] + (t_s[k + step] - t_s[k]) * i / n;
        const std::size_t row = step == 2 && 2 * i >= n ? k + 1 : k;  // the interval holding t
        out.emplace_back(t, std::clamp(value(throttle, lo, hi, row, t), tau_min, tau_max));
      }
    out.emplace_back(t_s[hi - 1], std::clamp(throttle[hi - 1], tau_min, tau_max));
    return out;
  }

  /// The bounds of the throttle of 1-based stage `stage` ((1e-6, 1) without any).
  std::pair<double, double> throttle_range(int stage) const {
    for (const ThrottleBounds& b : throttle_bounds)
      if (b.stage == stage) return {b.min, b.max};
    return {1e-6, 1.0};
  }

 private:
  // PCHIP slope of y at row k of the block [lo, hi).
  double slope(const std::vector<double>& y, std::size_t lo, std::size_t hi, std::size_t k) const {
    const auto secant = [&](std::size_t i) { return (y[i + 1] - y[i]) / (t_s[i + 1] - t_s[i]); };
    if (k == lo) return secant(k);
    if (k + 1 == hi) return secant(k - 1);
    const double d0 = secant(k - 1), d1 = secant(k);
    if (!(d0 * d1 > 0.0)) return 0.0;
    const double h0 = t_s[k] - t_s[k - 1], h1 = t_s[k + 1] - t_s[k];
    const double w1 = 2.0 * h1 + h0, w2 = h1 + 2.0 * h0;
    return (w1 + w2) / (w1 / d0 + w2 / d1);
  }
  // y of the block [lo, hi) at t in [t_k, t_{k+1}], by the table's interpolation.
  double value(const std::vector<double>& y, std::size_t lo, std::size_t hi, std::size_t k, double t) const {
    if (interpolation == TableInterpolation::kPchip) return hermite(y, lo, hi, k, t);
    // The segment's rows a (node), m (midpoint), b (node); the Lagrange quadratic through them.
    const std::size_t a = lo + 2 * ((k - lo) / 2), m = a + 1, b = a + 2;
    const double ta = t_s[a], tm = t_s[m], tb = t_s[b];
    return y[a] * (t - tm) * (t - tb) / ((ta - tm) * (ta - tb)) + y[m] * (t - ta) * (t - tb) / ((tm - ta) * (tm - tb)) +
           y[b] * (t - ta) * (t - tm) / ((tb - ta) * (tb - tm));
  }
  // The cubic Hermite interpolant of y on [t_k, t_{k+1}] at t.
  double hermite(const std::vector<double>& y, std::size_t lo, std::size_t hi, std::size_t k, double t) const {
    const double h = t_s[k + 1] - t_s[k], u = (t - t_s[k]) / h, v = 1.0 - u;
    return (1.0 + 2.0 * u) * v * v * y[k] + u * v * v * h * slope(y, lo, hi, k) + u * u * (3.0 - 2.0 * u) * y[k + 1] -
           u * u * v * h * slope(y, lo, hi, k + 1);
  }
};

}  // namespace ascendo
