// The wind in both consumers of the one force model: the collocation's burn and coast
// dynamics (opt/ascent_dynamics.hpp) with the mission's wind agree with the
// simulator's flight_rate at the same states; and an optimised ascent through a wind
// is met by its CVODE re-flight, which it would miss by far if the collocation flew
// still air.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/frames.hpp"
#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/optimize.hpp"
#include "ascendo/sim/simulator.hpp"
#include "ascendo/vehicle/smooth_cd.hpp"

namespace {

using namespace ascendo;

WindProfile jet() {
  WindProfile w;
  w.source = "test";
  w.altitude_m = {0.0, 3000.0, 11000.0, 18000.0, 30000.0};
  w.east_mps = {4.0, 15.0, 55.0, 20.0, 5.0};
  w.north_mps = {-3.0, 8.0, -12.0, 6.0, 0.0};
  w.rotation_deg = 15.0;
  w.scale = 1.2;
  return w;
}

TEST(WindDynamics, BurnAndCoastAgreeWithTheSimulatorInAWind) {
  Mission m = load_default_case().mission;
  const ExponentialAtmosphere atm{1.1, 7600.0, 250.0};
  const SmoothCd cd = SmoothCd::from_json(std::string(ASCENDO_SOURCE_DIR) + "/data/fits/cd_paper.json");
  m.atmosphere = atm;
  m.vehicle.aero.cd_model = cd;
  m.vehicle.aero.cl = 0.1;
  m.wind = jet();
  const opt::SmoothAero<SmoothCd> aero{cd, 0.1, m.vehicle.aero.reference_area_m2};
  const opt::BurnDynamics<ExponentialAtmosphere, SmoothCd> burn{m.earth, atm, aero, 8.3e5, 386.0, m.wind_copy()};
  const opt::CoastDynamics<ExponentialAtmosphere, SmoothCd> coast{m.earth, atm, aero, m.wind_copy()};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> h(0.0, 40e3), V(5.0, 2500.0), g(0.5, 120.0), a(0.0, 360.0),
      lat(-60.0, 60.0), lon(-180.0, 180.0), c(-1.0, 1.0);
  double largest_wind_effect = 0.0;
  for (int k = 0; k < 200; ++k) {
    Vec7<double> s;
    s << m.earth.radius_m + h(rng), deg_to_rad(lat(rng)), deg_to_rad(lon(rng)), V(rng), deg_to_rad(g(rng)),
        deg_to_rad(a(rng)), 2e4;
    const Vec7<double> x = spherical_to_cartesian_eci(m.earth, 0.0, s);
    const Vec3<double> u = Vec3<double>(c(rng), c(rng), c(rng)).normalized();
    const double* none = nullptr;
    Vec7<double> db, dc;
    burn(0.0, x.data(), u.data(), none, db.data());
    coast(0.0, x.data(), none, none, dc.data());
    const Vec7<double> fb = flight_rate(m, x, u, 8.3e5, 386.0), fc = flight_rate(m, x, Vec3<double>::Zero(), 0.0, 0.0);
    for (int i = 0; i < 7; ++i) {
      EXPECT_NEAR(db(i), fb(i), 1e-12 * (1.0 + std::fabs(fb(i)))) << k << " " << i;
      EXPECT_NEAR(dc(i), fc(i), 1e-12 * (1.0 + std::fabs(fc(i)))) << k << " " << i;
    }
    Mission still = m;
    still.wind.reset();
    largest_wind_effect =
        std::max(largest_wind_effect, (flight_rate(still, x, u, 8.3e5, 386.0) - fb).segment<3>(3).norm());
  }
  EXPECT_GT(largest_wind_effect, 0.1);  // the wind is a visible part of these rates
}

TEST(WindDynamics, OptimisedAscentThroughAWindIsMetByItsReflight) {
  const CaseFile c = load_default_case();
  opt::OptimizeRequest rq;
  rq.injection = opt::InjectionTarget{c.target->radius_m, c.target->inertial_speed_mps,
                                      c.target->inertial_flight_angle_deg, opt::VelocityFrameKind::kInertial};
  rq.sim = c.sim;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  Mission windy = c.mission;
  windy.wind = jet();
  const opt::OptimizeReport rep = opt::optimize(windy, rq);
  ASSERT_TRUE(rep.resimulated && rep.collocation_injection) << rep.status;
  const double gap = rep.resimulated->injection.r_m - rep.collocation_injection->r_m;
  // The same controls flown in still air land elsewhere: the wind is in the collocation.
  Mission still = rep.mission;
  still.wind.reset();
  const opt::Resimulation calm = opt::resimulate(still, rq.sim, rep.result);
  const double still_gap = calm.injection.r_m - rep.collocation_injection->r_m;
  std::printf("status %s; re-flight - collocation radius %+.1f m in the wind, %+.1f m flown in still air\n",
              rep.status.c_str(), gap, still_gap);
  EXPECT_EQ(rep.status, "solved");
  EXPECT_GT(std::fabs(still_gap), 10.0 * std::fabs(gap));
}

}  // namespace
