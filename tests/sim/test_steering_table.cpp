// Steering tables (include/ascendo/sim/steering_table.hpp, io/table_csv.hpp): the
// simulator flying the pitch and yaw of its own gravity turn, tabulated, lands where
// the gravity turn does (the angle conventions against describe_state's flight angle
// and azimuth of the Earth-relative velocity); the interpolation and the ends as
// documented; on WGS 84 the angles against GeographicLib's geodetic axes; and bad
// tables refused by file, column and row.
#include <gtest/gtest.h>

#include <GeographicLib/Geocentric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdio>
#include <string>
#include <utility>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/io/table_csv.hpp"
#include "ascendo/sim/simulator.hpp"

namespace {

using namespace ascendo;

std::string key_of(const std::string& text) {
  try {
    parse_steering_table(text, "table.csv");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "table.csv");
    return e.key();
  }
  return "";
}

// The gravity turn's thrust lies along the Earth-relative velocity, whose angle from
// the vertical and heading are describe_state's flight_angle_deg and azimuth_deg.
// Sampled every `step` s from the end of the kick to injection into a table with
// one block of rows per burn phase, and flown: the injection agrees with the
// gravity turn's to the error of linear interpolation of the angles.
TEST(SteeringTable, TabulatedGravityTurnFliesTheGravityTurn) {
  const CaseFile c = load_default_case();
  SimOptions o = c.sim;
  o.output_step_s = 0.5;
  o.propagate_stages = false;
  const SimulationResult gt = simulate(c.mission, o);
  ASSERT_TRUE(gt.injection);
  const double t_kick = gt.find(EventKind::kEndOfKick)->at.t_s;
  SteeringTable t;
  t.source = "sampled gravity turn";
  for (const BurnRecord& b : gt.burns) {
    for (const FlightPoint& p : gt.bodies.front().samples) {
      if (p.t_s < std::max(t_kick, b.begin.t_s) || p.t_s > b.end.t_s) continue;
      if (!t.t_s.empty() && t.burn.back() == b.phase && !(p.t_s > t.t_s.back())) continue;  // event duplicates
      t.t_s.push_back(p.t_s);
      t.pitch_deg.push_back(p.flight_angle_deg);
      t.yaw_deg.push_back(p.azimuth_deg);
      t.burn.push_back(b.phase);
    }
  }
  t.validate();
  t.unwrap_yaw();
  Mission m = c.mission;
  m.steering_table = t;
  const SimulationResult r = simulate(m, o);
  ASSERT_TRUE(r.injection);
  std::printf("table of %zu rows: injection radius %+.3f m, inertial speed %+.4f m/s, flight angle %+.5f deg\n",
              t.t_s.size(), r.injection->r_m - gt.injection->r_m,
              r.injection->inertial_speed_mps - gt.injection->inertial_speed_mps,
              r.injection->inertial_flight_angle_deg - gt.injection->inertial_flight_angle_deg);
  EXPECT_NEAR(r.injection->r_m, gt.injection->r_m, 200.0);
  EXPECT_NEAR(r.injection->inertial_speed_mps, gt.injection->inertial_speed_mps, 0.5);
  EXPECT_NEAR(r.injection->inertial_flight_angle_deg, gt.injection->inertial_flight_angle_deg, 0.01);
  // The rise and the kick are the case's: the table takes over at the kick's end.
  ASSERT_NE(r.find(EventKind::kEndOfKick), nullptr);
  EXPECT_EQ(r.find(EventKind::kEndOfKick)->at.t_s, t_kick);

  // A yaw 90 degrees off sends the vehicle elsewhere: the table is really flown.
  for (double& y : m.steering_table->yaw_deg) y += 90.0;
  const SimulationResult off = simulate(m, o);
  EXPECT_GT(std::fabs(off.bodies.front().samples.back().latitude_deg - r.bodies.front().samples.back().latitude_deg) +
                std::fabs(off.bodies.front().samples.back().longitude_deg - r.bodies.front().samples.back().longitude_deg),
            1.0);
}

TEST(SteeringTable, OnTheEllipsoidTheAxesAreGeodetic) {
  // Pitch from the ellipsoid's normal, yaw from geodetic north (GeographicLib's local
  // east-north-up), at Kourou and at 60 deg S.
  const EarthModel earth = EarthModel::wgs84();
  SteeringTable t;
  t.source = "t";
  t.t_s = {0.0, 100.0};
  t.pitch_deg = {30.0, 30.0};
  t.yaw_deg = {60.0, 60.0};
  t.validate();
  const GeographicLib::Geocentric& gl = GeographicLib::Geocentric::WGS84();
  for (const auto& [lat, lon] : {std::pair<double, double>{5.2, -52.8}, {-60.0, 100.0}}) {
    double X, Y, Z;
    std::vector<double> M(9);
    gl.Forward(lat, lon, 40e3, X, Y, Z, M);
    const Vec3<double> e(M[0], M[3], M[6]), n(M[1], M[4], M[7]), u(M[2], M[5], M[8]);
    Vec7<double> x;
    x << X, Y, Z, 0.0, 0.0, 0.0, 1e4;
    const double th = deg_to_rad(30.0), ps = deg_to_rad(60.0);
    const Vec3<double> want = std::cos(th) * u + std::sin(th) * (std::sin(ps) * e + std::cos(ps) * n);
    EXPECT_LT((t.direction(earth, 50.0, x, 1) - want).norm(), 1e-12) << lat;
  }
}

TEST(SteeringTable, InterpolationAndEnds) {
  const EarthModel earth = EarthModel::paper();
  SteeringTable t;
  t.source = "t";
  t.t_s = {10.0, 20.0, 30.0};
  t.pitch_deg = {10.0, 30.0, 50.0};
  t.yaw_deg = {350.0, 10.0, 30.0};  // through north
  t.validate();
  t.unwrap_yaw();
  EXPECT_DOUBLE_EQ(t.yaw_deg[1], 370.0);
  // At lat 0, lon 0 (ECI x axis at t = 0) up = x, east = y, north = z.
  Vec7<double> x;
  x << earth.radius_m + 1e3, 0, 0, 0, 300.0, 300.0, 1e4;
  auto angles = [&](double time, double& pitch, double& yaw) {
    const Vec3<double> u = t.direction(earth, time, x, 1);
    EXPECT_NEAR(u.norm(), 1.0, 1e-14);
    pitch = rad_to_deg(std::acos(u(0)));
    yaw = rad_to_deg(std::atan2(u(1), u(2)));
  };
  double p, y;
  angles(15.0, p, y);  // half-way: pitch 20, yaw 360 (north)
  EXPECT_NEAR(p, 20.0, 1e-12);
  EXPECT_NEAR(y, 0.0, 1e-12);
  angles(5.0, p, y);  // before the first row: the first row holds
  EXPECT_NEAR(p, 10.0, 1e-12);
  EXPECT_NEAR(y, -10.0, 1e-12);
  angles(40.0, p, y);  // after the last: held
  EXPECT_NEAR(p, 50.0, 1e-12);
  EXPECT_NEAR(y, 30.0, 1e-12);
  t.after_end = TableEnd::kGravityTurn;  // or along the Earth-relative velocity
  const Vec3<double> u = t.direction(earth, 40.0, x, 1);
  const Vec3<double> vr = relative_velocity(earth, Vec3<double>(x.head<3>()), Vec3<double>(x.segment<3>(3)));
  EXPECT_LT((u - vr.normalized()).norm(), 1e-14);
}

TEST(SteeringTable, BadTablesNameFileColumnAndRow) {
  EXPECT_EQ(key_of("t_s,pitch_deg\n0,1\n"), "column yaw_deg");
  EXPECT_EQ(key_of("# c\nt_s,pitch_deg,yaw_deg\n0,1,2\n5,2,3\n5,3,4\n"), "row 3, column t_s");
  EXPECT_EQ(key_of("t_s,pitch_deg,yaw_deg\n0,1,2\n5,nan,3\n"), "row 2 (line 3), column pitch_deg");
  EXPECT_EQ(key_of("t_s,pitch_deg,yaw_deg\n0,1,2\n5,x,3\n"), "row 2 (line 3), column pitch_deg");
  EXPECT_EQ(key_of("t_s,pitch_deg,yaw_deg\n0,1,2\n5,2\n"), "line 3");
  EXPECT_EQ(key_of("t_s,pitch_deg,yaw_deg\n"), "rows");
  EXPECT_EQ(key_of("t_s,burn,pitch_deg,yaw_deg\n0,1,1,2\n5,3,2,3\n"), "row 2, column burn");
  EXPECT_EQ(key_of("t_s,burn,pitch_deg,yaw_deg\n0,1,1,2\n5,1.5,2,3\n"), "row 2 (line 3), column burn");
  EXPECT_EQ(key_of("t_s,pitch_deg,yaw_deg\n0,1,2\n5,200,3\n"), "row 2, column pitch_deg");
  // Rows shared by two burns: the same time ends one and starts the next.
  EXPECT_EQ(key_of("t_s,burn,pitch_deg,yaw_deg\n0,1,1,2\n5,1,2,3\n5,2,2,3\n9,2,4,3\n"), "");

  // A table of two burns for the paper's three.
  CaseFile c = load_default_case();
  c.mission.steering_table = parse_steering_table("t_s,burn,pitch_deg,yaw_deg\n20,1,10,45\n140,2,60,45\n", "two.csv");
  try {
    simulate(c.mission, c.sim);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "two.csv");
    EXPECT_EQ(e.key(), "column burn");
  }
}

// A table from t = 0 replaces the vertical rise and the kick: the first row steers
// from lift-off.
TEST(SteeringTable, TableFromLiftoffReplacesRiseAndKick) {
  CaseFile c = load_default_case();
  c.sim.propagate_stages = false;
  c.mission.steering_table = parse_steering_table("t_s,pitch_deg,yaw_deg\n0,0,45\n20,5,45\n600,85,45\n", "lift.csv");
  const SimulationResult r = simulate(c.mission, c.sim);
  EXPECT_EQ(r.find(EventKind::kEndOfRise), nullptr);
  EXPECT_EQ(r.find(EventKind::kEndOfKick), nullptr);
  EXPECT_GT(r.bodies.front().samples.size(), 10u);
}

// Pitch is measured from the local vertical of the mission's Earth: on the WGS 84
// ellipsoid the geodetic vertical (the ellipsoid's normal at 45 deg latitude, which
// the radial direction misses by 0.19 deg), the axes the optimiser writes its program in.
TEST(SteeringTable, PitchFromTheGeodeticVerticalOnTheEllipsoid) {
  const EarthModel earth = EarthModel::wgs84();
  const double a = earth.radius_m, f = earth.flattening, b = a * (1.0 - f);
  // A point on the ellipsoid at geodetic latitude 45 deg, longitude 0: its normal
  // (cos 45, 0, sin 45), by hand from the ellipsoid's parametric form.
  const double phi = deg_to_rad(45.0);
  const double beta = std::atan((1.0 - f) * std::tan(phi));  // parametric latitude
  Vec7<double> x;
  x << a * std::cos(beta), 0.0, b * std::sin(beta), 0.0, 100.0, 100.0, 1000.0;
  const Vec3<double> normal(std::cos(phi), 0.0, std::sin(phi));
  SteeringTable t;
  t.source = "vertical.csv";
  t.t_s = {0.0, 10.0};
  t.pitch_deg = {0.0, 0.0};
  t.yaw_deg = {90.0, 90.0};
  const Vec3<double> up = t.direction(earth, 5.0, x, 1);
  EXPECT_LT((up - normal).norm(), 1e-12);
  EXPECT_GT(rad_to_deg(std::acos(up.dot(x.head<3>().normalized()))), 0.19);
  // 90 deg pitch at heading 0: along the ellipsoid's north, (-sin 45, 0, cos 45).
  t.pitch_deg = {90.0, 90.0};
  t.yaw_deg = {0.0, 0.0};
  const Vec3<double> north = t.direction(earth, 5.0, x, 1);
  EXPECT_NEAR(north(0), -std::sin(phi), 1e-9);
  EXPECT_NEAR(north(2), std::cos(phi), 1e-9);
}

// A header line `# payload_kg = X` states the payload the table was made for; a
// mission given the table flies it; a bad or repeated value is refused by line.
TEST(SteeringTable, StatedPayloadIsFlown) {
  const SteeringTable t =
      parse_steering_table("# a program\n# payload_kg = 252.5\nt_s,pitch_deg,yaw_deg\n20,5,90\n40,20,90\n", "p.csv");
  ASSERT_TRUE(t.payload_kg);
  EXPECT_DOUBLE_EQ(*t.payload_kg, 252.5);
  EXPECT_FALSE(parse_steering_table("t_s,pitch_deg,yaw_deg\n20,5,90\n", "p.csv").payload_kg);
  // Only the header counts: a comment after the column names is a comment.
  EXPECT_FALSE(parse_steering_table("t_s,pitch_deg,yaw_deg\n20,5,90\n# payload_kg = 3\n", "p.csv").payload_kg);
  Mission m = load_default_case().mission;
  m.set_steering_table(t);
  EXPECT_DOUBLE_EQ(m.vehicle.payload_kg, 252.5);
  Mission n = load_default_case().mission;
  const double before = n.vehicle.payload_kg;
  n.set_steering_table(parse_steering_table("t_s,pitch_deg,yaw_deg\n20,5,90\n", "p.csv"));
  EXPECT_DOUBLE_EQ(n.vehicle.payload_kg, before);
  EXPECT_EQ(key_of("# payload_kg = heavy\nt_s,pitch_deg,yaw_deg\n20,5,90\n"), "line 1, payload_kg");
  EXPECT_EQ(key_of("# payload_kg = -1\nt_s,pitch_deg,yaw_deg\n20,5,90\n"), "line 1, payload_kg");
  EXPECT_EQ(key_of("# payload_kg = 1\n# payload_kg = 2\nt_s,pitch_deg,yaw_deg\n20,5,90\n"), "line 2, payload_kg");
}

}  // namespace

namespace {

// `# interpolation = collocation`: the rows are collocation segments (node, midpoint,
// node), flown through each by the quadratic through its rows. Two segments carrying
// two different quadratics of time (a kink at the shared node) are reproduced exactly,
// which PCHIP does not; and the throttle between the rows, held within the bounds the
// file states, is that quadratic where it lies within them.
TEST(SteeringTable, CollocationRowsFlyTheQuadraticOfEachSegment) {
  const auto p1 = [](double t) { return 20.0 + 0.3 * (t - 10.0) + 0.02 * (t - 10.0) * (t - 10.0); };
  const auto p2 = [&](double t) { return p1(20.0) + 0.9 * (t - 20.0) - 0.05 * (t - 20.0) * (t - 20.0); };
  const auto pitch = [&](double t) { return t <= 20.0 ? p1(t) : p2(t); };
  std::string text = "# interpolation = collocation\n# throttled_stage = 1\n# throttle_bounds = 1, 0.6, 1\n"
                     "t_s,burn,pitch_deg,yaw_deg,throttle\n";
  const double tau[] = {0.97, 0.6, 0.76, 0.8, 0.9};  // the first segment's quadratic dips below 0.6
  for (int i = 0; i < 5; ++i) {
    const double t = 10.0 + 5.0 * i;
    char row[128];
    std::snprintf(row, sizeof row, "%.6f,1,%.12f,90,%.3f\n", t, pitch(t), tau[i]);
    text += row;
  }
  const SteeringTable t = parse_steering_table(text, "table.csv");
  ASSERT_EQ(t.interpolation, TableInterpolation::kCollocation);
  ASSERT_EQ(t.throttle_bounds.size(), 1u);
  const EarthModel earth = EarthModel::paper();
  Vec7<double> x;
  x << earth.radius_m + 1e3, 0, 0, 0, 300.0, 300.0, 1e4;  // up = x, east = y
  double worst = 0.0;
  for (double time = 10.0; time <= 30.0; time += 0.37) {
    const Vec3<double> u = t.direction(earth, time, x, 1);
    worst = std::max(worst, std::fabs(rad_to_deg(std::acos(u(0))) - pitch(time)));
    EXPECT_NEAR(u(2), 0.0, 1e-12);  // yaw 90: east
  }
  EXPECT_LT(worst, 1e-9);
  SteeringTable pchip = t;
  pchip.interpolation = TableInterpolation::kPchip;
  EXPECT_GT(std::fabs(rad_to_deg(std::acos(pchip.direction(earth, 21.3, x, 1)(0))) - pitch(21.3)), 1e-3);

  // The throttle: 16 samples a segment, evenly over it; the quadratic through 0.97,
  // 0.6, 0.76 held at 0.6 where it dips below, the second segment's quadratic as it is.
  const auto s = t.throttle_samples(0, 5, 8, 0.6, 1.0);
  ASSERT_EQ(s.size(), 33u);
  EXPECT_DOUBLE_EQ(s[16].first, 20.0);
  EXPECT_NEAR(s[16].second, 0.76, 1e-12);
  EXPECT_NEAR(s[8].second, 0.6, 1e-12);
  const auto quad = [](double u) {  // through 0.76, 0.8, 0.9 at u = 0, 1/2, 1 of the second segment
    return 0.76 * 2 * (u - 0.5) * (u - 1) - 0.8 * 4 * u * (u - 1) + 0.9 * 2 * u * (u - 0.5);
  };
  EXPECT_DOUBLE_EQ(s[20].first, 22.5);
  EXPECT_NEAR(s[20].second, quad(0.25), 1e-12);
  const auto low = t.throttle_samples(0, 5, 8);  // without bounds: the dip below 0.6
  double lowest = 1.0, held = 1.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    lowest = std::min(lowest, low[i].second);
    held = std::min(held, s[i].second);
  }
  EXPECT_LT(lowest, 0.595);  // the quadratic's minimum near 0.59 on the first segment
  EXPECT_DOUBLE_EQ(held, 0.6);

  // Bad headers and rows not in segments of three.
  EXPECT_EQ(key_of("# interpolation = cubic\nt_s,pitch_deg,yaw_deg\n0,1,2\n"), "line 1, interpolation");
  EXPECT_EQ(key_of("# interpolation = collocation\nt_s,pitch_deg,yaw_deg\n0,1,2\n5,2,3\n"), "interpolation");
  EXPECT_EQ(key_of("# interpolation = collocation\nt_s,burn,pitch_deg,yaw_deg\n0,1,1,2\n5,1,2,3\n9,1,2,3\n"
                   "9,2,2,3\n10,2,2,3\n"),
            "interpolation");
  EXPECT_EQ(key_of("# throttled_stage = 1\n# throttle_bounds = 1, 0.7\nt_s,burn,pitch_deg,yaw_deg,throttle\n0,1,1,2,1\n"),
            "line 2, throttle_bounds");
  EXPECT_EQ(key_of("# throttled_stage = 1\n# throttle_bounds = 1, 0.7, 0.6\nt_s,burn,pitch_deg,yaw_deg,throttle\n"
                   "0,1,1,2,1\n"),
            "throttle_bounds of stage 1");
  EXPECT_EQ(key_of("# throttled_stage = 1\n# throttle_bounds = 2, 0.6, 1\nt_s,burn,pitch_deg,yaw_deg,throttle\n"
                   "0,1,1,2,1\n"),
            "throttle_bounds of stage 2");
}

}  // namespace
