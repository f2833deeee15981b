// The worked example of docs/architecture.md, "Adding a constraint": a constraint of
// the user's own added to every program of the pipeline through
// OptimizeRequest::extend. The altitude at the end of the first stage's burn is capped
// below where the paper's optimal ascent burns it out; the cap must be active in the
// solution, hold in the CVODE re-flight, and cost steering.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimize.hpp"

namespace {

using namespace ascendo;

opt::OptimizeRequest paper_request(const CaseFile& c) {
  opt::OptimizeRequest rq;
  rq.injection = opt::InjectionTarget{c.target->radius_m, c.target->inertial_speed_mps,
                                      c.target->inertial_flight_angle_deg, opt::VelocityFrameKind::kInertial};
  rq.sim = c.sim;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  return rq;
}

double burnout_altitude_m(const opt::OptimizeReport& r) {
  const Eigen::VectorXd& x = r.result.phases.front().state.back();
  return x.head<3>().norm() - r.mission.earth.radius_m;
}

TEST(ArchitectureExample, CapOnTheFirstStageBurnoutAltitude) {
  const CaseFile c = load_default_case();
  opt::OptimizeRequest rq = paper_request(c);
  const opt::OptimizeReport free_run = opt::optimize(c.mission, rq);
  ASSERT_EQ(free_run.status, "solved");
  const double free_alt = burnout_altitude_m(free_run);

  // --- the example: 2 km below the free optimum's stage-1 burnout altitude --------
  const double cap_m = free_alt - 2e3;
  rq.extend = [cap_m](opt::ProgramPieces& p) {
    const opt::PhaseLayout& burn1 = p.problem.phase(p.burns.front());
    const double Re = p.mission.earth.radius_m;
    p.problem.add_function_constraint<3, 1>(
        "stage 1 burnout altitude cap", opt::gather_inputs<3>({{burn1.final_state().offset, 3}}),
        [Re](const auto* r, auto* g) {
          using std::sqrt;
          g[0] = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) - Re;
        },
        {-Re}, {cap_m}, {1e4});
  };
  const opt::OptimizeReport capped = opt::optimize(c.mission, rq);
  // ------------------------------------------------------------------------------

  ASSERT_EQ(capped.status, "solved");
  EXPECT_NEAR(burnout_altitude_m(capped), cap_m, 1.0);  // active, to Ipopt's tolerance
  // The re-flight burns stage 1 out at the cap too, to the re-flight's accuracy.
  const double reflown = capped.resimulated->simulation.burns.front().end.altitude_m;
  EXPECT_NEAR(reflown, cap_m, 100.0);
  std::printf("stage 1 burnout: free %.1f m, cap %.1f m, capped %.1f m, re-flown %.1f m; steering %.6f -> %.6f\n",
              free_alt, cap_m, burnout_altitude_m(capped), reflown, free_run.result.objective,
              capped.result.objective);
  // A binding constraint costs steering.
  EXPECT_GT(capped.result.objective, free_run.result.objective);
}

}  // namespace
