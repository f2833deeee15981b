// The throttled burn dynamics (opt/ascent_dynamics.hpp, ThrottledBurnDynamics): its
// Jacobian by the Dual numbers the transcription uses against central finite
// differences, the throttle included; its rate against the simulator's right-hand
// side (flight_rate) fed the thrust of the same throttle through the schedule path
// (BurnPhase::vacuum_thrust_at of a constant schedule) and against τ T_vac − p A_e
// by hand; and the throttle bounds refused where they make no sense.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/frames.hpp"
#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/autodiff.hpp"
#include "ascendo/sim/simulator.hpp"
#include "ascendo/vehicle/smooth_cd.hpp"

namespace {

using namespace ascendo;
using Throttled = opt::ThrottledBurnDynamics<ExponentialAtmosphere, SmoothCd>;

struct KourouCase {
  Mission mission = load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/liquid_kourou.toml").mission;
  ExponentialAtmosphere atm{1.225, 7200.0, 288.0};
  SmoothCd cd = SmoothCd::from_json(std::string(ASCENDO_SOURCE_DIR) + "/data/fits/cd_paper.json");
  BurnPhase phase;
  KourouCase() {
    mission.atmosphere = atm;  // both consumers fly the same smooth models
    mission.vehicle.aero.cd_model = cd;
    mission.vehicle.stages[0].throttle_min = 0.6;
    mission.vehicle.stages[0].throttle_max = 1.0;
    phase = mission.vehicle.burn_phases().front();
  }
  Throttled dynamics() const {
    return {mission.earth, atm, {cd, 0.0, mission.vehicle.aero.reference_area_m2}, mission.wind_copy(), phase};
  }
  Vec7<double> state(double h, double V, double gamma_deg, double mass) const {
    Vec7<double> s;
    s << mission.earth.radius_m + h, deg_to_rad(5.2), deg_to_rad(-52.8), V, deg_to_rad(gamma_deg), deg_to_rad(90.0), mass;
    return spherical_to_cartesian_eci(mission.earth, 0.0, s);
  }
};

TEST(ThrottledDynamics, OnePhaseForTheThrottleableStage) {
  const KourouCase s;
  // The schedule's corners are not phase boundaries of a throttleable stage: stage 1 is
  // one phase to burnout, at the engines' full-throttle thrust and mass flow.
  EXPECT_EQ(s.phase.stage, 1);
  EXPECT_NEAR(s.phase.end_s, s.mission.vehicle.stages[0].burn_time_s, 1e-9);
  EXPECT_NEAR(s.phase.stage_mdot_kgps, 9 * 25500.0 / (kG0_mps2 * 311.0), 1e-9);
}

TEST(ThrottledDynamics, JacobianMatchesFiniteDifferences) {
  const KourouCase s;
  const Throttled f = s.dynamics();
  const Vec7<double> x = s.state(11e3, 330.0, 40.0, 9000.0);
  const double u[4] = {0.5, 0.3, 0.8, 0.73};
  constexpr int N = 11;  // x (7) and u (4)
  using D = opt::Dual<N>;
  D xa[7], ua[4], da[7];
  for (int i = 0; i < 7; ++i) xa[i] = D::variable(x(i), i);
  for (int i = 0; i < 4; ++i) ua[i] = D::variable(u[i], 7 + i);
  f(D(0.0), xa, ua, static_cast<const D*>(nullptr), da);
  double y[N];
  for (int i = 0; i < 7; ++i) y[i] = x(i);
  for (int i = 0; i < 4; ++i) y[7 + i] = u[i];
  for (int a = 0; a < N; ++a) {
    const double h = a < 3 ? 1.0 : a < 6 ? 1e-3 : a == 6 ? 1e-2 : 1e-6;
    double yp[N], ym[N], dp[7], dm[7];
    for (int b = 0; b < N; ++b) yp[b] = ym[b] = y[b];
    yp[a] += h;
    ym[a] -= h;
    f(0.0, yp, yp + 7, static_cast<const double*>(nullptr), dp);
    f(0.0, ym, ym + 7, static_cast<const double*>(nullptr), dm);
    for (int i = 0; i < 7; ++i) {
      const double fd = (dp[i] - dm[i]) / (2.0 * h);
      EXPECT_NEAR(da[i].v(a), fd, 1e-6 * (std::fabs(fd) + 1e-6)) << "d f" << i << " / d y" << a;
    }
  }
  // The throttle's column: the mass rate is −τ-proportional, −ṁ_full per unit τ.
  EXPECT_NEAR(da[6].v(10), -s.phase.stage_mdot_kgps, 1e-12 * s.phase.stage_mdot_kgps);
}

TEST(ThrottledDynamics, ThrustEqualsTheSimulatorsForceModelAtTheSameThrottle) {
  const KourouCase s;
  const Throttled f = s.dynamics();
  for (double tau : {0.6, 0.75, 0.9, 1.0})
    for (double h : {0.0, 8e3, 30e3}) {
      const Vec7<double> x = s.state(h + 15.0, 50.0 + 0.02 * h, 20.0, 11000.0);
      const Vec3<double> dir = Vec3<double>(0.3, -0.2, 0.9).normalized();
      const double u[4] = {dir(0), dir(1), dir(2), tau};
      Vec7<double> d;
      f(0.0, x.data(), u, static_cast<const double*>(nullptr), d.data());
      // The simulator's path: a constant schedule at τ, through BurnPhase::vacuum_thrust_at.
      BurnPhase scheduled = s.phase;
      scheduled.throttle = ThrottleSchedule({{0.0, tau}}, "test", "throttle");
      double vac = 0.0, mdot = 0.0;
      scheduled.vacuum_thrust_at(12.0, vac, mdot);
      const Vec7<double> sim = flight_rate(s.mission, x, dir, vac, mdot, s.phase.exit_area_m2);
      for (int i = 0; i < 7; ++i) EXPECT_NEAR(d(i), sim(i), 1e-12 * (std::fabs(sim(i)) + 1.0)) << i;
      // By hand: thrust τ T_vac − p A_e along the direction, mass flow τ ṁ_full.
      const AeroState<double> a = aero_state(s.mission.earth, s.atm, x, s.mission.wind_model());
      const double thrust = tau * s.phase.stage_thrust_N - a.pressure_pa * s.phase.exit_area_m2;
      const Vec7<double> coast = flight_rate(s.mission, x, Vec3<double>::Zero(), 0.0, 0.0);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(d(3 + i) - coast(3 + i), thrust / x(6) * dir(i), 1e-9);
      EXPECT_NEAR(d(6), -tau * s.phase.stage_mdot_kgps, 1e-12);
    }
}

TEST(ThrottledDynamics, BoundsRefused) {
  const auto refused = [](double lo, double hi, bool liquid, const std::string& what) {
    KourouCase s;
    Stage& st = s.mission.vehicle.stages[0];
    st.throttle_min = lo;
    st.throttle_max = hi;
    st.liquid = liquid;
    try {
      s.mission.vehicle.validate("case.toml");
      ADD_FAILURE() << "accepted [" << lo << ", " << hi << "]";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("case.toml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("vehicle.stages[0].throttle_min"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused(std::nan(""), 1.0, true, "finite");
  refused(0.9, 0.6, true, "must not exceed");
  refused(0.0, 1.0, true, "positive");
  refused(-0.1, 1.0, true, "positive");
  refused(0.6, 1.2, true, "at most 1");
  refused(0.6, 1.0, false, "not liquid");
  // 1 % of the stage's thrust leaves a negative thrust at sea level.
  refused(0.01, 1.0, true, "sea level");
  KourouCase ok;
  EXPECT_NO_THROW(ok.mission.vehicle.validate("case.toml"));
}

}  // namespace
