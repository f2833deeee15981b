// The optimiser's phases of a restart (opt/ascent_program.hpp, program_burns): the
// case's restartable stage 2 becomes burn, free coast, burn of the same stage, with
// no mass dropped between its burns, the cut-off free between the fixed boundaries,
// and the gravity-turn guess with a coast sampled between cut-off and restart.
#include <gtest/gtest.h>

#include <string>

#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/opt/from_simulation.hpp"

namespace {

using namespace ascendo;

Mission restart_case() {
  return load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/liquid_kourou_restart.toml").mission;
}

TEST(RestartProgram, BurnCoastBurnOfOneStageWithoutAStaging) {
  const Mission m = restart_case();
  const Stage& s2 = m.vehicle.stages[1];
  ASSERT_EQ(s2.restart_cutoff_s.size(), 1u);
  opt::ProgramOptions o;
  const std::vector<opt::ProgramBurn> b = opt::program_burns(m, o, 18.0);
  // Stage 1: its throttle corners; stage 2: the fairing drop at 15 s, the cut-off, the restart.
  std::size_t first2 = 0;
  while (b[first2].stage == 1) ++first2;
  ASSERT_EQ(b.size(), first2 + 3);
  const opt::ProgramBurn &fair = b[first2], &before = b[first2 + 1], &after = b[first2 + 2];
  EXPECT_FALSE(fair.restart);
  EXPECT_EQ(fair.cutoff_end, -1);
  EXPECT_NEAR(fair.end_burn_s, 15.0, 1e-9);
  EXPECT_EQ(before.cutoff_end, 0);
  EXPECT_DOUBLE_EQ(before.dropped_kg, 0.0);  // no separation at the cut-off
  EXPECT_DOUBLE_EQ(before.coast_max_s, 0.0);
  EXPECT_TRUE(after.restart);
  EXPECT_EQ(after.cutoff_begin, 0);
  EXPECT_FALSE(after.starts_stage);
  EXPECT_DOUBLE_EQ(after.coast_max_s, 2.0 * s2.restart_coast_s[0]);
  EXPECT_NEAR(after.end_burn_s, s2.burn_time_s, 1e-9);
  // The burns together last the stage's burn: the propellant is shared.
  EXPECT_NEAR(fair.nominal_duration_s + before.nominal_duration_s + after.nominal_duration_s, s2.burn_time_s, 1e-9);
  o.restart_coast_max_s = 5000.0;
  EXPECT_DOUBLE_EQ(opt::program_burns(m, o, 18.0).back().coast_max_s, 5000.0);
  // An early cut-off of a restarting stage is refused, naming the stage's key.
  o.cutoff_min_s = {0.0, 100.0};
  try {
    o.validate(m);
    ADD_FAILURE() << "a cut-off of a restarting stage was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "vehicle.stages[1].restart_cutoff_s");
  }
}

TEST(RestartProgram, TheGuessSamplesTheCoastBetweenCutoffAndRestart) {
  Mission m = restart_case();
  m.vehicle.stages[1].restart_coast_s = {60.0};  // the gravity turn survives a short coast
  const opt::SimulatedStart s = opt::start_from_simulation(m, SimOptions{}, opt::SteerFrom::kKick, 5.0);
  const std::size_t nb = m.vehicle.burn_phases().size();
  ASSERT_EQ(s.guess.phases.size(), nb);
  ASSERT_EQ(s.guess.coasts.size(), nb);
  const opt::PhaseGuess& c = s.guess.coasts[nb - 1];
  ASSERT_GE(c.time_s.size(), 2u);
  EXPECT_NEAR(c.time_s.back() - c.time_s.front(), 60.0, 1e-9);
  EXPECT_NEAR(c.time_s.front(), s.guess.phases[nb - 2].time_s.back(), 1e-9);
  EXPECT_NEAR(c.time_s.back(), s.guess.phases[nb - 1].time_s.front(), 1e-9);
  EXPECT_NEAR(c.state.front()(6), c.state.back()(6), 1e-9);  // no mass leaves in the coast
}

}  // namespace
