// Guesses that do not depend on a lucky gravity turn (opt/from_simulation.hpp):
// the interpolated flight between the start and the target, and `auto`, which falls
// back to it where the gravity turn does not reach the end of the last burn. The
// solve from the fallback must end on the same optimum as the solve from the
// case's own (good) gravity turn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/from_simulation.hpp"
#include "ascendo/opt/optimize.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

std::string source(const char* rel) { return std::string(ASCENDO_SOURCE_DIR) + "/" + rel; }

InjectionTarget table3(const CaseFile& c) {
  return {c.target->radius_m, c.target->inertial_speed_mps, c.target->inertial_flight_angle_deg,
          VelocityFrameKind::kInertial};
}

constexpr double kFallingKickDeg = 3.0;

// A pitch kick far beyond the paper case's calibrated kick: the
// gravity turn lies down too early, and the vehicle hits the ground before the last
// burn ends (checked below with the simulator itself).
PitchProgram falling_kick(const Mission& m) {
  PitchProgram p = m.pitch;
  p.kick_angle_deg = kFallingKickDeg;
  return p;
}

TEST(OptGuess, InterpolatedGuessStartsOnTheLaunchStateAndEndsOnTheTargetRadius) {
  for (const SteerFrom from : {SteerFrom::kLiftoff, SteerFrom::kKick}) {
    const CaseFile c = load_default_case();
    ProgramOptions program;
    program.steer_from = from;
    GuessSettings settings;
    settings.from = GuessFrom::kInterpolate;
    const GuessTarget target = guess_target(c.mission.earth, table3(c), OrbitTarget{});
    const SimulatedStart s = start_with_guess(c.mission, c.sim, program, target, settings);
    EXPECT_EQ(s.generator, GuessFrom::kInterpolate);
    // The start is the simulator's: the pad at t = 0, or the end of the kick.
    const SimulatedStart turn = start_from_simulation(c.mission, c.sim, from);
    EXPECT_EQ(s.start.time_s, turn.start.time_s);
    EXPECT_EQ((s.start.state - turn.start.state).norm(), 0.0);
    ASSERT_EQ(s.guess.phases.size(), c.mission.vehicle.stages.size());
    // The first sample is the launch state exactly, at t0.
    const PhaseGuess& first = s.guess.phases.front();
    EXPECT_EQ(first.time_s.front(), s.start.time_s);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(first.state.front()(i), s.start.state(i)) << "component " << i;
    // Every burn lasts its stage's burn time (the first from the start), its mass
    // falls by the stage's flow, and each staging drops the stage's structure.
    double t = s.start.time_s;
    for (std::size_t k = 0; k < s.guess.phases.size(); ++k) {
      const Stage& st = c.mission.vehicle.stages[k];
      const PhaseGuess& g = s.guess.phases[k];
      EXPECT_NEAR(g.time_s.front(), t, 1e-9);
      const double D = st.burn_time_s - (k == 0 ? s.start.time_s : 0.0);
      EXPECT_NEAR(g.time_s.back() - g.time_s.front(), D, 1e-9);
      EXPECT_NEAR(g.state.front()(6) - g.state.back()(6), st.mdot_kgps() * D, 1e-6 * st.propellant_kg);
      if (k > 0) {
        EXPECT_NEAR(s.guess.phases[k - 1].state.back()(6) - g.state.front()(6),
                    c.mission.vehicle.stages[k - 1].structure_kg, 1e-6);
      }
      for (const Eigen::VectorXd& u : g.control) EXPECT_NEAR(u.norm(), 1.0, 1e-12);
      t = g.time_s.back();
    }
    // The last sample is on the target radius, and the last stage burnt out there.
    const Eigen::VectorXd& xf = s.guess.phases.back().state.back();
    EXPECT_NEAR(xf.head<3>().norm(), target.radius_m, 1e-3);
    EXPECT_NEAR(xf(6), c.mission.vehicle.payload_kg + c.mission.vehicle.stages.back().structure_kg, 1e-6);
  }
}

// The angle of the Earth-relative velocity from the local vertical of a sampled state,
// and the angle between a thrust direction and that velocity (degrees).
double flight_angle_deg(const EarthModel& e, const Eigen::VectorXd& x) {
  const Eigen::Vector3d r = x.head<3>(), w = x.segment<3>(3) - e.omega_radps * Eigen::Vector3d::UnitZ().cross(r);
  return std::acos(std::clamp(w.dot(r) / (w.norm() * r.norm()), -1.0, 1.0)) * 180.0 / M_PI;
}
double attack_deg(const EarthModel& e, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  const Eigen::Vector3d r = x.head<3>(), w = x.segment<3>(3) - e.omega_radps * Eigen::Vector3d::UnitZ().cross(r);
  const Eigen::Vector3d d = u.head<3>();
  return std::atan2(w.cross(d).norm(), w.dot(d)) * 180.0 / M_PI;
}
// The sample of `g` nearest to time t.
std::size_t nearest(const PhaseGuess& g, double t) {
  const auto it = std::min_element(g.time_s.begin(), g.time_s.end(),
                                   [t](double a, double b) { return std::fabs(a - t) < std::fabs(b - t); });
  return static_cast<std::size_t>(std::distance(g.time_s.begin(), it));
}

// After the kick the interpolated flight leaves the kick's state as the simulated
// zero-lift turn does (the simulator's gravity turn of the case, an independent
// formulation): its flight angle within 1 deg of the turn's 5 and 15 s after the kick
// and within 5 deg after 30 s, where a profile that turns at once is 20-30 deg off, and its
// first-stage thrust along the Earth-relative velocity.
TEST(OptGuess, InterpolatedGuessAfterTheKickLeavesItAsTheTurnDoes) {
  const CaseFile c = load_default_case();
  ProgramOptions program;
  program.steer_from = SteerFrom::kKick;
  GuessSettings settings;
  settings.from = GuessFrom::kInterpolate;
  const GuessTarget target = guess_target(c.mission.earth, table3(c), OrbitTarget{});
  const SimulatedStart s = start_with_guess(c.mission, c.sim, program, target, settings);
  const SimulatedStart turn = start_from_simulation(c.mission, c.sim, SteerFrom::kKick);
  const PhaseGuess &g = s.guess.phases.front(), &t = turn.guess.phases.front();
  const EarthModel& e = c.mission.earth;
  // (time, tolerance): the kinematic profile does not follow the turn's drag and lift-off
  // thrust losses, so it drifts from it as the turn steepens.
  for (const auto& [at, tol] : {std::pair{20.0, 1.0}, {30.0, 1.0}, {45.0, 5.0}}) {
    const double a_guess = flight_angle_deg(e, g.state[nearest(g, at)]);
    const double a_turn = flight_angle_deg(e, t.state[nearest(t, at)]);
    std::printf("t = %.0f s: interpolated %.2f deg, simulated turn %.2f deg from the vertical\n", at, a_guess, a_turn);
    EXPECT_NEAR(a_guess, a_turn, tol) << "at " << at << " s";
  }
  for (std::size_t i = 0; i < g.time_s.size(); ++i)
    EXPECT_LT(attack_deg(e, g.state[i], g.control[i]), 1e-6) << "at " << g.time_s[i] << " s";
}

TEST(OptGuess, GravityTurnThatHitsTheGroundGivesWayToTheInterpolation) {
  const CaseFile c = load_default_case();
  // The simulator itself: with this kick the gravity turn does not reach the end of
  // the last burn.
  Mission steep = c.mission;
  steep.pitch = falling_kick(c.mission);
  const SimulationResult flown = simulate(steep, c.sim);
  ASSERT_FALSE(flown.injection.has_value()) << flown.termination;

  ProgramOptions program;
  program.steer_from = SteerFrom::kLiftoff;
  const GuessTarget target = guess_target(c.mission.earth, table3(c), OrbitTarget{});
  GuessSettings settings;
  settings.pitch = falling_kick(c.mission);
  settings.from = GuessFrom::kGravityTurn;
  EXPECT_THROW(start_with_guess(c.mission, c.sim, program, target, settings), InputError);
  settings.from = GuessFrom::kAuto;
  const SimulatedStart s = start_with_guess(c.mission, c.sim, program, target, settings);
  EXPECT_EQ(s.generator, GuessFrom::kInterpolate);
  EXPECT_FALSE(s.gravity_turn_failure.empty());
  EXPECT_EQ(s.guess.phases.size(), c.mission.vehicle.stages.size());
}

// From lift-off the problem does not depend on the kick: the guess of a good gravity
// turn (the case's) and the fallback from a falling one end on the same optimum.
TEST(OptGuess, SolveFromTheFallbackEndsOnTheSameOptimum) {
  const CaseFile c = load_default_case();
  OptimizeRequest rq;
  rq.injection = table3(c);
  rq.sim = c.sim;
  rq.fits_dir = source("data/fits");
  rq.program.steer_from = SteerFrom::kLiftoff;
  const OptimizeReport good = optimize(c.mission, rq);
  ASSERT_EQ(good.status, "solved");
  EXPECT_EQ(good.guess_generator, "gravity-turn");
  EXPECT_TRUE(good.guess_note.empty());

  rq.guess_pitch = falling_kick(c.mission);
  const OptimizeReport fallback = optimize(c.mission, rq);
  std::printf("gravity turn: %d iterations, J = %.12g; interpolated: %d iterations, J = %.12g\n",
              good.result.iterations, good.result.objective, fallback.result.iterations, fallback.result.objective);
  ASSERT_EQ(fallback.status, "solved");
  EXPECT_EQ(fallback.guess_generator, "interpolate");
  EXPECT_FALSE(fallback.guess_note.empty());
  EXPECT_NEAR(fallback.result.objective, good.result.objective, 1e-6 * std::fabs(good.result.objective));
  EXPECT_LE(fallback.result.iterations, 25);
}

}  // namespace

// A corner of the robustness matrix (tools/bench/guess_matrix.py runs the whole): the
// boosters case from lift-off to the five-element orbit of tests/golden at 10
// segments per burn, from guesses of every generator, with gravity turns that reach
// orbit and one that hits the ground. Every run converges and verifies, the answers
// agree to 1e-6 in the objective, and the median iteration count is at most 25.
TEST(OptGuess, RobustnessMatrixCorner) {
  const CaseFile c = load_case_file(source("data/cases/boosters_andoya.toml"));
  OptimizeRequest base;
  base.objective = AscentObjective::kMaximumPayload;
  base.orbit.perigee_altitude_m = 250e3;
  base.orbit.apogee_altitude_m = 800e3;
  base.orbit.inclination_deg = 89.8;
  base.orbit.raan_deg = 15.2;
  base.orbit.arg_perigee_deg = 120.0;
  base.program.allow_yaw = true;
  base.program.steer_from = SteerFrom::kLiftoff;
  base.program.segments_per_burn = 10;
  base.sim = c.sim;
  base.fits_dir = source("data/fits");
  struct Combination {
    GuessFrom from;
    double kick_deg, rise_s;
    const char* made_by;
  };
  // Kick 5 deg after a 1 s rise: the gravity turn hits the ground (`ascendo
  // simulate` of the case with that kick), so auto interpolates.
  // Kick 0.5 deg after 5 s: the turn lofts to 1220 km, far from the target, so auto
  // interpolates (forced, the gravity turn takes hundreds of iterations from there).
  const Combination runs[] = {{GuessFrom::kGravityTurn, 3.0042334, 5.0, "gravity-turn"},
                              {GuessFrom::kAuto, 0.5, 5.0, "interpolate"},
                              {GuessFrom::kAuto, 5.0, 1.0, "interpolate"},
                              {GuessFrom::kInterpolate, 0.0, 0.0, "interpolate"}};
  std::vector<double> objectives;
  std::vector<int> iterations;
  for (const Combination& k : runs) {
    OptimizeRequest rq = base;
    rq.guess_from = k.from;
    if (k.from != GuessFrom::kInterpolate) {
      PitchProgram p = c.mission.pitch;
      p.kick_angle_deg = k.kick_deg;
      p.rise_duration_s = k.rise_s;
      rq.guess_pitch = p;
    }
    const OptimizeReport r = optimize(c.mission, rq);
    std::printf("%s kick %.4g rise %.3g: %s by %s, %d iterations, J = %.12g\n", to_string(k.from), k.kick_deg,
                k.rise_s, r.status.c_str(), r.guess_generator.c_str(), r.iterations_total, r.result.objective);
    EXPECT_EQ(r.status, "solved");
    EXPECT_EQ(r.guess_generator, k.made_by);
    if (r.status != "solved") continue;
    objectives.push_back(r.result.objective);
    iterations.push_back(r.iterations_total);
  }
  ASSERT_EQ(objectives.size(), std::size(runs));
  const auto [lo, hi] = std::minmax_element(objectives.begin(), objectives.end());
  EXPECT_LE(*hi - *lo, 1e-6 * std::fabs(*lo));
  std::sort(iterations.begin(), iterations.end());
  EXPECT_LE(0.5 * (iterations[1] + iterations[2]), 25.0);
}

// A throttle schedule in the interpolated guess: each burn phase's mass falls by the
// propellant its schedule burns (the integrated throttle, Vehicle::burn_phases), not by
// the full flow over the phase; at full flow the Kourou stage 1 (throttled through max
// q) would burn more than the vehicle's mass.
TEST(OptGuess, InterpolatedGuessBurnsTheThrottleSchedulesPropellant) {
  const CaseFile c = load_case_file(source("data/cases/liquid_kourou.toml"));
  const Vehicle& veh = c.mission.vehicle;
  const std::vector<BurnPhase> phases = veh.burn_phases();
  bool throttled = false;
  for (const BurnPhase& bp : phases) throttled = throttled || !bp.throttle.empty();
  ASSERT_TRUE(throttled) << "the case must fly a throttle schedule";
  ProgramOptions program;
  program.steer_from = SteerFrom::kLiftoff;
  GuessSettings settings;
  settings.from = GuessFrom::kInterpolate;
  OrbitTarget orbit;
  orbit.circular_altitude_m = 300e3;
  const GuessTarget target = guess_target(c.mission.earth, std::nullopt, orbit);
  const SimulatedStart s = start_with_guess(c.mission, c.sim, program, target, settings);
  ASSERT_EQ(s.guess.phases.size(), phases.size());
  double burnt_total = 0.0;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    const PhaseGuess& g = s.guess.phases[k];
    const double burnt = phases[k].throttle.empty() ? phases[k].mdot_kgps * phases[k].duration_s()
                                                    : phases[k].propellant_burnt_kg();
    EXPECT_NEAR(g.state.front()(6) - g.state.back()(6), burnt, 1e-6 * burnt) << "phase " << k;
    burnt_total += burnt;
  }
  double propellant = 0.0;
  for (const Stage& st : veh.stages) propellant += st.propellant_kg;
  EXPECT_NEAR(burnt_total, propellant, 1e-6 * propellant);
}
