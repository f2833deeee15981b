// The optimiser on the WGS 84 ellipsoid: the collocation's force model measures the
// geodetic altitude through the same aero_state as the simulator, so the paper's
// problem moved onto the ellipsoid solves and its CVODE re-flight agrees with the
// collocation as closely as on the sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <GeographicLib/Geocentric.hpp>

#include "ascendo/core/angles.hpp"
#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/environment/gravity.hpp"

#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/optimize.hpp"
#include "ascendo/sim/geodesy.hpp"
#include "ascendo/sim/simulator.hpp"
#include "ascendo/vehicle/smooth_cd.hpp"
#include "ascendo/sim/calibration.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

OptimizeRequest table3_request(const CaseFile& c) {
  OptimizeRequest rq;
  rq.injection = InjectionTarget{c.target->radius_m, c.target->inertial_speed_mps,
                                 c.target->inertial_flight_angle_deg, VelocityFrameKind::kInertial};
  rq.sim = c.sim;
  rq.program.steer_from = SteerFrom::kKick;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  return rq;
}

struct Gap {
  double r_m, v_mps, angle_deg;
};

Gap reflight_gap(const OptimizeReport& r) {
  return {r.resimulated->injection.r_m - r.collocation_injection->r_m,
          r.resimulated->injection.inertial_speed_mps - r.collocation_injection->inertial_speed_mps,
          r.resimulated->injection.inertial_flight_angle_deg - r.collocation_injection->inertial_flight_angle_deg};
}

// The collocation's coast and burn dynamics on the ellipsoid equal the simulator's
// rate, and their drag is that of the air at the geodetic height GeographicLib
// gives (not at |r| - a, which differs by up to 21 km).
TEST(OptimizeWgs84, CollocationDynamicsUseTheGeodeticAltitude) {
  Mission m = load_default_case().mission;
  m.earth = EarthModel::wgs84();
  const ExponentialAtmosphere atm{1.1, 7600.0, 250.0};
  const SmoothCd cd = SmoothCd::from_json(std::string(ASCENDO_SOURCE_DIR) + "/data/fits/cd_paper.json");
  m.atmosphere = atm;
  m.vehicle.aero.cd_model = cd;
  m.vehicle.aero.cl = 0.0;
  const double area = m.vehicle.aero.reference_area_m2;
  const opt::BurnDynamics<ExponentialAtmosphere, SmoothCd> burn{m.earth, atm, {cd, 0.0, area}, 8.3e5, 386.0, {}};
  const opt::CoastDynamics<ExponentialAtmosphere, SmoothCd> coast{m.earth, atm, {cd, 0.0, area}, {}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> h(0.0, 120e3), V(50.0, 7800.0), lat(-85.0, 85.0), lon(-180.0, 180.0),
      mass(300.0, 60000.0), c(-1.0, 1.0);
  double worst_far = 0.0;
  for (int k = 0; k < 100; ++k) {
    const GeodeticPoint gp{lat(rng), lon(rng), h(rng)};
    const Vec3<double> r = geodetic_to_ecef(m.earth, gp);
    const Vec3<double> v_rel = V(rng) * Vec3<double>(c(rng), c(rng), c(rng)).normalized();
    const Vec3<double> w_cross_r(-m.earth.omega_radps * r(1), m.earth.omega_radps * r(0), 0.0);
    Vec7<double> x;
    x << r, v_rel + w_cross_r, mass(rng);  // ECI = ECEF at t = 0
    const Vec3<double> u = Vec3<double>(c(rng), c(rng), c(rng)).normalized();
    Vec7<double> d_burn, d_coast;
    const double* none = nullptr;
    burn(0.0, x.data(), u.data(), none, d_burn.data());
    coast(0.0, x.data(), none, none, d_coast.data());
    const Vec7<double> f_burn = flight_rate(m, x, u, 8.3e5, 386.0);
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(d_burn(i), f_burn(i), 1e-12 * (std::fabs(f_burn(i)) + 1.0));
    // Drag by hand at GeographicLib's height.
    const double hg = ecef_to_geodetic(m.earth, r).height_m;
    const auto air = atm.at(hg);
    const double drag = 0.5 * air.density_kgpm3 * v_rel.squaredNorm() * cd(v_rel.norm() / air.speed_of_sound_mps) *
                        area / x(6);
    const Vec3<double> a_aero = d_coast.segment<3>(3) - gravity_cartesian(m.earth, r);
    EXPECT_NEAR(a_aero.norm(), drag, 1e-9 * drag + 1e-12);
    EXPECT_NEAR(a_aero.normalized().dot(v_rel.normalized()), -1.0, 1e-9);
    worst_far = std::max(worst_far, std::fabs(r.norm() - m.earth.radius_m - hg));
  }
  EXPECT_GT(worst_far, 5e3);  // the sampled states are where the two altitudes differ
}

TEST(OptimizeWgs84, PaperProblemOnTheEllipsoidSolvesAndReflies) {
  const CaseFile c = load_default_case();
  ASSERT_TRUE(c.target.has_value());
  Mission wgs = c.mission;
  wgs.earth = EarthModel::wgs84();
  // The paper's 0.546° kick is calibrated on the sphere; on the ellipsoid the rise
  // follows the geodetic normal, 0.079° from the radius at 12° N, which with so small
  // a kick changes the gravity turn (the sphere's kick injects 175 km lower). The
  // kick is calibrated again onto the target radius, as `ascendo calibrate` does.
  const KickCalibration kick = calibrate_kick(wgs, c.sim, CalibrationTarget::radius(c.target->radius_m));
  ASSERT_TRUE(kick.converged) << kick.failure;
  wgs.pitch.kick_angle_deg = kick.kick_angle_deg;
  EXPECT_NEAR(kick.kick_angle_deg, 0.4588, 1e-3);  // `ascendo calibrate --radius-km 6649.7` on the wgs84 case
  const OptimizeReport s = optimize(c.mission, table3_request(c));
  const OptimizeReport w = optimize(wgs, table3_request(c));
  ASSERT_TRUE(w.result.solved()) << w.result.ipopt_status;
  EXPECT_EQ(w.status, "solved") << (w.verification ? w.verification->failures() : w.reflight_error);
  ASSERT_TRUE(s.resimulated && s.collocation_injection && w.resimulated && w.collocation_injection);
  const Gap gs = reflight_gap(s), gw = reflight_gap(w);
  std::printf("re-flight - collocation: sphere %.4f m %.4f mm/s %.6f deg; wgs84 %.4f m %.4f mm/s %.6f deg; "
              "objective %.6f / %.6f\n",
              gs.r_m, 1e3 * gs.v_mps, gs.angle_deg, gw.r_m, 1e3 * gw.v_mps, gw.angle_deg, s.result.objective,
              w.result.objective);
  // The gap is the 20-segment mesh's discretisation error, of the sphere's order
  // (measured: sphere -19.9 m, -11.5 mm/s, 0.0004 deg; wgs84 -46.2 m, -38.5 mm/s,
  // 0.0011 deg, its optimum steering harder: 13.4 deg angle of attack, 220 kPa deg
  // q-alpha against 11.7 and 24); a model disagreement between the consumers would
  // show as kilometres (the test above checks the consumers' rates directly).
  EXPECT_LT(std::fabs(gw.r_m), 100.0);
  EXPECT_LT(std::fabs(gw.v_mps), 0.1);
  EXPECT_LT(std::fabs(gw.angle_deg), 5e-3);
  // The shape is flown: a different optimum (La Guajira lies at 12.06° N, 0.94 km under
  // the paper's sphere, the vertical is the ellipsoid's normal, gravity has J3 and J4).
  EXPECT_GT(std::fabs(w.result.objective - s.result.objective), 1e-3);
}

}  // namespace

namespace {

// The no-yaw plane of a lift-off start on the ellipsoid: on the pad the relative
// velocity is zero and the plane is that of r and v_ref ĥ_A, ĥ_A the horizontal at
// the launch azimuth. Its north is the geodetic north of GeographicLib at the pad
// (GeographicLib::Geocentric::Reverse of the ECI position: the longitude does not
// matter, the axes turn with it), not the geocentric north.
TEST(OptimizeWgs84, NoYawPlaneFromLiftoffUsesTheGeodeticAxes) {
  const CaseFile c = load_case_file(std::string(ASCENDO_SOURCE_DIR) + "/data/cases/liquid_kourou.toml");
  Mission m = c.mission;
  m.azimuth_deg = 30.0;  // not due east: the north axis enters the plane
  OptimizeRequest rq;
  rq.orbit.circular_altitude_m = 400e3;
  rq.sim = c.sim;
  rq.program.steer_from = SteerFrom::kLiftoff;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  const OptimizeSetup s = prepare(m, rq);
  const Vec7<double> x0 = s.start.start.state;
  const Vec3<double> r = x0.head<3>();
  double lat, lon, h;
  std::vector<double> M(9);
  GeographicLib::Geocentric::WGS84().Reverse(r(0), r(1), r(2), lat, lon, h, M);
  const Vec3<double> east(M[0], M[3], M[6]), north(M[1], M[4], M[7]);
  const double az = deg_to_rad(m.azimuth_deg);
  const Vec3<double> hA = std::sin(az) * east + std::cos(az) * north;
  const Vec3<double> u = (north + 0.2 * east).normalized();  // a thrust with a part across the plane
  const Vec3<double> n = r.cross(hA);
  const double expected = u.dot(n) / n.norm();
  // The geocentric axes give another plane: their north is 0.035 deg off at 5.2 deg
  // latitude, tilted about east towards the vertical, which moves the normal r × ĥ_A
  // only to second order (7.5e-8 in u · n̂ here), far above the rounding of both.
  const Vec3<double> gc_east = Vec3<double>(0.0, 0.0, 1.0).cross(r).normalized(), gc_north = r.normalized().cross(gc_east);
  const Vec3<double> n_gc = r.cross(Vec3<double>(std::sin(az) * gc_east + std::cos(az) * gc_north));
  ASSERT_GT(std::fabs(u.dot(n_gc) / n_gc.norm() - expected), 5e-8);
  std::visit(
      [&](const auto& atm) {
        using Atm = std::decay_t<decltype(atm)>;
        AscentProgram<Atm, SmoothCd> p(m, atm, s.models.cd, rq.program, s.start.start, s.start.guess);
        const PhaseLayout& L = p.problem().phase(p.burns().front());
        std::vector<double> z = p.problem().guess();
        for (int i = 0; i < 7; ++i) z[static_cast<std::size_t>(L.state(0)[i])] = x0(i);
        for (int i = 0; i < 3; ++i) z[static_cast<std::size_t>(L.control(0)[i])] = u(i);
        const ConstraintSet* no_yaw = nullptr;
        for (const auto& cs : p.problem().constraints())
          if (cs->name() == "no yaw steering (burn 1)") no_yaw = cs.get();
        ASSERT_NE(no_yaw, nullptr);
        std::vector<double> g(static_cast<std::size_t>(no_yaw->size()));
        ASSERT_TRUE(no_yaw->evaluate(z.data(), g.data()));
        EXPECT_NEAR(g[0], expected, 1e-11);
      },
      s.models.atmosphere);
}

}  // namespace
