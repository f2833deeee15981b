// KML of impact footprints (include/ascendo/io/footprint_kml.hpp): the ellipse outline
// against the ellipse's polar equation through independent great-circle formulas
// (haversine distance, initial bearing), the cut at the 180° meridian against the area
// and the crossing points, the statistics.json and samples.csv readers' checks, and the
// document's placemarks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/io/footprint_kml.hpp"

namespace {

using ascendo::FootprintEllipse;
using ascendo::GroundPoint;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRad = kPi / 180.0;
constexpr double kRadiusM = 6371000.0;

// Haversine central angle times the radius, km.
double haversine_km(const GroundPoint& a, const GroundPoint& b) {
  const double dlat = (b.lat_deg - a.lat_deg) * kRad, dlon = (b.lon_deg - a.lon_deg) * kRad;
  const double h = std::pow(std::sin(dlat / 2), 2) +
                   std::cos(a.lat_deg * kRad) * std::cos(b.lat_deg * kRad) * std::pow(std::sin(dlon / 2), 2);
  return 2.0 * kRadiusM / 1e3 * std::asin(std::sqrt(h));
}

// Initial bearing from a to b, radians from north towards east.
double bearing(const GroundPoint& a, const GroundPoint& b) {
  const double f1 = a.lat_deg * kRad, f2 = b.lat_deg * kRad, dl = (b.lon_deg - a.lon_deg) * kRad;
  return std::atan2(std::sin(dl) * std::cos(f2), std::cos(f1) * std::sin(f2) - std::sin(f1) * std::cos(f2) * std::cos(dl));
}

// The ellipse's radius at angle psi from its major axis: polar equation about its centre.
double polar_radius(double a, double b, double psi) {
  return a * b / std::hypot(b * std::cos(psi), a * std::sin(psi));
}

TEST(FootprintKml, OutlineVerticesLieOnTheEllipseAtTheirBearing) {
  const GroundPoint centre{12.6, -71.3};
  for (const FootprintEllipse e : {FootprintEllipse{1, 42.0, 11.0, 35.0, -1}, FootprintEllipse{3, 180.0, 60.0, -120.0, -1},
                                   FootprintEllipse{2, 25.0, 25.0, 0.0, -1}}) {
    const std::vector<GroundPoint> ring = ascendo::ellipse_outline(centre, e, kRadiusM, 90);
    ASSERT_EQ(ring.size(), 91u);
    EXPECT_EQ(ring.front().lat_deg, ring.back().lat_deg);
    EXPECT_EQ(ring.front().lon_deg, ring.back().lon_deg);
    for (const GroundPoint& p : ring) {
      const double psi = bearing(centre, p) - e.orientation_deg * kRad;
      EXPECT_NEAR(haversine_km(centre, p), polar_radius(e.semi_major_km, e.semi_minor_km, psi), 1e-6);
    }
    // The first vertex is the end of the major axis, at the orientation's bearing.
    EXPECT_NEAR(haversine_km(centre, ring[0]), e.semi_major_km, 1e-6);
    EXPECT_NEAR(std::remainder(bearing(centre, ring[0]) / kRad - e.orientation_deg, 360.0), 0.0, 1e-7);
  }
  EXPECT_THROW(ascendo::ellipse_outline(centre, {1, 10, 20, 0, -1}, kRadiusM), std::invalid_argument);
  EXPECT_THROW(ascendo::ellipse_outline(centre, {1, 20, 10, 0, -1}, kRadiusM, 2), std::invalid_argument);
  EXPECT_THROW(ascendo::ellipse_outline(centre, {1, 20, 10, 0, -1}, 0.0), std::invalid_argument);
}

// Shoelace area in degrees^2 of a closed ring (continuous longitudes).
double area(const std::vector<GroundPoint>& r) {
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < r.size(); ++k) s += r[k].lon_deg * r[k + 1].lat_deg - r[k + 1].lon_deg * r[k].lat_deg;
  return 0.5 * std::fabs(s);
}

TEST(FootprintKml, RingsAreCutAtTheAntimeridian) {
  const GroundPoint centre{-16.0, 179.8};
  const FootprintEllipse e{2, 60.0, 20.0, 80.0, -1};
  const std::vector<GroundPoint> whole = ascendo::ellipse_outline(centre, e, kRadiusM, 120);
  const auto parts = ascendo::split_ring_at_antimeridian(whole);
  ASSERT_EQ(parts.size(), 2u);
  double west_max = -1e9, east_min = 1e9;
  std::vector<double> cut_west, cut_east;
  for (const GroundPoint& p : parts[0]) {
    EXPECT_LE(p.lon_deg, 180.0);
    EXPECT_GT(p.lon_deg, 170.0);
    west_max = std::max(west_max, p.lon_deg);
    if (p.lon_deg == 180.0) cut_west.push_back(p.lat_deg);
  }
  for (const GroundPoint& p : parts[1]) {
    EXPECT_GE(p.lon_deg, -180.0);
    EXPECT_LT(p.lon_deg, -170.0);
    east_min = std::min(east_min, p.lon_deg);
    if (p.lon_deg == -180.0) cut_east.push_back(p.lat_deg);
  }
  EXPECT_EQ(west_max, 180.0);
  EXPECT_EQ(east_min, -180.0);
  // Two crossings, at the same latitudes on both sides.
  std::sort(cut_west.begin(), cut_west.end());
  std::sort(cut_east.begin(), cut_east.end());
  cut_west.erase(std::unique(cut_west.begin(), cut_west.end()), cut_west.end());
  cut_east.erase(std::unique(cut_east.begin(), cut_east.end()), cut_east.end());
  ASSERT_EQ(cut_west.size(), 2u);
  EXPECT_EQ(cut_west, cut_east);
  // Nothing lost or added: the pieces' areas add up to the whole's.
  std::vector<GroundPoint> shifted = parts[1];
  for (GroundPoint& p : shifted) p.lon_deg += 360.0;
  EXPECT_NEAR(area(parts[0]) + area(shifted), area(whole), 1e-9 * area(whole));
  for (const auto& r : parts) {
    EXPECT_EQ(r.front().lon_deg, r.back().lon_deg);
    EXPECT_EQ(r.front().lat_deg, r.back().lat_deg);
  }
  // Away from the meridian: one ring, longitudes wrapped into [-180, 180].
  const auto one = ascendo::split_ring_at_antimeridian(ascendo::ellipse_outline({10.0, 350.0}, e, kRadiusM));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0][0].lon_deg, -10.0 + 60.0 * std::sin(80.0 * kRad) / (kRadiusM / 1e3 * kRad * std::cos(10.0 * kRad)),
              0.01);
  // Around a pole (22 km from the centre, inside the 40 km minor axis) there is no cut.
  EXPECT_THROW(ascendo::split_ring_at_antimeridian(ascendo::ellipse_outline({89.8, 0.0}, {2, 60.0, 40.0, 0.0, -1}, kRadiusM)),
               std::invalid_argument);
}

const char* kStatistics = R"({"case":"t","samples":4,"seed":1,"impacts":[
  {"body":"stage1","count":3,"nominal_lat_deg":12.1,"nominal_lon_deg":-71.0,"mean_lat_deg":12.2,"mean_lon_deg":-70.9,
   "covariance_km2":[[4,1],[1,2]],
   "ellipses":[{"sigma":1,"semi_major_km":2.2,"semi_minor_km":1.2,"orientation_deg":70,"fraction_inside":0.4},
               {"sigma":2,"semi_major_km":4.4,"semi_minor_km":2.4,"orientation_deg":70,"fraction_inside":0.85},
               {"sigma":3,"semi_major_km":6.6,"semi_minor_km":3.6,"orientation_deg":70,"fraction_inside":1}]},
  {"body":"stage2","count":0,"nominal_lat_deg":null,"ellipses":[]}]})";

TEST(FootprintKml, ReadsStatisticsAndSamples) {
  auto fps = ascendo::impact_footprints(nlohmann::json::parse(kStatistics), "stats.json");
  ASSERT_EQ(fps.size(), 2u);
  EXPECT_EQ(fps[0].body, "stage1");
  EXPECT_EQ(fps[0].count, 3u);
  EXPECT_TRUE(fps[0].has_nominal);
  EXPECT_DOUBLE_EQ(fps[0].mean.lon_deg, -70.9);
  ASSERT_EQ(fps[0].ellipses.size(), 3u);
  EXPECT_DOUBLE_EQ(fps[0].ellipses[1].semi_minor_km, 2.4);
  EXPECT_DOUBLE_EQ(fps[0].ellipses[2].fraction_inside, 1.0);
  EXPECT_FALSE(fps[1].has_nominal);
  EXPECT_TRUE(fps[1].ellipses.empty());

  const std::string csv =
      "sample,outcome,stage1_impact_lat_deg,stage1_impact_lon_deg,stage1_impact_t_s,stage2_impact_lat_deg,"
      "stage2_impact_lon_deg,stage2_impact_t_s\n"
      "0,orbit,12.2,-70.9,160.5,,,\n1,orbit,12.25,-70.85,161,,,\n2,orbit,,,,,,\n3,orbit,12.15,-70.95,159.9,,,\n";
  ascendo::add_sample_impacts(csv, "samples.csv", fps);
  ASSERT_EQ(fps[0].impacts.size(), 3u);
  EXPECT_DOUBLE_EQ(fps[0].impacts[1].lat_deg, 12.25);
  EXPECT_DOUBLE_EQ(fps[0].impacts[2].lon_deg, -70.95);
  EXPECT_TRUE(fps[1].impacts.empty());

  const std::string kml = ascendo::footprint_kml_text("dispersion", kRadiusM, fps, 36);
  const auto count = [&](const std::string& s) {
    std::size_t n = 0;
    for (std::size_t p = kml.find(s); p != std::string::npos; p = kml.find(s, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<Polygon>"), 3u);
  EXPECT_EQ(count("<Point>"), 3u + 2u);  // sampled impacts, nominal and mean
  EXPECT_EQ(count("<Folder>"), 2u);
  EXPECT_NE(kml.find("stage1 2 sigma ellipse"), std::string::npos);
  EXPECT_NE(kml.find("86.5 % of a 2-D normal, 85.0 % of the samples inside"), std::string::npos);
  // The 3 sigma ring's vertices, read back from the text, at the ellipse's radius.
  const std::size_t at = kml.find("stage1 3 sigma ellipse");
  const std::string ring = kml.substr(kml.find("<coordinates>", at), kml.find("</coordinates>", at) - kml.find("<coordinates>", at));
  const std::regex triple(R"((-?[0-9.]+),(-?[0-9.]+),0\.0)");
  int n = 0;
  for (auto it = std::sregex_iterator(ring.begin(), ring.end(), triple); it != std::sregex_iterator(); ++it, ++n) {
    const GroundPoint p{std::stod((*it)[2]), std::stod((*it)[1])};
    const double psi = bearing(fps[0].mean, p) - 70.0 * kRad;
    EXPECT_NEAR(haversine_km(fps[0].mean, p), polar_radius(6.6, 3.6, psi), 1e-5);
  }
  EXPECT_EQ(n, 37);

  // An ellipse around a pole is refused by name.
  fps[0].mean = {89.995, 10.0};  // 0.56 km from the pole, inside the 1 sigma minor axis (1.2 km)
  try {
    ascendo::footprint_kml_text("dispersion", kRadiusM, fps);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the 1 sigma ellipse of stage1: "), std::string::npos) << e.what();
  }
}

TEST(FootprintKml, BadInputNamesTheFileAndTheKey) {
  const auto refused = [](const std::string& edit_from, const std::string& edit_to) {
    std::string text = kStatistics;
    text.replace(text.find(edit_from), edit_from.size(), edit_to);
    try {
      ascendo::impact_footprints(nlohmann::json::parse(text), "stats.json");
    } catch (const ascendo::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused("\"semi_major_km\":4.4", "\"semi_major_km\":1.4"),
            "stats.json: impacts[0].ellipses[1].semi_major_km: must be >= semi_minor_km");
  EXPECT_EQ(refused("\"mean_lat_deg\":12.2", "\"mean_lat_deg\":\"x\""),
            "stats.json: impacts[0].mean_lat_deg: must be a finite number, got \"x\"");
  EXPECT_EQ(refused("\"mean_lat_deg\":12.2", "\"mean_lat_deg\":95"),
            "stats.json: impacts[0].mean_lat_deg: must be within [-90, 90], got 95.000000");
  EXPECT_EQ(refused("\"count\":3", "\"count\":2.5"), "stats.json: impacts[0].count: must be a whole number >= 0, got 2.5");
  EXPECT_EQ(refused("\"body\":\"stage1\",", ""), "stats.json: impacts[0].body: must be a body name");
  EXPECT_THROW(ascendo::impact_footprints(nlohmann::json::parse("{}"), "s.json"), ascendo::InputError);

  auto fps = ascendo::impact_footprints(nlohmann::json::parse(kStatistics), "stats.json");
  try {
    ascendo::add_sample_impacts("sample,stage1_impact_lat_deg,stage1_impact_lon_deg,stage2_impact_lat_deg,stage2_impact_lon_deg\n"
                                "0,12.2,x,,\n", "samples.csv", fps);
    FAIL();
  } catch (const ascendo::InputError& e) {
    EXPECT_STREQ(e.what(), "samples.csv: line 2: stage1_impact_lon_deg: must be a number within ±360, got \"x\"");
  }
  try {
    ascendo::add_sample_impacts("sample,stage1_impact_lat_deg,stage1_impact_lon_deg\n", "samples.csv", fps);
    FAIL();
  } catch (const ascendo::InputError& e) {
    EXPECT_STREQ(e.what(), "samples.csv: stage2_impact_lat_deg: no such column in the header");
  }
}

}  // namespace
