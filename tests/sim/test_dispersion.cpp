// Dispersions (include/ascendo/sim/dispersion.hpp), the ordered thread executor
// (sample_executor.hpp) and the streaming statistics (dispersion_statistics.hpp),
// each against closed forms: the moments of the distributions, exact order
// statistics, the eigen-decomposition of a 2x2 covariance, and the 2-D normal's
// 1 - exp(-k^2/2) mass inside the k-sigma ellipse.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/dispersion.hpp"
#include "ascendo/sim/dispersion_statistics.hpp"
#include "ascendo/sim/sample_executor.hpp"

namespace {

using namespace ascendo;

// Mean and variance of n draws of `d` under `seed` (parameter slot 0).
void moments(const Distribution& d, std::uint64_t seed, int n, double& mean, double& var) {
  RunningMoments m;
  for (int i = 0; i < n; ++i) m.add(d.at(sample_uniform(seed, static_cast<std::uint64_t>(i), 0)));
  mean = m.mean();
  var = m.variance();
}

TEST(Dispersion, DistributionsHaveTheirAnalyticMoments) {
  const int n = 40000;
  Distribution normal{DistributionKind::kNormal, 2.0, 0.0, 0.0};
  Distribution uniform{DistributionKind::kUniform, 0.0, -1.0, 3.0};
  Distribution trunc{DistributionKind::kTruncatedNormal, 1.0, -0.5, 2.0};
  Distribution tail{DistributionKind::kTruncatedNormal, 1.0, 3.0, 5.0};  // both bounds in the upper tail
  for (const Distribution& d : {normal, uniform, trunc, tail}) {
    double mean, var;
    moments(d, 7, n, mean, var);
    const double sd = std::sqrt(d.variance());
    EXPECT_NEAR(mean, d.mean(), 4.0 * sd / std::sqrt(n)) << to_string(d.kind);
    // Variance of the sample variance for these light-tailed laws: within 4 sigma, sigma <= 2 var / sqrt(n).
    EXPECT_NEAR(var, d.variance(), 4.0 * 2.0 * d.variance() / std::sqrt(n)) << to_string(d.kind);
  }
  // Closed forms the moments above are compared with: uniform (a+b)/2, (b-a)^2/12.
  EXPECT_DOUBLE_EQ(uniform.mean(), 1.0);
  EXPECT_DOUBLE_EQ(uniform.variance(), 16.0 / 12.0);
  // A standard normal truncated to [0, inf) has mean sqrt(2/pi) and variance 1 - 2/pi.
  Distribution half{DistributionKind::kTruncatedNormal, 1.0, 0.0, 40.0};
  EXPECT_NEAR(half.mean(), std::sqrt(2.0 / M_PI), 1e-12);
  EXPECT_NEAR(half.variance(), 1.0 - 2.0 / M_PI, 1e-12);
}

TEST(Dispersion, NormalQuantileMatchesTabulatedValues) {
  Distribution n{DistributionKind::kNormal, 1.0, 0.0, 0.0};
  EXPECT_NEAR(n.at(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(n.at(0.5), 0.0, 1e-15);
  EXPECT_NEAR(n.at(0.8413447460685429), 1.0, 1e-12);
  EXPECT_NEAR(n.at(1.0 - 0.9986501019683699), -3.0, 1e-10);
  EXPECT_NEAR(n.at(1e-10), -6.361340902404056, 1e-9);
}

TEST(Dispersion, TruncatedDrawsStayInsideTheirBounds) {
  Distribution t{DistributionKind::kTruncatedNormal, 0.3, 0.0, 1.0};
  for (int i = 0; i < 5000; ++i) {
    const double x = t.at(sample_uniform(3, static_cast<std::uint64_t>(i), 4));
    ASSERT_GE(x, 0.0);
    ASSERT_LE(x, 1.0);
  }
}

TEST(Dispersion, SampleNumbersDependOnlyOnSeedAndIndex) {
  std::vector<double> forward, backward(1000);
  for (std::uint64_t i = 0; i < 1000; ++i) forward.push_back(sample_uniform(11, i, 2));
  for (std::uint64_t i = 1000; i-- > 0;) backward[i] = sample_uniform(11, i, 2);
  EXPECT_EQ(forward, backward);
  // Different seeds, samples and parameters give different numbers, all inside (0, 1).
  EXPECT_NE(sample_uniform(11, 5, 2), sample_uniform(12, 5, 2));
  EXPECT_NE(sample_uniform(11, 5, 2), sample_uniform(11, 6, 2));
  EXPECT_NE(sample_uniform(11, 5, 2), sample_uniform(11, 5, 3));
  for (double u : forward) {
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  // Consecutive samples are uncorrelated: lag-1 correlation within 4 / sqrt(n).
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < forward.size(); ++i) s += (forward[i] - 0.5) * (forward[i + 1] - 0.5);
  EXPECT_NEAR(s / 999.0 * 12.0, 0.0, 4.0 / std::sqrt(999.0));
}

TEST(Dispersion, ExecutorConsumesEveryRecordInIndexOrder) {
  for (unsigned threads : {1u, 2u, 3u}) {
    std::vector<std::size_t> seen;
    run_samples_threaded(
        1234, 2, threads,
        [](std::size_t i, double* r) {
          r[0] = static_cast<double>(i);
          r[1] = std::sqrt(static_cast<double>(i));
        },
        [&](std::size_t i, const double* r) {
          ASSERT_EQ(r[0], static_cast<double>(i));
          ASSERT_EQ(r[1], std::sqrt(static_cast<double>(i)));
          seen.push_back(i);
        });
    ASSERT_EQ(seen.size(), 1234u);
    for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], i);
  }
}

TEST(Dispersion, ExecutorRethrowsTheFirstFailureAndStops) {
  std::size_t consumed = 0;
  EXPECT_THROW(run_samples_threaded(
                   2000, 1, 2,
                   [](std::size_t i, double* r) {
                     if (i == 700) throw std::runtime_error("sample 700");
                     r[0] = 0.0;
                   },
                   [&](std::size_t, const double*) { ++consumed; }),
               std::runtime_error);
  EXPECT_EQ(consumed, 700u);  // every sample before the failing one, no later one
}

TEST(Dispersion, P2PercentilesTrackExactOrderStatistics) {
  Distribution n{DistributionKind::kNormal, 1.0, 0.0, 0.0};
  std::vector<double> x;
  ScalarStatistics s;
  for (int i = 0; i < 20000; ++i) {
    x.push_back(n.at(sample_uniform(5, static_cast<std::uint64_t>(i), 0)));
    s.add(x.back());
  }
  s.add(NAN);  // skipped
  EXPECT_EQ(s.count(), 20000);
  std::sort(x.begin(), x.end());
  for (std::size_t k = 0; k < kSummaryPercentiles.size(); ++k) {
    const double exact = x[static_cast<std::size_t>(kSummaryPercentiles[k] * (x.size() - 1))];
    EXPECT_NEAR(s.percentile(k), exact, 0.03) << kSummaryPercentiles[k];
  }
  // Up to five values the percentile is exact: linear between order statistics.
  P2Quantile q(0.5);
  for (double v : {3.0, 1.0, 2.0, 10.0}) q.add(v);
  EXPECT_DOUBLE_EQ(q.value(), 2.5);
}

TEST(Dispersion, CovarianceEllipseIsTheEigenDecomposition) {
  // Major axis along east: sigma 2 km east, 1 km north.
  ImpactEllipse e = covariance_ellipse({{{4.0, 0.0}, {0.0, 1.0}}}, 1.0);
  EXPECT_NEAR(e.semi_major_km, 2.0, 1e-12);
  EXPECT_NEAR(e.semi_minor_km, 1.0, 1e-12);
  EXPECT_NEAR(e.orientation_deg, 90.0, 1e-9);
  // Rotated by 30 deg from north towards east: C = R diag(9, 1) R^T in (east, north).
  const double a = deg_to_rad(30.0);
  const double ue = std::sin(a), un = std::cos(a);  // major axis direction
  const double ee = 9 * ue * ue + 1 * un * un, nn = 9 * un * un + 1 * ue * ue, en = (9 - 1) * ue * un;
  e = covariance_ellipse({{{ee, en}, {en, nn}}}, 3.0);
  EXPECT_NEAR(e.semi_major_km, 9.0, 1e-12);
  EXPECT_NEAR(e.semi_minor_km, 3.0, 1e-12);
  EXPECT_NEAR(e.orientation_deg, 30.0, 1e-9);
}

TEST(Dispersion, FootprintOfAPlanarNormalHoldsTheTwoDimensionalFractions) {
  // Points drawn from a correlated 2-D normal a few km wide around 15 N, 60 W.
  const double R = 6378140.0, lat0 = 15.0, lon0 = -60.0;
  Distribution n{DistributionKind::kNormal, 1.0, 0.0, 0.0};
  ImpactStatistics st(R);
  const int N = 4000;
  for (int i = 0; i < N; ++i) {
    const double z1 = n.at(sample_uniform(9, static_cast<std::uint64_t>(i), 0));
    const double z2 = n.at(sample_uniform(9, static_cast<std::uint64_t>(i), 1));
    const double east_km = 3.0 * z1, north_km = 1.5 * z1 + 1.0 * z2;  // cov [[9, 4.5], [4.5, 3.25]]
    st.add(lat0 + rad_to_deg(north_km / (R / 1e3)),
           lon0 + rad_to_deg(east_km / (R / 1e3 * std::cos(deg_to_rad(lat0)))));
  }
  const ImpactSummary s = st.finish();
  EXPECT_EQ(s.count, N);
  EXPECT_NEAR(s.mean_lat_deg, lat0, 0.002);
  EXPECT_NEAR(s.mean_lon_deg, lon0, 0.002);
  EXPECT_NEAR(s.covariance_km2[0][0], 9.0, 9.0 * 0.1);
  EXPECT_NEAR(s.covariance_km2[0][1], 4.5, 0.6);
  EXPECT_NEAR(s.covariance_km2[1][1], 3.25, 3.25 * 0.1);
  const double expected[] = {1 - std::exp(-0.5), 1 - std::exp(-2.0), 1 - std::exp(-4.5)};
  ASSERT_EQ(s.ellipses.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const double tol = 4.0 * std::sqrt(expected[k] * (1 - expected[k]) / N);  // binomial
    EXPECT_NEAR(s.ellipses[static_cast<std::size_t>(k)].fraction_inside, expected[k], tol) << k + 1;
  }
}

TEST(Dispersion, PerturbedMissionChangesWhatEachQuantitySays) {
  const Mission nom = load_default_case().mission;
  auto param = [](DispersedQuantity q, int stage = 0) {
    DispersedParameter p;
    p.quantity = q;
    p.stage = stage;
    p.distribution = {DistributionKind::kNormal, 0.01, 0.0, 0.0};
    return p;
  };
  const std::vector<DispersedParameter> ps = {param(DispersedQuantity::kThrust, 1),
                                              param(DispersedQuantity::kExhaustVelocity, 2),
                                              param(DispersedQuantity::kPropellantMass, 3),
                                              param(DispersedQuantity::kAzimuth),
                                              param(DispersedQuantity::kDensityScale),
                                              param(DispersedQuantity::kCdScale)};
  const Mission m = perturbed_mission(nom, ps, {0.02, 0.01, -0.005, 0.3, 0.04, -0.1});
  const Stage &s1 = m.vehicle.stages[0], &n1 = nom.vehicle.stages[0];
  EXPECT_NEAR(s1.thrust_N() / n1.thrust_N(), 1.02, 1e-12);  // same total impulse
  EXPECT_NEAR(s1.thrust_N() * s1.burn_time_s, n1.thrust_N() * n1.burn_time_s, 1e-6 * n1.thrust_N());
  EXPECT_NEAR(m.vehicle.stages[1].isp_s() / nom.vehicle.stages[1].isp_s(), 1.01, 1e-12);
  EXPECT_NEAR(m.vehicle.stages[2].thrust_N(), nom.vehicle.stages[2].thrust_N(), 1e-9);
  EXPECT_NEAR(m.vehicle.stages[2].propellant_kg / nom.vehicle.stages[2].propellant_kg, 0.995, 1e-12);
  EXPECT_NEAR(m.azimuth_deg, nom.azimuth_deg + 0.3, 1e-12);
  EXPECT_NEAR(m.density_scale, 1.04, 1e-15);
  EXPECT_NEAR(m.vehicle.aero.cd_scale, 0.9, 1e-15);
  // The scaled atmosphere and Cd are the ones the force model reads.
  EXPECT_NEAR(m.flown_atmosphere().at(10000.0).density_kgpm3 / evaluate(*nom.atmosphere, 10000.0).density_kgpm3,
              1.04, 1e-14);
  EXPECT_NEAR(m.vehicle.aero.cd(2.0) / nom.vehicle.aero.cd(2.0), 0.9, 1e-14);
}

// The wind quantities scale and turn the one profile the force model reads: a 10 m/s
// wind towards the east, scaled by 1.5 and turned 90 degrees clockwise seen from above,
// blows 15 m/s towards the south.
TEST(Dispersion, WindScaleAndDirectionTurnTheProfile) {
  Mission nom = load_default_case().mission;
  WindProfile w;
  w.altitude_m = {0.0, 20000.0};
  w.east_mps = {10.0, 10.0};
  w.north_mps = {0.0, 0.0};
  nom.wind = w;
  DispersedParameter scale, turn;
  scale.quantity = DispersedQuantity::kWindScale;
  turn.quantity = DispersedQuantity::kWindDirection;
  scale.distribution = turn.distribution = {DistributionKind::kNormal, 0.01, 0.0, 0.0};
  const Mission m = perturbed_mission(nom, {scale, turn}, {0.5, 90.0});
  ASSERT_NE(m.wind_model(), nullptr);
  double east = 0.0, north = 0.0;
  m.wind_model()->east_north(5000.0, east, north);
  EXPECT_NEAR(east, 0.0, 1e-12);
  EXPECT_NEAR(north, -15.0, 1e-12);
  EXPECT_NEAR(std::remainder(perturbed_mission(nom, {turn}, {350.0}).wind->rotation_deg, 360.0), -10.0, 1e-12);
  // Without a [winds] profile there is nothing to vary: refused by name.
  try {
    validate_dispersions({scale}, load_default_case().mission, "d.toml", "dispersions.parameters");
    ADD_FAILURE() << "a wind dispersion without [winds] was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "dispersions.parameters[0].quantity");
    EXPECT_NE(e.problem().find("[winds]"), std::string::npos) << e.problem();
  }
}

// The InputError `text` (a case with [dispersions]) raises, as "key: problem".
std::string refusal(const std::string& dispersions) {
  const std::string base = R"(
[site]
latitude_deg = 12.0
longitude_deg = -72.0
[flight]
azimuth_deg = 45.0
[vehicle]
payload_kg = 200.0
diameter_m = 2.0
cd_constant = 0.3
[[vehicle.stages]]
propellant_kg = 50000.0
structure_kg = 5000.0
exhaust_velocity_mps = 2200.0
burn_time_s = 120.0
)";
  try {
    parse_case_text(base + dispersions, "case.toml", "");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "case.toml");
    return e.key() + ": " + e.problem();
  }
  return "";
}

TEST(Dispersion, CaseKeysAreCheckedByName) {
  const std::string head = "[[dispersions.parameters]]\n";
  EXPECT_EQ(refusal(head + "quantity = \"thrust\"\nstage = 1\nsigma = 0.01\n"), "");
  EXPECT_EQ(refusal(head + "quantity = \"thrust\"\nsigma = 0.01\n").substr(0, 31),
            "dispersions.parameters[0].stage");
  EXPECT_NE(refusal(head + "quantity = \"thrust\"\nstage = 2\nsigma = 0.01\n").find("1 to 1"), std::string::npos);
  EXPECT_EQ(refusal(head + "quantity = \"thrust\"\nstage = 1\nsigma = 0.2\n").substr(0, 31),
            "dispersions.parameters[0].sigma");
  EXPECT_EQ(refusal(head + "quantity = \"thrust\"\nstage = 1\n").substr(0, 47),
            "dispersions.parameters[0].sigma: missing requir");
  EXPECT_EQ(refusal(head + "quantity = \"thrust_x\"\nstage = 1\nsigma = 0.01\n").substr(0, 34),
            "dispersions.parameters[0].quantity");
  EXPECT_EQ(refusal(head + "quantity = \"cd_scale\"\nstage = 1\nsigma = 0.01\n").substr(0, 31),
            "dispersions.parameters[0].stage");
  EXPECT_EQ(refusal(head + "quantity = \"azimuth_deg\"\ndistribution = \"uniform\"\nlower = 1.0\nupper = 0.5\n")
                .substr(0, 31),
            "dispersions.parameters[0].upper");
  EXPECT_EQ(refusal(head + "quantity = \"azimuth_deg\"\ndistribution = \"uniform\"\nsigma = 1.0\nlower = 0\nupper = 1\n")
                .substr(0, 31),
            "dispersions.parameters[0].sigma");
  EXPECT_EQ(refusal(head + "quantity = \"cd_scale\"\ndistribution = \"truncated_normal\"\nsigma = 0.5\nlower = -1.5\n"
                           "upper = 0.5\n")
                .substr(0, 31),
            "dispersions.parameters[0].lower");
  EXPECT_EQ(refusal(head + "quantity = \"azimuth_deg\"\nsigma = 0.1\nmean = 1\n").substr(0, 30),
            "dispersions.parameters[0].mean");
  EXPECT_EQ(refusal(head + "quantity = \"azimuth_deg\"\ndistribution = \"gauss\"\nsigma = 0.1\n").substr(0, 38),
            "dispersions.parameters[0].distribution");
  EXPECT_EQ(refusal("[dispersions]\nseed = 3\n").substr(0, 16), "dispersions.seed");
}

}  // namespace
