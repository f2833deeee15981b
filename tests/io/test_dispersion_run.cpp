// Dispersion runs of the paper case (include/ascendo/sim/dispersion_run.hpp), their
// documents (io/dispersion_json.hpp) and the territory polygons (io/territories.hpp):
// the 2-D normal's ellipse fractions in the nearly linear regime of small sigma, the
// mean impact converging on the nominal one, statistics byte-identical for any number
// of threads, and point-in-territory against known places.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/io/data_path.hpp"
#include "ascendo/io/dispersion_json.hpp"
#include "ascendo/io/territories.hpp"
#include "ascendo/sim/dispersion_run.hpp"

namespace {

using namespace ascendo;

DispersedParameter normal(DispersedQuantity q, double sigma, int stage = 0) {
  DispersedParameter p;
  p.quantity = q;
  p.stage = stage;
  p.distribution = {DistributionKind::kNormal, sigma, 0.0, 0.0};
  return p;
}

// The paper case with every sigma of a small, nearly linear set scaled by `scale`.
DispersionSetup small_setup(double scale, std::size_t samples) {
  const CaseFile c = load_default_case();
  DispersionSetup s;
  s.case_name = c.mission.name;
  s.nominal = c.mission;
  s.sim = c.sim;
  s.samples = samples;
  s.seed = 42;
  for (int k = 1; k <= 3; ++k) s.parameters.push_back(normal(DispersedQuantity::kThrust, 2e-4 * scale, k));
  s.parameters.push_back(normal(DispersedQuantity::kExhaustVelocity, 1e-4 * scale, 1));
  s.parameters.push_back(normal(DispersedQuantity::kAzimuth, 0.01 * scale));
  s.parameters.push_back(normal(DispersedQuantity::kCdScale, 1e-3 * scale));
  return s;
}

double distance_km(double lat1, double lon1, double lat2, double lon2) {
  const double p1 = deg_to_rad(lat1), p2 = deg_to_rad(lat2), dl = deg_to_rad(lon2 - lon1);
  const double h = std::pow(std::sin((p2 - p1) / 2), 2) + std::cos(p1) * std::cos(p2) * std::pow(std::sin(dl / 2), 2);
  return 2 * 6378.14 * std::asin(std::sqrt(h));
}

TEST(DispersionRun, SmallSigmaEllipsesHoldTheTwoDimensionalNormalFractions) {
  const std::size_t n = 600;
  const DispersionSetup s = small_setup(1.0, n);
  const SampleFlight flight(s);
  ASSERT_EQ(flight.bodies().size(), 2u);  // stage1, stage2
  const DispersionSummary sum = run_dispersions(s, flight, 2);
  EXPECT_EQ(sum.samples, n);
  EXPECT_DOUBLE_EQ(sum.orbit_probability, 1.0);
  const double expected[] = {1 - std::exp(-0.5), 1 - std::exp(-2.0), 1 - std::exp(-4.5)};
  for (const BodyFootprint& b : sum.impacts) {
    ASSERT_EQ(b.impacts.count, static_cast<long>(n)) << b.body.name;
    for (int k = 0; k < 3; ++k) {
      const double tol = 4.0 * std::sqrt(expected[k] * (1 - expected[k]) / n);  // binomial, 4 sigma
      EXPECT_NEAR(b.impacts.ellipses[static_cast<std::size_t>(k)].fraction_inside, expected[k], tol)
          << b.body.name << " " << k + 1 << "-sigma";
    }
  }
}

TEST(DispersionRun, MeanImpactConvergesOnTheNominalAsSigmaVanishes) {
  double previous = 0.0;
  for (double scale : {1.0, 0.1, 0.01}) {
    const DispersionSetup s = small_setup(scale, 100);
    const SampleFlight flight(s);
    const DispersionSummary sum = run_dispersions(s, flight, 2);
    const BodyFootprint& b = sum.impacts[1];  // stage 2, the farther
    const double d = distance_km(b.impacts.mean_lat_deg, b.impacts.mean_lon_deg, b.nominal_lat_deg, b.nominal_lon_deg);
    const double spread = std::sqrt(b.impacts.covariance_km2[0][0] + b.impacts.covariance_km2[1][1]);
    EXPECT_LT(d, 4.0 * spread / std::sqrt(100.0)) << scale;  // the mean's own scatter
    if (previous > 0.0) {
      EXPECT_LT(d, 0.2 * previous) << scale;  // shrinks with sigma
    }
    previous = d;
  }
  EXPECT_LT(previous, 0.05);  // km, at 1 % of the small sigma set
}

TEST(DispersionRun, StatisticsAreByteIdenticalForAnyNumberOfThreads) {
  DispersionSetup s = small_setup(50.0, 300);  // wide enough that some samples fail to reach orbit
  s.parameters.push_back(normal(DispersedQuantity::kKickAngle, 0.01));
  const SampleFlight flight(s);
  std::string rows1, rows3;
  const std::string one = dispersion_json(run_dispersions(s, flight, 1, [&](std::size_t i, const double* r) {
                            rows1 += samples_csv_row(i, r, flight.record_length()) + "\n";
                          })).dump();
  const std::string three = dispersion_json(run_dispersions(s, flight, 3, [&](std::size_t i, const double* r) {
                              rows3 += samples_csv_row(i, r, flight.record_length()) + "\n";
                            })).dump();
  EXPECT_EQ(one, three);
  EXPECT_EQ(rows1, rows3);
  // Sample 7 flown alone gives the row the run wrote for it.
  std::vector<double> rec(flight.record_length());
  flight.evaluate(7, rec.data());
  const std::string row7 = samples_csv_row(7, rec.data(), rec.size()) + "\n";
  std::size_t at = 0;
  for (int line = 0; line < 7; ++line) at = rows1.find('\n', at) + 1;
  EXPECT_EQ(rows1.substr(at, row7.size()), row7);
  EXPECT_EQ(samples_csv_header(flight.bodies()).substr(0, 30), "sample,outcome,perigee_alt_km,");
}

TEST(DispersionRun, TerritoriesContainKnownPlaces) {
  const std::string path = find_data_file("geo/territories_caribbean.txt");
  ASSERT_FALSE(path.empty());
  const TerritoryMap map = TerritoryMap::from_file(path);
  auto at = [&](double lat, double lon) {
    const int t = map.territory_at(lat, lon);
    return t < 0 ? std::string("sea") : map.names()[static_cast<std::size_t>(t)];
  };
  EXPECT_EQ(at(4.711, -74.072), "Colombia");          // Bogota
  EXPECT_EQ(at(10.48, -66.90), "Venezuela");          // Caracas
  EXPECT_EQ(at(12.51, -69.97), "Aruba");              // the island's middle
  EXPECT_EQ(at(18.47, -69.90), "Dominican Republic"); // Santo Domingo
  EXPECT_EQ(at(16.30, -61.45), "Guadeloupe");         // an island of France, named as the plot tool names it
  EXPECT_EQ(at(15.0, -70.0), "sea");                  // the Caribbean Sea
  EXPECT_EQ(at(12.51, -69.97 + 360.0), "Aruba");      // longitude modulo 360
  EXPECT_EQ(map.territory_at(69.3, 16.0), TerritoryMap::kOutsideMap);  // Andoya: not on this map
  EXPECT_FALSE(map.covers(69.3, 16.0));
  // A square with a square hole: even-odd over the territory's rings.
  const TerritoryMap holed = TerritoryMap::from_text(
      "A\tA\tAAA\t0 0 4 0 4 4 0 4\nA\tA\tAAA\t1 1 3 1 3 3 1 3\n", "holed");
  EXPECT_EQ(holed.territory_at(0.5, 0.5), 0);
  EXPECT_EQ(holed.territory_at(2.0, 2.0), -1);
  EXPECT_THROW(TerritoryMap::from_text("A\tA\tAAA\t0 0 4 0\n", "short"), InputError);
  EXPECT_THROW(TerritoryMap::from_text("A\tA\tAAA\t0 0 4 0 4\n", "odd"), InputError);
  EXPECT_THROW(TerritoryMap::from_text("A A AAA 0 0 4 0 4 4\n", "tabs"), InputError);
}

}  // namespace
