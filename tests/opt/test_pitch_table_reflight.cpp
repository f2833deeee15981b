// An optimised steering program re-flown from the file `ascendo optimize --csv`
// writes (pitch_program.csv, io/optimize_report.hpp) as a steering table
// (io/table_csv.hpp): the simulator reaches the orbit of the optimiser's own CVODE
// re-flight, which flies the solved control interpolant itself. The file states
// `# interpolation = collocation`: the table flies through each segment the quadratic
// through the printed pitch and yaw of its node, midpoint and node, measured at the
// actual position; the re-flight the quadratic through the ECI directions. The two
// land within 2 m of each other here (PCHIP through the same rows: 24 m and 174 m on the
// paper case, 4 m and 38 m on the boosters case, in perigee and apogee), and
// 100 m is asked. Paper case (kick start) and the boosters case (lift-off start).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ascendo/io/case_file.hpp"
#include "ascendo/io/optimize_report.hpp"
#include "ascendo/io/table_csv.hpp"
#include "ascendo/opt/optimize.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

std::string source(const std::string& rel) { return std::string(ASCENDO_SOURCE_DIR) + "/" + rel; }

// Flies the report's pitch_program.csv with the report's mission (the case with the
// solution's payload) and compares with its re-flight.
void expect_table_reflight_matches(const OptimizeReport& rep, const SimOptions& sim, double tol_m) {
  ASSERT_TRUE(rep.resimulated) << rep.status << " " << rep.reflight_error;
  std::string text;
  for (const CsvFile& f : optimize_csv_files(rep))
    if (f.name == "pitch_program.csv") text = f.text;
  ASSERT_FALSE(text.empty());
  Mission m = rep.mission;
  m.steering_table = parse_steering_table(text, "pitch_program.csv");
  const SimulationResult r = simulate(m, sim);
  ASSERT_TRUE(r.injection && r.orbit) << r.termination;
  const double Re = m.earth.radius_m;
  const OrbitalElements& a = rep.resimulated->orbit;
  const OrbitalElements& b = *r.orbit;
  const double dperi = b.perigee_radius_m() - a.perigee_radius_m(), dapo = b.apogee_radius_m() - a.apogee_radius_m();
  const double dr = r.injection->r_m - rep.resimulated->injection.r_m;
  std::printf("table re-flight - optimiser re-flight: perigee %+.1f m, apogee %+.1f m, injection radius %+.1f m, "
              "speed %+.3f m/s (perigee %.3f km)\n",
              dperi, dapo, dr, r.injection->inertial_speed_mps - rep.resimulated->injection.inertial_speed_mps,
              (a.perigee_radius_m() - Re) / 1e3);
  // The same rows by PCHIP, for comparison.
  m.steering_table->interpolation = TableInterpolation::kPchip;
  const SimulationResult pchip = simulate(m, sim);
  if (pchip.orbit)
    std::printf("the same rows by PCHIP: perigee %+.1f m, apogee %+.1f m\n",
                pchip.orbit->perigee_radius_m() - a.perigee_radius_m(), pchip.orbit->apogee_radius_m() - a.apogee_radius_m());
  EXPECT_EQ(r.outcome, rep.resimulated->simulation.outcome);
  EXPECT_LT(std::fabs(dperi), tol_m);
  EXPECT_LT(std::fabs(dapo), tol_m);
  EXPECT_LT(std::fabs(dr), tol_m);
}

TEST(PitchTableReflight, PaperTable3FromTheKick) {
  const CaseFile c = load_default_case();
  OptimizeRequest rq;
  rq.injection = InjectionTarget{c.target->radius_m, c.target->inertial_speed_mps, c.target->inertial_flight_angle_deg,
                                 VelocityFrameKind::kInertial};
  rq.sim = c.sim;
  rq.fits_dir = source("data/fits");
  const OptimizeReport rep = optimize(c.mission, rq);
  ASSERT_EQ(rep.status, "solved");
  expect_table_reflight_matches(rep, c.sim, 100.0);
}

TEST(PitchTableReflight, BoostersFromLiftoff) {
  const CaseFile c = load_case_file(source("data/cases/boosters_andoya.toml"));
  OptimizeRequest rq;
  rq.objective = AscentObjective::kMaximumPayload;
  rq.orbit.perigee_altitude_m = 250e3;
  rq.orbit.apogee_altitude_m = 800e3;
  rq.sim = c.sim;
  rq.program.steer_from = SteerFrom::kLiftoff;
  rq.fits_dir = source("data/fits");
  const OptimizeReport rep = optimize(c.mission, rq);
  ASSERT_EQ(rep.status, "solved");
  expect_table_reflight_matches(rep, c.sim, 100.0);
}

}  // namespace
