// The paper's optimal ascent built from the CVODE gravity turn of the default case,
// solved with the smooth fits, and re-flown open loop by the CVODE simulator with
// the case's own models: the re-flown injection must land on the collocation one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/opt/from_simulation.hpp"
#include "ascendo/opt/optimiser_models.hpp"
#include "ascendo/sim/runge_kutta.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

using PaperProgram = AscentProgram<SmoothAtmosphere, SmoothCd>;

std::string fits_dir() { return std::string(ASCENDO_SOURCE_DIR) + "/data/fits"; }

// The paper's Table 3 injection state, as the default case's [target] states it.
InjectionTarget table3(const CaseFile& c) {
  if (!c.target) throw InputError(c.mission.source, "target", "the paper case has no [target]");
  return {c.target->radius_m, c.target->inertial_speed_mps, c.target->inertial_flight_angle_deg,
          VelocityFrameKind::kInertial};
}

// The solution re-integrated with classical RK4 (step <= dt) through the same smooth
// models (the program's atmosphere, the smooth Cd `cd`) and burn dynamics as the collocation, steered by the control interpolant of
// each burn: an integrator independent of both Hermite-Simpson and CVODE. Returns the
// state at the end of the last burn (no coasts, no cut-offs).
Vec7<double> reflight_rk4(const PaperProgram& program, const SmoothCd& cd, const SolveResult& result, double dt) {
  const Mission& m = program.mission();
  const std::vector<ProgramBurn>& burns = program.burn_data();
  EXPECT_EQ(result.phases.size(), burns.size());
  const SmoothAero<SmoothCd> aero{cd, m.vehicle.aero.cl, m.vehicle.aero.reference_area_m2};
  Vec7<double> x = result.phases.front().state.front().head<7>();
  for (std::size_t k = 0; k < burns.size(); ++k) {
    const PhaseTrajectory& ph = result.phases[k];
    const PaperProgram::Burn dyn{m.earth, program.atmosphere(), aero, burns[k].thrust_N, burns[k].mass_flow_kgps, {}};
    const auto f = [&](double t, const Vec7<double>& y) {
      const Eigen::VectorXd u = ph.control_at(t);
      Vec7<double> d;
      dyn(t, y.data(), u.data(), static_cast<const double*>(nullptr), d.data());
      return d;
    };
    // Integrate segment by segment: the control interpolant is smooth inside each.
    const int segments = static_cast<int>(ph.time_s.size() - 1) / 2;
    const double h = (ph.end_time_s() - ph.start_time_s()) / segments;
    const int sub = std::max(1, static_cast<int>(std::ceil(h / dt)));
    for (int s = 0; s < segments; ++s)
      x = rk4_integrate(f, ph.start_time_s() + s * h, x, ph.start_time_s() + (s + 1) * h,
                        static_cast<std::size_t>(sub));
    if (k + 1 < burns.size()) x(6) -= burns[k].dropped_kg;
  }
  return x;
}

TEST(OptFromSimulation, GuessFollowsTheSimulatedGravityTurn) {
  const CaseFile c = load_default_case();
  const SimulatedStart s = start_from_simulation(c.mission, c.sim, SteerFrom::kKick);
  ASSERT_EQ(s.guess.phases.size(), c.mission.vehicle.stages.size());
  // The start is the end of the pitch kick, and it is the guess's first sample.
  const double t_kick = c.mission.pitch.rise_duration_s + c.mission.pitch.kick_duration_s;
  EXPECT_NEAR(s.start.time_s, t_kick, 1e-9);
  EXPECT_EQ((s.guess.phases.front().state.front() - Eigen::VectorXd(s.start.state)).norm(), 0.0);
  // Consecutive burns are back to back and the mass drops by the structure.
  double t_end = s.start.time_s;
  for (std::size_t k = 0; k < s.guess.phases.size(); ++k) {
    const PhaseGuess& g = s.guess.phases[k];
    EXPECT_NEAR(g.time_s.front(), t_end, 1e-9);
    EXPECT_NEAR(g.time_s.back(), g.time_s.front() + c.mission.vehicle.stages[k].burn_time_s -
                                     (k == 0 ? t_kick : 0.0),
                1e-6);
    // Constant mass flow: the burn consumes exactly its propellant.
    EXPECT_NEAR(g.state.front()(6) - g.state.back()(6),
                c.mission.vehicle.stages[k].propellant_kg *
                    (k == 0 ? 1.0 - t_kick / c.mission.vehicle.stages[0].burn_time_s : 1.0),
                1e-6);
    if (k > 0) {
      const PhaseGuess& p = s.guess.phases[k - 1];
      EXPECT_NEAR(p.state.back()(6) - g.state.front()(6), c.mission.vehicle.stages[k - 1].structure_kg,
                  1e-6);
    }
    // Thrust along the Earth-relative velocity at every sample.
    for (std::size_t i = 0; i < g.time_s.size(); ++i) {
      const Vec3<double> r = g.state[i].head<3>(), v = g.state[i].segment<3>(3);
      EXPECT_LT(angle_squared(Vec3<double>(g.control[i]), relative_velocity(c.mission.earth, r, v)), 1e-20);
    }
    t_end = g.time_s.back();
  }
  // Replaying the gravity turn's own direction as a SteeringLaw reproduces the
  // gravity turn: a check of the stage numbering and the time base of the law.
  struct GravityTurn final : SteeringLaw {
    EarthModel e;
    Vec3<double> direction(double, const Vec7<double>& x, int) const override {
      return relative_velocity(e, Vec3<double>(x.head<3>()), Vec3<double>(x.segment<3>(3))).normalized();
    }
  } law;
  law.e = c.mission.earth;
  SimOptions o = c.sim;
  o.propagate_stages = false;
  const SimulationResult again = simulate(c.mission, o, law);
  ASSERT_TRUE(again.injection.has_value());
  EXPECT_NEAR(again.injection->r_m, s.guess_injection.r_m, 1e-3);
  EXPECT_NEAR(again.injection->inertial_speed_mps, s.guess_injection.inertial_speed_mps, 1e-6);
}

TEST(OptFromSimulation, SolvedPaperProblemResimulatesWithCvode) {
  const CaseFile c = load_default_case();
  const OptimiserModels models = load_optimiser_models(c.mission, fits_dir());
  const SimulatedStart s = start_from_simulation(c.mission, c.sim, SteerFrom::kKick);
  // The paper's program: 20 segments per burn, minimum steering, Table 3 at injection.
  PaperProgram program(c.mission, std::get<SmoothAtmosphere>(models.atmosphere), models.cd, ProgramOptions{},
                       s.start, s.guess);
  program.add_steering_cost(1.0);
  program.add_injection_target(table3(c));
  const SolveResult result = solve(program.problem());
  std::printf("%s\n", result.brief_report().c_str());
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.worst_constraint;
  EXPECT_GT(result.objective, 0.0);

  // The collocation meets the Table 3 target (inertial frame).
  const FlightPoint col = collocation_injection(c.mission, result);
  EXPECT_NEAR(col.r_m, 6649.7e3, 1e-3);
  EXPECT_NEAR(col.inertial_speed_mps, 8041.57, 1e-5);
  EXPECT_NEAR(col.inertial_flight_angle_deg, 90.94, 1e-6);

  const Resimulation re = resimulate(c.mission, c.sim, result);
  const FlightPoint& sim = re.injection;
  std::printf("collocation: r = %.4f km, V = %.4f m/s, gamma = %.5f deg\n", col.r_m / 1e3,
              col.inertial_speed_mps, col.inertial_flight_angle_deg);
  std::printf("CVODE:       r = %.4f km, V = %.4f m/s, gamma = %.5f deg\n", sim.r_m / 1e3,
              sim.inertial_speed_mps, sim.inertial_flight_angle_deg);
  EXPECT_NEAR(sim.t_s, col.t_s, 1e-9);
  EXPECT_NEAR(sim.mass_kg, col.mass_kg, 1e-6);
  // The re-flown injection differs from the collocation one by the transcription
  // error of the 20-segment mesh, measured: -19.9 m, -0.0116 m/s, +0.00041 deg
  // (docs/reproduction.md, "Optimised pitch program"). The re-flight's own integrator
  // error is 0.04 m (case at rtol 1e-12, atol 1000 x smaller). Bound: 1.5 x the
  // measured gap, so that a transcription that converges worse (a wrong defect
  // weight, a control interpolant of lower order) fails.
  EXPECT_NEAR(sim.r_m, col.r_m, 1.5 * 19.9);
  EXPECT_NEAR(sim.inertial_speed_mps, col.inertial_speed_mps, 1.5 * 0.0116);
  EXPECT_NEAR(sim.inertial_flight_angle_deg, col.inertial_flight_angle_deg, 1.5 * 0.00041);
  EXPECT_TRUE(re.simulation.reached_orbit());

  // The gap is the transcription's, not the fits': the smooth Cd in the simulator,
  // and an RK4 re-integration with both smooth models, land within 2 m and 1 cm/s of
  // the CVODE flight with the tables (measured: 0.3 m).
  Mission smooth_cd = c.mission;
  smooth_cd.vehicle.aero.cd_model = models.cd;
  const FlightPoint sim_s = resimulate(smooth_cd, c.sim, result).injection;
  EXPECT_NEAR(sim_s.r_m, sim.r_m, 2.0);
  EXPECT_NEAR(sim_s.inertial_speed_mps, sim.inertial_speed_mps, 0.01);
  const FlightPoint rk4 = describe_state(c.mission, col.t_s, reflight_rk4(program, models.cd, result, 0.05));
  EXPECT_NEAR(rk4.r_m, sim.r_m, 2.0);
  EXPECT_NEAR(rk4.inertial_speed_mps, sim.inertial_speed_mps, 0.01);
  EXPECT_NEAR(rk4.inertial_flight_angle_deg, sim.inertial_flight_angle_deg, 1e-4);
}

TEST(OptFromSimulation, RejectsWhatTheOptimiserCannotFly) {
  CaseFile c = load_default_case();
  c.mission.staging.separation_offset_s = 1.0;
  EXPECT_THROW(start_from_simulation(c.mission, c.sim, SteerFrom::kKick), InputError);
  EXPECT_THROW(start_from_simulation(c.mission, c.sim, SteerFrom::kLiftoff), InputError);
  c = load_default_case();
  EXPECT_THROW(load_optimiser_models(c.mission, fits_dir() + "/no_such_dir"), InputError);
}

TEST(OptFromSimulation, SteeringAnglesOfKnownDirections) {
  const EarthModel e = EarthModel::paper();
  // On the equator at longitude 0, moving east relative to the ground at 1 km/s.
  Vec7<double> x = Vec7<double>::Zero();
  x(0) = e.radius_m + 100e3;
  x(4) = 1000.0 + e.omega_radps * x(0);
  x(6) = 1000.0;
  const SteeringAngles up = steering_angles(e, x, Vec3<double>(2.0, 0.0, 0.0));
  EXPECT_NEAR(up.pitch_deg, 0.0, 1e-12);
  EXPECT_NEAR(up.angle_of_attack_deg, 90.0, 1e-9);
  // 30° from the vertical towards the north-east (heading 45°).
  const double c = std::cos(deg_to_rad(30.0)), s = std::sin(deg_to_rad(30.0));
  const SteeringAngles ne =
      steering_angles(e, x, Vec3<double>(c, s * std::sqrt(0.5), s * std::sqrt(0.5)));
  EXPECT_NEAR(ne.pitch_deg, 30.0, 1e-9);
  EXPECT_NEAR(ne.yaw_deg, 45.0, 1e-9);
  // Angle to the eastward relative velocity: cos = sin 30° · cos 45°.
  EXPECT_NEAR(ne.angle_of_attack_deg, rad_to_deg(std::acos(s * std::sqrt(0.5))), 1e-9);
}

}  // namespace
