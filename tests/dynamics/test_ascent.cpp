// The force model both consumers fly (include/ascendo/dynamics/ascent.hpp): the local
// axes against the ECEF east/north/up basis of core/frames.hpp, the air-relative state
// against a hand evaluation with the atmosphere model called directly, the pad at rest
// (zero air speed) without a singularity in the derivatives, and the Jacobian of the
// full right-hand side (gravity, thrust, drag, lift) against central differences.
#include "ascendo/dynamics/ascent.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "ascendo/core/frames.hpp"
#include "ascendo/environment/ardc1959.hpp"
#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/environment/gravity.hpp"

namespace {

using ascendo::EarthModel;
using ascendo::Vec3;
using ascendo::Vec7;
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 7, 1>>;

// Cd linear in Mach and a constant CL: enough to see both force directions and the
// Mach dependence in the Jacobian.
struct LinearAero {
  double reference_area_m2 = 3.1;
  double cl = 0.12;
  template <class T>
  T cd(const T& mach) const {
    return 0.25 + 0.08 * mach;
  }
};

Vec7<double> state(const Vec3<double>& r, const Vec3<double>& v, double m) {
  Vec7<double> x;
  x << r, v, m;
  return x;
}

TEST(AscentForces, LocalAxesAreTheEastNorthUpBasis) {
  for (double lat : {-1.2, -0.3, 0.0, 0.5, 1.4}) {
    for (double lon : {-2.9, -0.7, 0.0, 1.1, 3.0}) {
      const auto b = ascendo::enu_basis(lat, lon);
      const Vec3<double> r = 6.4e6 * b.up;
      Vec3<double> up, east, north;
      ascendo::local_axes_eci(r, up, east, north);
      EXPECT_LT((up - b.up).norm(), 1e-15) << lat << " " << lon;
      EXPECT_LT((east - b.east).norm(), 1e-15) << lat << " " << lon;
      EXPECT_LT((north - b.north).norm(), 1e-15) << lat << " " << lon;
    }
  }
  // On the spin axis east is not defined; the axes stay an orthonormal right-handed set.
  Vec3<double> up, east, north;
  ascendo::local_axes_eci(Vec3<double>(0.0, 0.0, -6.4e6), up, east, north);
  EXPECT_LT((up - Vec3<double>(0.0, 0.0, -1.0)).norm(), 1e-15);
  EXPECT_NEAR(east.norm(), 1.0, 1e-15);
  EXPECT_NEAR(east.dot(up), 0.0, 1e-15);
  EXPECT_LT((up.cross(east) - north).norm(), 1e-15);
}

TEST(AscentForces, AirStateByHand) {
  const EarthModel earth = EarthModel::paper();
  const ascendo::Ardc1959 ardc;
  const ascendo::AtmosphereModel model = ardc;
  const Vec3<double> r(4.1e6, 3.2e6, 3.7e6);
  const Vec3<double> v(-900.0, 1500.0, 700.0);
  const Vec7<double> x = state(r, v, 5e4);
  // Air co-rotates with the Earth: v_rel = v - omega z x r.
  const Vec3<double> vr = v - earth.omega_radps * Vec3<double>(-r(1), r(0), 0.0);
  const double h = r.norm() - earth.radius_m;
  const auto air = ardc.at(h);
  for (const auto& s : {ascendo::aero_state(earth, ardc, x), ascendo::aero_state(earth, model, x)}) {
    EXPECT_NEAR(s.altitude_m, h, 1e-8);
    EXPECT_LT((s.v_rel_eci - vr).norm(), 1e-10);
    EXPECT_NEAR(s.speed_mps, vr.norm(), 1e-10);
    EXPECT_NEAR(s.density_kgpm3, air.density_kgpm3, 1e-15 * air.density_kgpm3);
    EXPECT_NEAR(s.mach, vr.norm() / air.speed_of_sound_mps, 1e-12);
    EXPECT_NEAR(s.dynamic_pressure_pa, 0.5 * air.density_kgpm3 * vr.squaredNorm(),
                1e-12 * s.dynamic_pressure_pa);
  }
}

// On the pad the vehicle turns with the Earth: zero air speed, zero dynamic pressure,
// no aerodynamic force, and the derivatives stay finite (|v_rel| is not differentiated
// at zero).
TEST(AscentForces, PadAtRestHasNoAirForceAndFiniteDerivatives) {
  const EarthModel earth = EarthModel::paper();
  const ascendo::ExponentialAtmosphere atm;
  const LinearAero aero;
  const auto b = ascendo::enu_basis(0.4, -1.0);
  const Vec3<double> r = earth.radius_m * b.up;
  const Vec3<double> v = earth.omega_radps * Vec3<double>(-r(1), r(0), 0.0);
  const Vec7<double> x = state(r, v, 2e5);
  Vec7<AD> xa;
  for (int i = 0; i < 7; ++i) xa(i) = AD(x(i), 7, i);
  const auto s = ascendo::aero_state(earth, atm, xa);
  EXPECT_EQ(s.speed_mps.value(), 0.0);
  EXPECT_EQ(s.dynamic_pressure_pa.value(), 0.0);
  EXPECT_TRUE(s.speed_mps.derivatives().allFinite());
  EXPECT_TRUE(s.dynamic_pressure_pa.derivatives().allFinite());

  const double thrust = 3.1e6, mdot = 1100.0;
  const Vec7<AD> d = ascendo::ascent_derivative(earth, atm, aero, xa, Vec3<AD>(b.up.cast<AD>()),
                                                AD(thrust), AD(mdot));
  const Vec3<double> g = ascendo::gravity_cartesian(earth, r);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(d(i).value(), v(i), 1e-12);
    EXPECT_NEAR(d(3 + i).value(), g(i) + thrust / x(6) * b.up(i), 1e-12);
  }
  EXPECT_EQ(d(6).value(), -mdot);
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(d(i).derivatives().allFinite()) << i;
}

// The Jacobian the optimiser takes by automatic differentiation equals central
// differences of the double evaluation, in the lower atmosphere where drag, lift,
// the Mach dependence of Cd and the density gradient all contribute.
TEST(AscentForces, JacobianMatchesCentralDifferences) {
  const EarthModel earth = EarthModel::paper();
  const ascendo::ExponentialAtmosphere atm;
  const LinearAero aero;
  const auto b = ascendo::enu_basis(0.3, 0.8);
  const Vec3<double> r = (earth.radius_m + 11e3) * b.up;
  const Vec3<double> v = 600.0 * b.up + 450.0 * b.east - 120.0 * b.north +
                         earth.omega_radps * Vec3<double>(-r(1), r(0), 0.0);
  const Vec7<double> x = state(r, v, 9e4);
  const Vec3<double> dir = (0.9 * b.up + 0.43 * b.east).normalized();
  const double thrust = 1.4e6, mdot = 520.0;

  const auto f = [&](const Vec7<double>& y) {
    return ascendo::ascent_derivative(earth, atm, aero, y, dir, thrust, mdot);
  };
  Vec7<AD> xa;
  for (int i = 0; i < 7; ++i) xa(i) = AD(x(i), 7, i);
  const Vec7<AD> da = ascendo::ascent_derivative(earth, atm, aero, xa, Vec3<AD>(dir.cast<AD>()),
                                                 AD(thrust), AD(mdot));
  // The aerodynamic force is a visible part of the rate at this state.
  const Vec3<double> g = ascendo::gravity_cartesian(earth, r);
  const Vec3<double> aero_accel =
      Vec3<double>(f(x).segment<3>(3)) - g - thrust / x(6) * dir;
  ASSERT_GT(aero_accel.norm(), 1.0);

  const double steps[7] = {1.0, 1.0, 1.0, 1e-3, 1e-3, 1e-3, 1.0};
  for (int j = 0; j < 7; ++j) {
    Vec7<double> xp = x, xm = x;
    xp(j) += steps[j];
    xm(j) -= steps[j];
    const Vec7<double> fd = (f(xp) - f(xm)) / (2.0 * steps[j]);
    for (int i = 0; i < 7; ++i) {
      const double ad = da(i).derivatives()(j);
      EXPECT_NEAR(ad, fd(i), 1e-6 * (1.0 + std::fabs(fd(i)))) << "d f" << i << " / d x" << j;
    }
  }
}

}  // namespace
