#pragma once
/// \file
/// Streaming statistics of Monte Carlo samples, with memory independent of their
/// number: running mean and variance (Welford 1962), percentiles by the P²
/// algorithm (Jain & Chlamtac 1985, five markers per percentile), and the impact
/// footprint of a dropped body (mean point, east/north covariance, k-σ ellipses).
///
/// Fed in sample-index order (sample_executor.hpp), every result is a pure function
/// of the sequence of samples: byte-identical for any number of threads.
///
/// Impact footprints. Each impact point is a unit vector p on the sphere; the mean
/// point is the direction of their mean, m = mean(p)/|mean(p)|, and the covariance
/// is that of the points projected orthogonally on the tangent plane at m, in km
/// along east and north (R² Eᵀ cov(p) E, E = [east north] at m, R the Earth's
/// radius): the 3×3 covariance of p is accumulated as the samples come, so m need
/// not be known in advance. The k-σ ellipse is the set of Mahalanobis radius k,
/// dᵀ C⁻¹ d <= k²: semi-axes k √λ of the eigenvalues of C. For a 2-D normal it holds
/// 1 − exp(−k²/2) of the points: 39.3 %, 86.5 %, 98.9 % for k = 1, 2, 3. The
/// fraction of samples inside needs the final C: the points are kept in a temporary
/// file (16 bytes each) and read again by finish().

#include <array>
#include <cstdio>
#include <memory>
#include <vector>

namespace ascendo {

/// Count, mean and variance of a stream (Welford's update).
class RunningMoments {
 public:
  void add(double x);
  long count() const { return n_; }
  double mean() const { return mean_; }
  /// Sample variance (n − 1 in the denominator); 0 for fewer than 2 values.
  double variance() const { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : 0.0; }

 private:
  long n_ = 0;
  double mean_ = 0.0, m2_ = 0.0;
};

/// One percentile of a stream by the P² algorithm: five markers whose heights are
/// adjusted by piecewise-parabolic prediction. Exact (linear interpolation between
/// order statistics) for up to five values.
class P2Quantile {
 public:
  explicit P2Quantile(double probability);
  void add(double x);
  long count() const { return n_; }
  /// The estimate; NaN before the first value.
  double value() const;

 private:
  double p_;
  long n_ = 0;
  std::array<double, 5> q_{};      // marker heights
  std::array<double, 5> pos_{};    // actual positions (1-based)
  std::array<double, 5> want_{};   // desired positions
  std::array<double, 5> step_{};   // increments of the desired positions
};

/// The percentiles every summary reports.
inline constexpr std::array<double, 5> kSummaryPercentiles = {0.01, 0.05, 0.50, 0.95, 0.99};

/// Mean, σ and the kSummaryPercentiles of the finite values of a stream (NaN
/// values, "this sample has no such quantity", are skipped and not counted).
class ScalarStatistics {
 public:
  ScalarStatistics();
  void add(double x);
  long count() const { return moments_.count(); }
  double mean() const { return moments_.mean(); }
  double sigma() const;
  /// Percentile k of kSummaryPercentiles.
  double percentile(std::size_t k) const { return quantiles_[k].value(); }

 private:
  RunningMoments moments_;
  std::vector<P2Quantile> quantiles_;
};

struct ImpactEllipse {
  double sigma = 1.0;            ///< k: Mahalanobis radius
  double semi_major_km = 0.0, semi_minor_km = 0.0;
  double orientation_deg = 0.0;  ///< major axis, from north towards east, in [0, 180)
  double fraction_inside = 0.0;  ///< of the body's impacts
};

struct ImpactSummary {
  long count = 0;  ///< samples in which the body impacted
  double mean_lat_deg = 0.0, mean_lon_deg = 0.0;
  std::array<std::array<double, 2>, 2> covariance_km2{};  ///< [[ee, en], [en, nn]]
  std::vector<ImpactEllipse> ellipses;  ///< k = 1, 2, 3
};

/// The semi-axes and orientation of the k-σ ellipse of a 2×2 east/north
/// covariance (fraction_inside left 0).
ImpactEllipse covariance_ellipse(const std::array<std::array<double, 2>, 2>& covariance_km2, double k);

/// The impact footprint of one dropped body.
class ImpactStatistics {
 public:
  explicit ImpactStatistics(double earth_radius_m);
  ~ImpactStatistics();
  ImpactStatistics(ImpactStatistics&&) noexcept;
  ImpactStatistics& operator=(ImpactStatistics&&) noexcept;

  /// One impact point (geocentric latitude and longitude, degrees).
  void add(double lat_deg, double lon_deg);
  long count() const { return n_; }
  /// The mean, covariance and the 1/2/3-σ ellipses with the fraction of the impacts
  /// inside each (a second pass over the kept points). Throws SolveError if the
  /// temporary file cannot be written or read.
  ImpactSummary finish() const;

 private:
  double radius_km_;
  long n_ = 0;
  std::array<double, 3> mean_{};
  std::array<std::array<double, 3>, 3> m2_{};  // co-moments of the unit vectors
  struct FileCloser {
    void operator()(std::FILE* f) const;
  };
  std::unique_ptr<std::FILE, FileCloser> spill_;
};

}  // namespace ascendo
