#pragma once
/// \file
/// Liquid-engine thrust: the pressure term of the thrust and a throttle schedule.
///
/// Thrust of a nozzle with exit area A_e at ambient pressure p_a:
///     T(p_a) = ṁ·v_e,vac − p_a·A_e = T_vac − p_a·A_e,
/// with v_e,vac = g0·Isp_vac the vacuum effective exhaust velocity (momentum thrust
/// plus the exit-pressure thrust p_e·A_e). The mass flow does not depend on p_a, so
/// Isp(p_a) = Isp_vac − p_a·A_e/(g0·ṁ). A sea-level specific impulse Isp_sl, quoted
/// at the standard sea-level pressure p_sl = 101325 Pa, therefore fixes the exit area:
///     A_e = (Isp_vac − Isp_sl)·g0·ṁ / p_sl.
/// A throttle fraction τ scales the mass flow and the vacuum thrust, τ·ṁ and τ·T_vac;
/// the exit area stays, so T = τ·T_vac − p_a·A_e (constant v_e,vac when throttled).

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/core/scalar.hpp"

namespace ascendo {

/// Sea-level pressure at which a sea-level specific impulse is quoted, Pa.
inline constexpr double kIspSeaLevelPressure_Pa = 101325.0;

/// Exit area (m²) that makes an engine of mass flow `mdot_kgps` deliver `isp_sl_s` at
/// kIspSeaLevelPressure_Pa and `isp_vac_s` in vacuum (file comment).
inline double exit_area_from_isp_m2(double isp_vac_s, double isp_sl_s, double mdot_kgps) {
  return (isp_vac_s - isp_sl_s) * kG0_mps2 * mdot_kgps / kIspSeaLevelPressure_Pa;
}

/// T_vac − p_a·A_e. An exit area of 0 returns the vacuum thrust itself (the paper's
/// motors: one exhaust velocity, no pressure term).
template <class T>
T thrust_at_pressure(const T& vacuum_thrust_N, double exit_area_m2, const T& ambient_pressure_pa) {
  if (exit_area_m2 == 0.0) return vacuum_thrust_N;
  return vacuum_thrust_N - exit_area_m2 * ambient_pressure_pa;
}

/// A throttle schedule: fraction τ of full thrust against the time since the stage's
/// ignition, linear between the points, the last fraction held after the last point.
/// The first point is at t = 0; times strictly increase; every fraction lies in (0, 1].
/// Empty: full throttle throughout.
class ThrottleSchedule {
 public:
  ThrottleSchedule() = default;
  /// Throws InputError (file, key) for a schedule breaking the rules above.
  ThrottleSchedule(std::vector<std::pair<double, double>> points, const std::string& file, const std::string& key)
      : points_(std::move(points)) {
    validate(file, key);
  }

  bool empty() const { return points_.empty(); }
  const std::vector<std::pair<double, double>>& points() const { return points_; }

  /// A dense schedule: a throttle program sampled at many points (the optimiser's,
  /// linear between its collocation points), whose corners are not burn-phase
  /// boundaries (Vehicle::burn_phases); the integrator steps over its small kinks.
  static ThrottleSchedule dense(std::vector<std::pair<double, double>> points, const std::string& file,
                                const std::string& key) {
    ThrottleSchedule s(std::move(points), file, key);
    s.dense_ = true;
    return s;
  }
  bool is_dense() const { return dense_; }

  /// This schedule until `switch_s` after the ignition, then `samples` (time after the
  /// ignition, τ; times increasing from switch_s on), as a dense schedule: the throttle
  /// a flight from the optimiser's start (the end of the pitch kick) flies.
  ThrottleSchedule followed_by(double switch_s, const std::vector<std::pair<double, double>>& samples,
                               const std::string& file, const std::string& key) const {
    std::vector<std::pair<double, double>> p;
    const double hold_s = switch_s - 1e-3;  // the schedule's last value, 1 ms before the switch
    if (hold_s > 0.0) {
      for (const auto& q : points_)
        if (q.first < hold_s) p.push_back(q);
      if (p.empty()) p.emplace_back(0.0, at(0.0));
      p.emplace_back(hold_s, at(hold_s));
    }
    for (const auto& q : samples)
      if (p.empty() || q.first > p.back().first) p.push_back(q);
    if (!p.empty()) p.front().first = 0.0;
    return dense(std::move(p), file, key);
  }

  void validate(const std::string& file, const std::string& key) const {
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double t = points_[i].first, f = points_[i].second;
      const std::string at = "point " + std::to_string(i + 1) + " ";
      if (!std::isfinite(t)) throw InputError(file, key, at + "has a time that is not finite");
      if (i == 0 && t != 0.0)
        throw InputError(file, key, "the first point must be at 0 s (the ignition), got " + number_text(t) + " s");
      if (i > 0 && !(t > points_[i - 1].first))
        throw InputError(file, key, at + "at " + number_text(t) + " s: the times must increase strictly (previous " +
                                        number_text(points_[i - 1].first) + " s)");
      if (!(f > 0.0 && f <= 1.0))
        throw InputError(file, key, at + "has the throttle fraction " + number_text(f) + ", outside (0, 1]");
    }
  }

  /// τ at `t_s` seconds after the ignition (1 when empty). The interval is chosen
  /// from value_of(t); the interpolation is evaluated in T.
  template <class T>
  T at(const T& t_s) const {
    if (points_.empty()) return T(1.0);
    const double tv = value_of(t_s);
    if (tv <= points_.front().first) return T(points_.front().second + 0.0 * t_s);
    for (std::size_t i = 1; i < points_.size(); ++i) {
      if (tv < points_[i].first) {
        const auto& a = points_[i - 1];
        const auto& b = points_[i];
        const double slope = (b.second - a.second) / (b.first - a.first);
        return T(a.second + slope * (t_s - a.first));
      }
    }
    return T(points_.back().second + 0.0 * t_s);
  }

  /// Smallest fraction of the schedule (1 when empty).
  double minimum() const {
    double m = 1.0;
    for (const auto& p : points_) m = std::fmin(m, p.second);
    return m;
  }

  /// ∫₀ᵗ τ dt, the full-throttle-equivalent seconds burnt by `t_s` after ignition.
  double integral(double t_s) const {
    if (points_.empty()) return t_s;
    double sum = 0.0;
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const auto& a = points_[i - 1];
      const auto& b = points_[i];
      if (t_s <= a.first) return sum;
      const double t1 = std::fmin(t_s, b.first);
      const double f1 = a.second + (b.second - a.second) * (t1 - a.first) / (b.first - a.first);
      sum += 0.5 * (a.second + f1) * (t1 - a.first);
      if (t_s <= b.first) return sum;
    }
    return sum + points_.back().second * (t_s - points_.back().first);
  }

  /// The time after ignition at which integral() reaches `equivalent_s` (> 0): the
  /// burn time of a stage holding `equivalent_s` seconds of full-throttle propellant.
  double time_for_integral(double equivalent_s) const {
    if (points_.empty()) return equivalent_s;
    double sum = 0.0;
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const auto& a = points_[i - 1];
      const auto& b = points_[i];
      const double piece = 0.5 * (a.second + b.second) * (b.first - a.first);
      if (sum + piece >= equivalent_s) {
        // Solve a.f·s + k·s²/2 = rest for s in [0, b.t − a.t], k the slope.
        const double rest = equivalent_s - sum;
        const double k = (b.second - a.second) / (b.first - a.first);
        double s;
        if (std::fabs(k) < 1e-15) {
          s = rest / a.second;
        } else {
          const double disc = std::fmax(0.0, a.second * a.second + 2.0 * k * rest);
          s = 2.0 * rest / (a.second + std::sqrt(disc));  // the root continuous at k → 0
        }
        return a.first + s;
      }
      sum += piece;
    }
    return points_.back().first + (equivalent_s - sum) / points_.back().second;
  }

 private:
  std::vector<std::pair<double, double>> points_;
  bool dense_ = false;
};

}  // namespace ascendo
