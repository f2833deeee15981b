// The paper's ascent for the optimiser tests and benchmark: the rocket of Tables 1–2,
// La Guajira, azimuth 45°, the Table 3 injection target. The mission comes from the
// embedded case (ascendo::load_default_case()); the models are the fixture's own, so
// the tests do not depend on fit files: the exponential atmosphere and a smooth
// Cd(Mach) bump shaped like the paper's Fig. 4 description (≈0.34 at Mach 1, ≈0.10
// from Mach 4 up). The start (t = 15 s, after the rise and a 0.55° kick) and the
// gravity-turn guess are flown with the RK4 reference (rk4_reference.hpp), not with
// the CVODE simulator.
//
// The stages keep the figures this fixture has always flown, Table 2's printed
// burn times (130.4, 188.4, 150.0 s) and Table 1's printed third-stage structure
// (117.85 kg), where the case file carries the burn times that reproduce Table 2's
// thrusts exactly and the structure that adds up to Table 1's total: the problem,
// and so the benchmark's figures, stay those of the earlier formulation.
#pragma once

#include <cmath>
#include <vector>

#include "ascendo/core/angles.hpp"
#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/sim/mission.hpp"
#include "rk4_reference.hpp"

namespace ascent_fixture {

struct BumpCd {
  template <class T>
  T operator()(const T& mach) const {
    using std::exp;
    const T d = (mach - 1.0) / 0.8;
    return 0.10 + 0.24 * exp(-d * d);
  }
};

using Program = ascendo::opt::AscentProgram<ascendo::ExponentialAtmosphere, BumpCd>;

inline constexpr double kRiseTime_s = 5.0;
inline constexpr double kKickAngle_deg = 0.55;
inline constexpr double kKickTime_s = 10.0;
inline constexpr double kAzimuth_deg = 45.0;

/// The embedded paper case with the fixture's pitch program and stage figures (see
/// the file comment) and the exponential atmosphere.
inline ascendo::Mission paper_mission() {
  ascendo::Mission m = ascendo::load_default_case().mission;
  m.site.latitude_deg = ascendo::dms_to_deg(12, 3, 20);
  m.site.longitude_deg = -ascendo::dms_to_deg(72, 9, 35);
  m.azimuth_deg = kAzimuth_deg;
  m.pitch.rise_duration_s = kRiseTime_s;
  m.pitch.kick_angle_deg = kKickAngle_deg;
  m.pitch.kick_duration_s = kKickTime_s;
  m.atmosphere = ascendo::ExponentialAtmosphere{};
  const double burn_s[3] = {130.4, 188.4, 150.0};
  for (std::size_t k = 0; k < 3; ++k) m.vehicle.stages.at(k).burn_time_s = burn_s[k];
  m.vehicle.stages.at(2).structure_kg = 117.85;
  m.vehicle.payload_kg = 200.0;
  return m;
}

/// Paper Table 3: radius, inertial speed and inertial flight angle from the vertical.
inline ascendo::opt::InjectionTarget paper_target() {
  ascendo::opt::InjectionTarget t;
  t.radius_m = 6649.7e3;
  t.speed_mps = 8041.57;
  t.flight_angle_deg = 90.94;
  t.frame = ascendo::opt::VelocityFrameKind::kInertial;
  return t;
}

/// What an AscentProgram of the paper's ascent is built from.
struct PaperSetup {
  ascendo::Mission mission;
  ascendo::ExponentialAtmosphere atmosphere;
  ascendo::opt::ProgramOptions options;
  ascendo::opt::ProgramStart start;
  ascendo::opt::AscentGuess guess;
  std::vector<ascendo::opt::ProgramBurn> burns;
};

/// The paper's ascent from the end of the kick (RK4), `segments` per burn, with the
/// RK4 gravity turn as the guess.
inline PaperSetup paper_setup(int segments) {
  PaperSetup s;
  s.mission = paper_mission();
  s.options.steer_from = ascendo::opt::SteerFrom::kKick;
  s.options.segments_per_burn = segments;
  s.start.time_s = kRiseTime_s + kKickTime_s;
  s.start.state = rk4_reference::liftoff_rk4(s.mission, s.atmosphere, BumpCd{});
  s.burns = ascendo::opt::program_burns(s.mission, s.options, s.start.time_s);
  s.guess = rk4_reference::gravity_turn_guess_rk4(s.mission, s.atmosphere, BumpCd{}, s.burns, s.start);
  return s;
}

/// The program of `setup` without cost or target.
inline Program bare_program(const PaperSetup& setup) {
  return Program(setup.mission, setup.atmosphere, BumpCd{}, setup.options, setup.start, setup.guess);
}

/// The paper's problem: minimum ∫ ε² dt (weight 1) to the injection `target`.
inline Program paper_program(const PaperSetup& setup, const ascendo::opt::InjectionTarget& target = paper_target()) {
  Program p = bare_program(setup);
  p.add_steering_cost(1.0);
  p.add_injection_target(target);
  return p;
}

}  // namespace ascent_fixture
