// A fixed-step RK4 reference for the optimiser tests: a second formulation of the
// ascent beside the collocation. It flies the program's own burn dynamics
// (opt::BurnDynamics, one per ProgramBurn of program_burns()) with the classical
// Runge–Kutta scheme of sim/runge_kutta.hpp, so it shares the force model with the
// transcription and nothing else: no defects, no mesh, no solver. The CVODE
// simulator remains the production source of guesses and of the re-flight
// (opt/from_simulation.hpp); these helpers keep the optimiser's tests and benchmark
// independent of it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/types.hpp"
#include "ascendo/dynamics/cartesian.hpp"
#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/opt/solver.hpp"
#include "ascendo/sim/mission.hpp"
#include "ascendo/sim/runge_kutta.hpp"

namespace rk4_reference {

/// The dynamics AscentProgram<Atmosphere, Cd> flies on burn phase `burn`: the
/// mission's Earth, reference area and CL with the given smooth models.
template <class Atmosphere, class DragCoefficient>
ascendo::opt::BurnDynamics<Atmosphere, DragCoefficient> burn_dynamics(const ascendo::Mission& mission,
                                                                      const Atmosphere& atm,
                                                                      const DragCoefficient& cd,
                                                                      const ascendo::opt::ProgramBurn& burn) {
  const ascendo::opt::SmoothAero<DragCoefficient> aero{cd, mission.vehicle.aero.cl,
                                                       mission.vehicle.aero.reference_area_m2};
  return {mission.earth, atm, aero, burn.thrust_N, burn.mass_flow_kgps, {}};
}

/// ECI state at the end of the mission's pitch program, flown on the first burn
/// phase: a vertical rise of pitch.rise_duration_s from the pad (site latitude
/// geocentric, r = Re, moving with the Earth), then pitch.kick_duration_s with the
/// thrust at pitch.kick_angle_deg from the current vertical towards the mission's
/// azimuth. RK4 steps of at most `dt` seconds. The state's time is rise + kick.
template <class Atmosphere, class DragCoefficient>
ascendo::Vec7<double> liftoff_rk4(const ascendo::Mission& mission, const Atmosphere& atm,
                                  const DragCoefficient& cd, double dt = 0.01) {
  using ascendo::Vec3;
  using ascendo::Vec7;
  const ascendo::EarthModel& e = mission.earth;
  const double lat = mission.site.latitude_deg * ascendo::kRadPerDeg;
  const double lon = mission.site.longitude_deg * ascendo::kRadPerDeg;
  const double az = mission.azimuth_deg * ascendo::kRadPerDeg;
  const double kick = mission.pitch.kick_angle_deg * ascendo::kRadPerDeg;
  const double rise_s = mission.pitch.rise_duration_s, kick_s = mission.pitch.kick_duration_s;
  const Vec3<double> up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  Vec7<double> x;
  x.head<3>() = e.radius_m * up;
  x.segment<3>(3) = Vec3<double>(-e.omega_radps * x(1), e.omega_radps * x(0), 0.0);
  x(6) = mission.vehicle.liftoff_mass_kg();
  const std::vector<ascendo::opt::ProgramBurn> burns = ascendo::opt::program_burns(mission, {}, 0.0);
  const auto dyn = burn_dynamics(mission, atm, cd, burns.front());
  const auto f = [&](double t, const Vec7<double>& y) {
    // "Up" is the current radial direction; the kick tilts it towards the azimuth.
    const Vec3<double> u_up = y.head<3>().normalized();
    const Vec3<double> east = Vec3<double>(0.0, 0.0, 1.0).cross(u_up).normalized();
    const Vec3<double> north = u_up.cross(east);
    const double k = t < rise_s ? 0.0 : kick;
    const Vec3<double> u = std::cos(k) * u_up + std::sin(k) * (std::sin(az) * east + std::cos(az) * north);
    Vec7<double> d;
    dyn(t, y.data(), u.data(), static_cast<const double*>(nullptr), d.data());
    return d;
  };
  const auto n = [dt](double span) { return static_cast<std::size_t>(std::max(1.0, std::ceil(span / dt))); };
  x = ascendo::rk4_integrate(f, 0.0, x, rise_s, n(rise_s));
  return ascendo::rk4_integrate(f, rise_s, x, rise_s + kick_s, n(kick_s));
}

/// The gravity turn from `start` (thrust along the Earth-relative velocity) through
/// every burn of `burns` at its nominal duration, dropping each burn's mass at its
/// end, sampled every `dt` seconds or less: a guess with one phase per burn.
template <class Atmosphere, class DragCoefficient>
ascendo::opt::AscentGuess gravity_turn_guess_rk4(const ascendo::Mission& mission, const Atmosphere& atm,
                                                 const DragCoefficient& cd,
                                                 const std::vector<ascendo::opt::ProgramBurn>& burns,
                                                 const ascendo::opt::ProgramStart& start, double dt = 0.5) {
  using ascendo::Vec3;
  using ascendo::Vec7;
  const ascendo::EarthModel& e = mission.earth;
  ascendo::opt::AscentGuess g;
  Vec7<double> x = start.state;
  double t = start.time_s;
  const auto direction = [&](const Vec7<double>& y) {
    const Vec3<double> r = y.head<3>();
    return Vec3<double>(ascendo::relative_velocity(e, r, Vec3<double>(y.segment<3>(3))).normalized());
  };
  for (const ascendo::opt::ProgramBurn& b : burns) {
    if (b.coast_max_s > 0.0) throw std::invalid_argument("gravity_turn_guess_rk4: coasts are not flown");
    const auto dyn = burn_dynamics(mission, atm, cd, b);
    const auto f = [&](double tt, const Vec7<double>& y) {
      const Vec3<double> u = direction(y);
      Vec7<double> d;
      dyn(tt, y.data(), u.data(), static_cast<const double*>(nullptr), d.data());
      return d;
    };
    const double D = b.nominal_duration_s;
    const int steps = std::max(2, static_cast<int>(std::ceil(D / dt)));
    const double h = D / steps;
    ascendo::opt::PhaseGuess pg;
    for (int i = 0; i <= steps; ++i) {
      pg.time_s.push_back(t);
      pg.state.push_back(x);
      pg.control.push_back(direction(x));
      if (i < steps) {
        x = ascendo::rk4_step(f, t, x, h);
        t += h;
      }
    }
    g.phases.push_back(std::move(pg));
    x(6) -= b.dropped_kg;
  }
  return g;
}

/// Re-integrates the optimal control of `result` (the quadratic interpolant of each
/// burn, normalised by the dynamics) with RK4 from the solution's first state and
/// returns the state at the end of the last burn. Steps of at most `dt` seconds,
/// aligned with the mesh. Between burns it drops each burn's mass and, for a burn
/// that cut off early, the propellant left unburnt, ṁ (D_nominal − D).
template <class Atmosphere, class DragCoefficient>
ascendo::Vec7<double> resimulate_rk4(const ascendo::Mission& mission, const Atmosphere& atm,
                                     const DragCoefficient& cd,
                                     const std::vector<ascendo::opt::ProgramBurn>& burns,
                                     const ascendo::opt::SolveResult& result, double dt = 0.1) {
  using ascendo::Vec7;
  if (result.phases.size() != burns.size())
    throw std::invalid_argument("resimulate_rk4: one solved phase per burn (no coasts) is needed");
  Vec7<double> x = result.phases.front().state.front();
  for (std::size_t k = 0; k < burns.size(); ++k) {
    const ascendo::opt::PhaseTrajectory& ph = result.phases[k];
    const auto dyn = burn_dynamics(mission, atm, cd, burns[k]);
    const auto f = [&](double tt, const Vec7<double>& y) {
      const Eigen::VectorXd u = ph.control_at(tt);
      Vec7<double> d;
      dyn(tt, y.data(), u.data(), static_cast<const double*>(nullptr), d.data());
      return d;
    };
    const int segments = static_cast<int>(ph.time_s.size() - 1) / 2;
    const double duration = ph.end_time_s() - ph.start_time_s();
    const double hseg = duration / segments;
    const int sub = std::max(1, static_cast<int>(std::ceil(hseg / dt)));
    for (int s = 0; s < segments; ++s)
      x = ascendo::rk4_integrate(f, ph.start_time_s() + s * hseg, x, ph.start_time_s() + (s + 1) * hseg,
                                 static_cast<std::size_t>(sub));
    if (k + 1 < burns.size()) {
      const double unburnt =
          burns[k].min_duration_s > 0.0 ? burns[k].mass_flow_kgps * (burns[k].nominal_duration_s - duration) : 0.0;
      x(6) -= burns[k].dropped_kg + unburnt;
    }
  }
  return x;
}

}  // namespace rk4_reference
