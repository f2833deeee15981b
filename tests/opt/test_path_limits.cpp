// Path limits of the ascent (opt/path_limits.hpp): the warnings' thresholds, the
// angle-of-attack bound in every burn of every stage (or the first N), and the turn
// rate of the thrust direction, each measured here from the solution's own states and
// controls rather than read from the program.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimiser_models.hpp"
#include "ascendo/opt/optimize.hpp"
#include "ascendo/opt/path_limits.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

double angle(const Vec3<double>& a, const Vec3<double>& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// ---- warnings --------------------------------------------------------------------

PathExtremes one_burn(const std::vector<std::array<double, 3>>& points) {  // (t, q, alpha_deg)
  PathExtremes e;
  PhaseExtremes p;
  p.burn = 2;
  p.stage = 1;
  for (const auto& [t, q, a] : points) p.add(t, q, a * kRadPerDeg, UsualPathValues::kLoadedQ_pa);
  e.phases.push_back(p);
  e.finish();
  return e;
}

TEST(PathLimits, WarnsOnlyBeyondTheUsualValues) {
  // 10 deg at 4 kPa (not loaded), 5 deg at 6 kPa, 240 kPa deg, 59 kPa: nothing unusual.
  const PathExtremes ok = one_burn({{10.0, 4e3, 10.0}, {20.0, 6e3, 5.0}, {30.0, 40e3, 6.0}, {40.0, 59e3, 0.0}});
  EXPECT_NEAR(ok.max_q_alpha_pa_rad, 240e3 * kRadPerDeg, 1e-6);
  EXPECT_DOUBLE_EQ(ok.max_loaded_aoa_deg, 6.0);  // 6 deg at 40 kPa is loaded...
  // ...and above 5 deg: one warning, naming the phase and the time.
  std::vector<std::string> w = path_warnings(ok, "test");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("angle of attack 6.00 deg"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("burn 2 (stage 1), t = 30.00 s"), std::string::npos) << w[0];

  const PathExtremes quiet = one_burn({{10.0, 4e3, 10.0}, {20.0, 6e3, 5.0}, {30.0, 48e3, 5.0}, {40.0, 59e3, 0.0}});
  EXPECT_TRUE(path_warnings(quiet, "test").empty());

  const PathExtremes loud = one_burn({{10.0, 61e3, 0.0}, {20.0, 51e3, 5.0}});  // 255 kPa deg, 61 kPa
  w = path_warnings(loud, "re-flight");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("q-alpha 255.0 kPa deg"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("dynamic pressure 61.00 kPa"), std::string::npos) << w[1];
  EXPECT_NE(w[1].find("re-flight"), std::string::npos) << w[1];
}

TEST(PathLimits, CoastsMeasureQOnly) {
  PhaseExtremes c;
  c.coast = true;
  c.add(5.0, 1e3, 1.0, UsualPathValues::kLoadedQ_pa);  // an α given to a coast is ignored
  EXPECT_DOUBLE_EQ(c.max_dynamic_pressure_pa, 1e3);
  EXPECT_EQ(c.max_angle_of_attack_deg, 0.0);
  EXPECT_EQ(c.max_q_alpha_pa_rad, 0.0);
}

TEST(PathLimits, ValidateNamesTheField) {
  AscentPathLimits l;
  l.max_pitch_rate_dps = -1.0;
  try {
    l.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "max_pitch_rate_dps");
  }
  l = {};
  l.aoa_stages = -1;
  EXPECT_THROW(l.validate(), InputError);
}

// ---- solves of the paper case ------------------------------------------------------

OptimizeRequest paper_request(const CaseFile& c) {
  OptimizeRequest rq;
  rq.injection = InjectionTarget{c.target->radius_m, c.target->inertial_speed_mps, c.target->inertial_flight_angle_deg,
                                 VelocityFrameKind::kInertial};
  rq.sim = c.sim;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  return rq;
}

// The worst margin of the angle-of-attack bound over the collocation points of the
// burns of each stage (1-based index): min over points of cos ε − (w cos α_max − (1 − w)),
// w = 1 − exp(−q/q_fade), ε between the thrust and the Earth-relative velocity, q from
// the optimiser's smooth atmosphere (the paper case's sphere: h = |r| − Re); and the
// largest α where q exceeds 1 kPa, where the bound is α_max itself to 1e-8.
struct AoaCheck {
  std::vector<double> margin, loaded_aoa_deg;
};
AoaCheck aoa_per_stage(const OptimizeReport& rep, const OptimiserModels& models, double bound_deg) {
  const EarthModel& earth = rep.mission.earth;
  AoaCheck out;
  out.margin.assign(rep.mission.vehicle.stages.size() + 1, 1.0);
  out.loaded_aoa_deg.assign(out.margin.size(), 0.0);
  const double c = std::cos(deg_to_rad(bound_deg)), q_fade = AscentPathLimits::kDefaultAoaFadeQ_pa;
  std::size_t burn = 0;
  for (const PhaseTrajectory& ph : rep.result.phases) {
    if (ph.is_coast()) continue;
    const auto s = static_cast<std::size_t>(rep.burn_stage.at(burn++));
    for (std::size_t j = 0; j < ph.time_s.size(); ++j) {
      const Vec3<double> r = ph.state[j].head<3>(), v = ph.state[j].segment<3>(3);
      const Vec3<double> w = v - Vec3<double>(0.0, 0.0, earth.omega_radps).cross(r);
      const double rho = std::visit([&](const auto& atm) { return atm.at(r.norm() - earth.radius_m).density_kgpm3; },
                                    models.atmosphere);
      const double q = 0.5 * rho * w.squaredNorm();
      const double e = angle(ph.control[j].head<3>(), w);
      const double f = 1.0 - std::exp(-q / q_fade);
      out.margin[s] = std::min(out.margin[s], std::cos(e) - (f * c - (1.0 - f)));
      if (q > 1e3) out.loaded_aoa_deg[s] = std::max(out.loaded_aoa_deg[s], rad_to_deg(e));
    }
  }
  return out;
}

TEST(PathLimits, AngleOfAttackBoundHoldsInEveryStageOrTheFirstN) {
  const CaseFile c = load_default_case();
  OptimizeRequest rq;
  rq.orbit.circular_altitude_m = 400e3;
  rq.objective = AscentObjective::kMaximumPayload;
  rq.sim = c.sim;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  const OptimiserModels models = load_optimiser_models(c.mission, rq.fits_dir);
  const OptimizeReport free_run = optimize(c.mission, rq);
  ASSERT_TRUE(free_run.verified()) << free_run.status;
  const double bound = 3.0;
  const AoaCheck fr = aoa_per_stage(free_run, models, bound);
  rq.limits.max_angle_of_attack_deg = bound;
  const OptimizeReport all = optimize(c.mission, rq);
  rq.limits.aoa_stages = 1;
  const OptimizeReport first = optimize(c.mission, rq);
  ASSERT_TRUE(all.verified()) << all.status;
  ASSERT_TRUE(first.verified()) << first.status;
  const AoaCheck a = aoa_per_stage(all, models, bound), f1 = aoa_per_stage(first, models, bound);
  for (std::size_t s = 1; s < a.margin.size(); ++s)
    std::printf("stage %zu: bound margin free %.3e, every stage %.3e, stage 1 only %.3e; max alpha at q > 1 kPa "
                "%.3f, %.3f, %.3f deg\n", s, fr.margin[s], a.margin[s], f1.margin[s], fr.loaded_aoa_deg[s],
                a.loaded_aoa_deg[s], f1.loaded_aoa_deg[s]);
  EXPECT_LT(fr.margin[1], -0.01);  // the free ascent breaks the bound in stage 1 and 2
  EXPECT_LT(fr.margin[2], -1e-4);
  for (std::size_t s = 1; s < a.margin.size(); ++s) {
    EXPECT_GT(a.margin[s], -1e-7) << "stage " << s;
    EXPECT_LT(a.loaded_aoa_deg[s], bound + 1e-4) << "stage " << s;
  }
  EXPECT_GT(f1.margin[1], -1e-7);
  EXPECT_LT(f1.margin[2], -1e-4);  // stage 2 steers freely again
  // The bound costs payload. (Bounding stage 1 only is not found better: from the same
  // guess Ipopt ends at 187.66 kg against 187.90 kg with every stage bounded, a local
  // optimum of a non-convex problem.)
  EXPECT_LT(all.solution.payload_kg, free_run.solution.payload_kg);
  EXPECT_LT(first.solution.payload_kg, free_run.solution.payload_kg);
}

// The turn rate of the thrust direction between consecutive collocation points, across
// the shared instant of consecutive burns, and from the pitch kick's attitude at the
// start of the steering, in deg/s.
double max_turn_rate_dps(const OptimizeReport& rep, const Mission& m) {
  double worst = 0.0;
  const auto rate = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double dt) {
    worst = std::max(worst, rad_to_deg(angle(a.head<3>(), b.head<3>())) / dt);
  };
  const PhaseTrajectory* prev = nullptr;
  for (const PhaseTrajectory& ph : rep.result.phases) {
    const std::size_t n = ph.time_s.size();
    for (std::size_t j = 0; j + 1 < n; ++j) rate(ph.control[j], ph.control[j + 1], ph.time_s[j + 1] - ph.time_s[j]);
    if (prev) {
      const std::size_t l = prev->time_s.size() - 1;
      rate(prev->control[l - 1], ph.control[0], prev->time_s[l] - prev->time_s[l - 1]);
      rate(prev->control[l], ph.control[1], ph.time_s[1] - ph.time_s[0]);
    }
    prev = &ph;
  }
  // The kick: kick_angle from the vertical towards the azimuth (the sphere's axes).
  const PhaseTrajectory& first = rep.result.phases.front();
  const Vec3<double> r = first.state.front().head<3>();
  const Vec3<double> up = r.normalized();
  const Vec3<double> east = Vec3<double>(0.0, 0.0, 1.0).cross(up).normalized(), north = up.cross(east);
  const double k = deg_to_rad(m.pitch.kick_angle_deg), az = deg_to_rad(m.azimuth_deg);
  const Vec3<double> kick = std::cos(k) * up + std::sin(k) * (std::sin(az) * east + std::cos(az) * north);
  Eigen::VectorXd d(3);
  d << kick(0), kick(1), kick(2);
  rate(d, first.control.front(), first.time_s[1] - first.time_s[0]);
  return worst;
}

TEST(PathLimits, TurnRateLimitHoldsBetweenEveryPairOfPoints) {
  const CaseFile c = load_default_case();
  ASSERT_TRUE(c.mission.earth.is_sphere());
  OptimizeRequest rq = paper_request(c);
  const OptimizeReport free_run = optimize(c.mission, rq);
  ASSERT_TRUE(free_run.verified()) << free_run.status;
  const double free_rate = max_turn_rate_dps(free_run, c.mission);
  const double limit = 0.6;  // deg/s
  rq.limits.max_pitch_rate_dps = limit;
  const OptimizeReport run = optimize(c.mission, rq);
  ASSERT_TRUE(run.verified()) << run.status;
  const double rate = max_turn_rate_dps(run, c.mission);
  // The limit imposed in the last solve: the requested one, lowered by the re-flight's
  // back-off where the flown interpolant turned faster between the points.
  const double imposed = run.backoff.imposed.back().max_pitch_rate_dps;
  std::printf("max turn rate free %.4f deg/s, limited to %.2f (imposed %.6f): %.6f deg/s; steering cost %.6f -> %.6f, "
              "%d iterations\n",
              free_rate, limit, imposed, rate, free_run.result.objective, run.result.objective, run.result.iterations);
  EXPECT_GT(free_rate, 1.3 * limit);
  EXPECT_LE(imposed, limit);
  EXPECT_LE(rate, imposed * (1.0 + 1e-6) + 1e-9);
  EXPECT_GT(rate, 0.99 * imposed);  // and it binds
  EXPECT_GT(run.result.objective, free_run.result.objective);
}

// On a refined mesh the points are unevenly spaced: each pair's chord is held to the
// turn its own spacing allows (Δt = D Δτ), not the uniform mesh's D / 2N, so the rate
// between every pair stays within the limit and still binds.
TEST(PathLimits, TurnRateLimitHoldsOnARefinedMesh) {
  const CaseFile c = load_default_case();
  OptimizeRequest rq = paper_request(c);
  const double limit = 0.6;  // deg/s
  rq.limits.max_pitch_rate_dps = limit;
  rq.mesh.tolerance = 1e-7;
  const OptimizeReport run = optimize(c.mission, rq);
  ASSERT_TRUE(run.verified()) << run.status;
  ASSERT_TRUE(run.mesh && run.mesh->passes > 0);
  bool uneven = false;
  for (const std::vector<double>& nodes : run.mesh->nodes)
    for (std::size_t k = 2; k < nodes.size(); ++k)
      uneven = uneven || std::fabs((nodes[k] - nodes[k - 1]) - (nodes[1] - nodes[0])) > 1e-9;
  ASSERT_TRUE(uneven) << "the refinement left every mesh uniform";
  const double rate = max_turn_rate_dps(run, c.mission);
  const double imposed = run.backoff.imposed.back().max_pitch_rate_dps;
  std::printf("refined mesh (segments %d, %d, %d): max turn rate %.6f deg/s, imposed %.6f\n", run.mesh->segments[0],
              run.mesh->segments[1], run.mesh->segments[2], rate, imposed);
  EXPECT_LE(rate, imposed * (1.0 + 1e-6) + 1e-9);
  EXPECT_GT(rate, 0.99 * imposed);
}

}  // namespace
