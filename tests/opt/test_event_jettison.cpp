// Altitude- and pressure-triggered jettisons in the optimiser (opt/ascent_program.hpp,
// ProgramStart::event_jettisons) on the Kourou example (data/cases/liquid_kourou.toml)
// with its fairing dropped by a trigger instead of a time: the program cuts the burn
// where the guess flight met the trigger, chooses that boundary's time with the state
// on the trigger, and the CVODE re-flight drops the fairing by its own trigger.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ascendo/core/geodetic.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/opt/from_simulation.hpp"
#include "ascendo/opt/optimize.hpp"
#include "kourou_request.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

CaseFile kourou(Jettison::Trigger trigger, double value) {
  CaseFile c = load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/liquid_kourou.toml");
  Jettison& f = c.mission.vehicle.jettisons.at(0);
  f.trigger = trigger;
  f.value = value;
  return c;
}

using test::kourou_request;

// The re-flight's drop of jettison 1 (the simulator's event).
const FlightEvent* reflown_drop(const OptimizeReport& rep) {
  const auto& ev = rep.resimulated->simulation.events;
  const auto it = std::find_if(ev.begin(), ev.end(), [](const FlightEvent& e) {
    return e.kind == EventKind::kJettison && e.body == 0 && e.jettison == 1;
  });
  return it == ev.end() ? nullptr : &*it;
}

// Verified by the re-flight, with the one event-triggered drop placed by the program.
::testing::AssertionResult solved_with_one_event_drop(const OptimizeReport& rep) {
  if (rep.status != "solved") return ::testing::AssertionFailure() << "status " << rep.status;
  if (rep.solution.event_jettisons.size() != 1)
    return ::testing::AssertionFailure() << rep.solution.event_jettisons.size() << " event drops";
  return ::testing::AssertionSuccess();
}

// The state of the solution at the end of the burn its event jettison ends.
Eigen::VectorXd boundary_state(const OptimizeReport& rep, double t_s) {
  for (const PhaseTrajectory& ph : rep.result.phases)
    if (!ph.is_coast() && std::fabs(ph.end_time_s() - t_s) < 1e-9) return ph.state.back();
  ADD_FAILURE() << "no phase ends at the jettison's boundary " << t_s << " s";
  return Eigen::VectorXd::Zero(7);
}

TEST(EventJettison, TheProgramCutsTheBurnWhereTheGuessFlightMetTheAltitude) {
  const CaseFile c = kourou(Jettison::Trigger::kAltitude, 110e3);
  const OptimizeRequest rq = kourou_request(c);
  const OptimizeSetup s = prepare(c.mission, rq);
  ASSERT_EQ(s.start.start.event_jettisons.size(), 1u);
  const JettisonTiming& e = s.start.start.event_jettisons[0];
  EXPECT_EQ(e.jettison, 0);
  EXPECT_EQ(e.stage, 2);
  // The guess's burn before the drop ends on the trigger altitude (the gravity turn's
  // root, to the integrator's tolerance), and its time is the stage-2 clock's.
  // The simulator's phases (the drop by its trigger cuts none) and one more cut.
  ASSERT_EQ(s.burns.size(), c.mission.vehicle.burn_phases().size() + 1);
  int cut = -1;
  for (std::size_t k = 0; k < s.burns.size(); ++k)
    if (s.burns[k].event_end == 0) cut = static_cast<int>(k);
  ASSERT_GE(cut, 0);
  const ProgramBurn& before = s.burns[static_cast<std::size_t>(cut)];
  const ProgramBurn& after = s.burns[static_cast<std::size_t>(cut) + 1];
  EXPECT_EQ(before.stage, 2);
  EXPECT_EQ(after.event_begin, 0);
  EXPECT_NEAR(before.end_burn_s, e.after_ignition_s, 1e-9);
  EXPECT_NEAR(before.dropped_kg, 50.0, 1e-9);
  EXPECT_NEAR(before.nominal_duration_s + after.nominal_duration_s, c.mission.vehicle.stages[1].burn_time_s, 1e-6);
  if (s.start.generator == GuessFrom::kGravityTurn) {
    const PhaseGuess& g = s.start.guess.phases.at(static_cast<std::size_t>(cut));
    EXPECT_NEAR(g.time_s.back(), e.t_s, 1e-6);
    EXPECT_NEAR(surface_height_m(c.mission.earth, Vec3<double>(g.state.back().head<3>())), 110e3, 1.0);
  }
  // Without the guess flight's timing the program cannot place it.
  try {
    program_burns(c.mission, rq.program, s.start.start.time_s);
    ADD_FAILURE() << "an event jettison without timing was accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("vehicle.jettison[0].altitude_m"), std::string::npos) << err.what();
  }
}

TEST(EventJettison, RefusedWhereTheProgramCannotPlaceIt) {
  // Never met by the guess flight: an altitude above the orbit.
  const CaseFile high = kourou(Jettison::Trigger::kAltitude, 900e3);
  try {
    prepare(high.mission, kourou_request(high));
    ADD_FAILURE() << "an altitude the guess never reaches was accepted";
  } catch (const InputError& err) {
    const std::string w = err.what();
    EXPECT_NE(w.find("vehicle.jettison[0].altitude_m"), std::string::npos) << w;
    EXPECT_NE(w.find("never"), std::string::npos) << w;
  }
  // In a stage whose throttle the program chooses.
  CaseFile q = kourou(Jettison::Trigger::kDynamicPressureBelow, 2e3);
  q.mission.vehicle.stages[0].throttle_min = 0.6;
  q.mission.vehicle.stages[0].throttle_max = 1.0;
  try {
    program_burns(q.mission, ProgramOptions{}, 18.0, {{0, 1, 100.0, 100.0}});
    ADD_FAILURE() << "an event jettison in a throttled stage was accepted";
  } catch (const InputError& err) {
    const std::string w = err.what();
    EXPECT_NE(w.find("vehicle.jettison[0].dynamic_pressure_below_pa"), std::string::npos) << w;
    EXPECT_NE(w.find("throttle"), std::string::npos) << w;
  }
  // Before the optimisation starts (the end of the kick, 18 s).
  const CaseFile early = kourou(Jettison::Trigger::kAltitude, 500.0);
  try {
    program_burns(early.mission, ProgramOptions{}, 18.0, {{0, 1, 10.0, 10.0}});
    ADD_FAILURE() << "an event jettison before the start was accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("vehicle.jettison[0].altitude_m"), std::string::npos) << err.what();
  }
}

TEST(EventJettison, AltitudeTriggeredFairingVerifiesOnTheReflight) {
  const CaseFile c = kourou(Jettison::Trigger::kAltitude, 110e3);
  const OptimizeReport rep = optimize(c.mission, kourou_request(c));
  ASSERT_EQ(rep.status, "solved");
  ASSERT_EQ(rep.solution.event_jettisons.size(), 1u);
  const JettisonTiming& e = rep.solution.event_jettisons[0];
  EXPECT_EQ(e.stage, 2);
  // The boundary state is on the trigger altitude (geodetic, as the simulator measures).
  const Eigen::VectorXd x = boundary_state(rep, e.t_s);
  EXPECT_NEAR(surface_height_m(c.mission.earth, Vec3<double>(x.head<3>())), 110e3, 1.0);
  // The stage-2 clock of the boundary: the burning seconds since stage 2's ignition.
  EXPECT_NEAR(e.after_ignition_s, e.t_s - rep.solution.stage_burn_s[0], 1e-6);
  // The re-flight drops the fairing by its own trigger, where the optimiser put it.
  const FlightEvent* drop = reflown_drop(rep);
  ASSERT_NE(drop, nullptr);
  EXPECT_NEAR(drop->at.altitude_m, 110e3, 1.0);
  EXPECT_NEAR(drop->at.t_s, e.t_s, 0.1);
  std::printf("altitude trigger: payload %.2f kg, boundary %.3f s (re-flown drop %.3f s), perigee %.2f km, apogee "
              "%.2f km, iterations %d in %d solves\n",
              rep.solution.payload_kg, e.t_s, drop->at.t_s, (rep.resimulated->orbit.perigee_radius_m() - 6378137.0) / 1e3,
              (rep.resimulated->orbit.apogee_radius_m() - 6378137.0) / 1e3, rep.iterations_total, rep.solves);
}

TEST(EventJettison, PressureTriggeredFairingDropsOnTheFallingSide) {
  const double q_drop = 2e3;
  const CaseFile c = kourou(Jettison::Trigger::kDynamicPressureBelow, q_drop);
  const OptimizeReport rep = optimize(c.mission, kourou_request(c));
  ASSERT_TRUE(solved_with_one_event_drop(rep));
  const JettisonTiming& e = rep.solution.event_jettisons[0];
  // After the maximum of q (the re-flight's), where the re-flight drops it.
  const FlightEvent* max_q = rep.resimulated->simulation.max_q();
  ASSERT_NE(max_q, nullptr);
  EXPECT_GT(e.t_s, max_q->at.t_s + 10.0);
  const FlightEvent* drop = reflown_drop(rep);
  ASSERT_NE(drop, nullptr);
  EXPECT_NEAR(drop->at.dynamic_pressure_pa, q_drop, 0.01 * q_drop);
  EXPECT_NEAR(drop->at.t_s, e.t_s, 0.1);
  std::printf("pressure trigger: payload %.2f kg, boundary %.3f s (stage %d, re-flown drop %.3f s), perigee %.2f km, "
              "apogee %.2f km, iterations %d in %d solves\n",
              rep.solution.payload_kg, e.t_s, e.stage, drop->at.t_s,
              (rep.resimulated->orbit.perigee_radius_m() - 6378137.0) / 1e3,
              (rep.resimulated->orbit.apogee_radius_m() - 6378137.0) / 1e3, rep.iterations_total, rep.solves);
}

// The usual fairing criterion: the free-molecular heat flux ½ρv³ falling through
// 1135 W/m². The re-flight drops it where its own flux (recomputed from the flown air at
// the drop's state) meets the value, at the optimiser's boundary and after max q.
TEST(EventJettison, HeatFluxTriggeredFairingVerifiesOnTheReflight) {
  const double flux = 1135.0;
  const CaseFile c = kourou(Jettison::Trigger::kHeatFluxBelow, flux);
  const OptimizeReport rep = optimize(c.mission, kourou_request(c));
  ASSERT_TRUE(solved_with_one_event_drop(rep));
  const JettisonTiming& e = rep.solution.event_jettisons[0];
  const FlightEvent* drop = reflown_drop(rep);
  ASSERT_NE(drop, nullptr);
  const AeroState<double> a =
      aero_state(c.mission.earth, c.mission.flown_atmosphere(), drop->at.x_eci, c.mission.wind_model());
  EXPECT_NEAR(0.5 * a.density_kgpm3 * std::pow(a.speed_mps, 3), flux, 0.01 * flux);
  EXPECT_NEAR(drop->at.t_s, e.t_s, 0.1);
  const FlightEvent* max_q = rep.resimulated->simulation.max_q();
  ASSERT_NE(max_q, nullptr);
  EXPECT_GT(e.t_s, max_q->at.t_s);
  // The flux, not q, sets the drop: q is far below 1135 Pa there.
  EXPECT_LT(drop->at.dynamic_pressure_pa, 0.1 * flux);
  std::printf("heat-flux trigger: payload %.2f kg, boundary %.3f s (stage %d, re-flown drop %.3f s at %.1f km), "
              "perigee %.2f km, apogee %.2f km, iterations %d in %d solves\n",
              rep.solution.payload_kg, e.t_s, e.stage, drop->at.t_s, drop->at.altitude_m / 1e3,
              (rep.resimulated->orbit.perigee_radius_m() - 6378137.0) / 1e3,
              (rep.resimulated->orbit.apogee_radius_m() - 6378137.0) / 1e3, rep.iterations_total, rep.solves);
}

}  // namespace
