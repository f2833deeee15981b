// Streaming moments, P² percentiles and impact footprints
// (include/ascendo/sim/dispersion_statistics.hpp).
#include "ascendo/sim/dispersion_statistics.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"

namespace ascendo {

void RunningMoments::add(double x) {
  ++n_;
  const double d = x - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (x - mean_);
}

P2Quantile::P2Quantile(double probability) : p_(probability) {
  ASCENDO_CHECK(probability > 0.0 && probability < 1.0, "a percentile lies strictly between 0 and 1");
  want_ = {1.0, 1.0 + 2.0 * p_, 1.0 + 4.0 * p_, 3.0 + 2.0 * p_, 5.0};
  step_ = {0.0, p_ / 2.0, p_, (1.0 + p_) / 2.0, 1.0};
  pos_ = {1.0, 2.0, 3.0, 4.0, 5.0};
}

void P2Quantile::add(double x) {
  if (n_ < 5) {
    q_[static_cast<std::size_t>(n_++)] = x;
    if (n_ == 5) std::sort(q_.begin(), q_.end());
    return;
  }
  ++n_;
  std::size_t k;
  if (x < q_[0]) {
    q_[0] = x;
    k = 0;
  } else if (x >= q_[4]) {
    q_[4] = std::max(q_[4], x);
    k = 3;
  } else {
    k = 0;
    while (k < 3 && x >= q_[k + 1]) ++k;
  }
  for (std::size_t i = k + 1; i < 5; ++i) pos_[i] += 1.0;
  for (std::size_t i = 0; i < 5; ++i) want_[i] += step_[i];
  for (std::size_t i = 1; i < 4; ++i) {
    const double d = want_[i] - pos_[i];
    if ((d >= 1.0 && pos_[i + 1] - pos_[i] > 1.0) || (d <= -1.0 && pos_[i - 1] - pos_[i] < -1.0)) {
      const double s = d >= 0.0 ? 1.0 : -1.0;
      const double parabolic =
          q_[i] + s / (pos_[i + 1] - pos_[i - 1]) *
                      ((pos_[i] - pos_[i - 1] + s) * (q_[i + 1] - q_[i]) / (pos_[i + 1] - pos_[i]) +
                       (pos_[i + 1] - pos_[i] - s) * (q_[i] - q_[i - 1]) / (pos_[i] - pos_[i - 1]));
      if (q_[i - 1] < parabolic && parabolic < q_[i + 1]) {
        q_[i] = parabolic;
      } else {
        const std::size_t j = s > 0.0 ? i + 1 : i - 1;
        q_[i] += s * (q_[j] - q_[i]) / (pos_[j] - pos_[i]);
      }
      pos_[i] += s;
    }
  }
}

double P2Quantile::value() const {
  if (n_ == 0) return std::numeric_limits<double>::quiet_NaN();
  if (n_ >= 5) return q_[2];
  std::array<double, 5> v = q_;
  const std::size_t n = static_cast<std::size_t>(n_);
  for (std::size_t i = 1; i < n; ++i)  // insertion sort of the first n values
    for (std::size_t j = i; j > 0 && v[j] < v[j - 1]; --j) std::swap(v[j], v[j - 1]);
  const double at = p_ * static_cast<double>(n_ - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min<std::size_t>(lo + 1, n - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

ScalarStatistics::ScalarStatistics() {
  for (double p : kSummaryPercentiles) quantiles_.emplace_back(p);
}

void ScalarStatistics::add(double x) {
  if (!std::isfinite(x)) return;
  moments_.add(x);
  for (P2Quantile& q : quantiles_) q.add(x);
}

double ScalarStatistics::sigma() const { return std::sqrt(moments_.variance()); }

ImpactEllipse covariance_ellipse(const std::array<std::array<double, 2>, 2>& c, double k) {
  // Eigen-decomposition of the symmetric 2x2 [[ee, en], [en, nn]] in closed form.
  const double ee = c[0][0], en = c[0][1], nn = c[1][1];
  const double mid = 0.5 * (ee + nn), half = std::hypot(0.5 * (ee - nn), en);
  const double l1 = std::max(0.0, mid + half), l2 = std::max(0.0, mid - half);
  ImpactEllipse e;
  e.sigma = k;
  e.semi_major_km = k * std::sqrt(l1);
  e.semi_minor_km = k * std::sqrt(l2);
  // Major axis direction (east, north) = (en, l1 - ee) or (l1 - nn, en); from north towards east.
  double de = en, dn = l1 - ee;
  if (std::hypot(de, dn) < std::hypot(l1 - nn, en)) {
    de = l1 - nn;
    dn = en;
  }
  double az = (de == 0.0 && dn == 0.0) ? 0.0 : rad_to_deg(std::atan2(de, dn));
  if (az < 0.0) az += 180.0;
  if (az >= 180.0) az -= 180.0;
  e.orientation_deg = az;
  return e;
}

void ImpactStatistics::FileCloser::operator()(std::FILE* f) const {
  if (f) std::fclose(f);
}

ImpactStatistics::ImpactStatistics(double earth_radius_m) : radius_km_(earth_radius_m / 1e3) {}
ImpactStatistics::~ImpactStatistics() = default;
ImpactStatistics::ImpactStatistics(ImpactStatistics&&) noexcept = default;
ImpactStatistics& ImpactStatistics::operator=(ImpactStatistics&&) noexcept = default;

namespace {
std::array<double, 3> unit_vector(double lat_deg, double lon_deg) {
  const double la = deg_to_rad(lat_deg), lo = deg_to_rad(lon_deg);
  return {std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)};
}
}  // namespace

void ImpactStatistics::add(double lat_deg, double lon_deg) {
  if (!spill_) {
    spill_.reset(std::tmpfile());
    if (!spill_) throw SolveError("impact statistics: cannot create a temporary file for the impact points");
  }
  const double ll[2] = {lat_deg, lon_deg};
  if (std::fwrite(ll, sizeof ll, 1, spill_.get()) != 1)
    throw SolveError("impact statistics: cannot write the temporary file of impact points");
  const std::array<double, 3> p = unit_vector(lat_deg, lon_deg);
  ++n_;
  std::array<double, 3> d;
  for (int i = 0; i < 3; ++i) {
    d[i] = p[i] - mean_[i];
    mean_[i] += d[i] / static_cast<double>(n_);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m2_[i][j] += d[i] * (p[j] - mean_[j]);
}

ImpactSummary ImpactStatistics::finish() const {
  ImpactSummary s;
  s.count = n_;
  if (n_ == 0) return s;
  const Eigen::Vector3d m = Eigen::Vector3d(mean_[0], mean_[1], mean_[2]).normalized();
  s.mean_lat_deg = rad_to_deg(std::asin(std::clamp(m(2), -1.0, 1.0)));
  s.mean_lon_deg = rad_to_deg(std::atan2(m(1), m(0)));
  Eigen::Vector3d east(-m(1), m(0), 0.0);
  east = east.norm() > 0.0 ? Eigen::Vector3d(east.normalized()) : Eigen::Vector3d(0.0, 1.0, 0.0);
  const Eigen::Vector3d north = m.cross(east);
  Eigen::Matrix<double, 3, 2> E;
  E << east, north;
  Eigen::Matrix3d cov3;
  const double denom = n_ > 1 ? static_cast<double>(n_ - 1) : 1.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cov3(i, j) = m2_[i][j] / denom;
  const Eigen::Matrix2d c = radius_km_ * radius_km_ * E.transpose() * cov3 * E;
  s.covariance_km2 = {{{c(0, 0), 0.5 * (c(0, 1) + c(1, 0))}, {0.5 * (c(0, 1) + c(1, 0)), c(1, 1)}}};
  for (double k : {1.0, 2.0, 3.0}) s.ellipses.push_back(covariance_ellipse(s.covariance_km2, k));

  // Second pass: the Mahalanobis radius of every point on the tangent plane at m.
  const double det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
  std::array<long, 3> inside{};
  std::rewind(spill_.get());
  for (long i = 0; i < n_; ++i) {
    double ll[2];
    if (std::fread(ll, sizeof ll, 1, spill_.get()) != 1)
      throw SolveError("impact statistics: cannot read back the temporary file of impact points");
    if (!(det > 0.0)) continue;  // a degenerate footprint: no point is strictly inside
    const std::array<double, 3> p = unit_vector(ll[0], ll[1]);
    const Eigen::Vector3d dp = Eigen::Vector3d(p[0], p[1], p[2]) - m;
    const Eigen::Vector2d d = radius_km_ * E.transpose() * dp;
    const double r2 = (c(1, 1) * d(0) * d(0) - 2.0 * c(0, 1) * d(0) * d(1) + c(0, 0) * d(1) * d(1)) / det;
    for (std::size_t k = 0; k < 3; ++k)
      if (r2 <= static_cast<double>((k + 1) * (k + 1))) ++inside[k];
  }
  std::fseek(spill_.get(), 0, SEEK_END);
  for (std::size_t k = 0; k < 3; ++k) s.ellipses[k].fraction_inside = static_cast<double>(inside[k]) / static_cast<double>(n_);
  return s;
}

}  // namespace ascendo
