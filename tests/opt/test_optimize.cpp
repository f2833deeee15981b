// The optimisation pipeline (opt/optimize.hpp) on what the redesign added: steering
// free from lift-off, lift in the optimiser's force model, exact smooth models
// (exponential atmosphere, constant Cd) that need no fit file, and the request's
// refusals. Each run is judged by its CVODE re-flight with the mission's own models.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimize.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

std::string source(const std::string& rel) { return std::string(ASCENDO_SOURCE_DIR) + "/" + rel; }

// The paper's problem: Table 3 (the case's [target]) with minimum steering, the
// case's integrator, 20 segments per burn, the fits of data/.
OptimizeRequest table3_request(const CaseFile& c, SteerFrom from) {
  OptimizeRequest rq;
  if (!c.target) throw InputError(c.mission.source, "target", "the case has no [target]");
  rq.injection = InjectionTarget{c.target->radius_m, c.target->inertial_speed_mps,
                                 c.target->inertial_flight_angle_deg, VelocityFrameKind::kInertial};
  rq.sim = c.sim;
  rq.program.steer_from = from;
  rq.fits_dir = source("data/fits");
  return rq;
}

void print(const char* what, const OptimizeReport& r) {
  std::printf("%s: %s, status %s, objective %.6f, payload %.3f kg, final mass %.3f kg, %d solves\n", what,
              r.result.brief_report().c_str(), r.status.c_str(), r.result.objective, r.solution.payload_kg,
              r.solution.final_mass_kg, r.solves);
  if (r.resimulated && r.collocation_injection)
    std::printf("  re-flight - collocation: %.4f m, %.4f mm/s, %.6f deg\n",
                r.resimulated->injection.r_m - r.collocation_injection->r_m,
                1e3 * (r.resimulated->injection.inertial_speed_mps - r.collocation_injection->inertial_speed_mps),
                r.resimulated->injection.inertial_flight_angle_deg -
                    r.collocation_injection->inertial_flight_angle_deg);
}

// An empty directory, removed with the object.
struct EmptyDir {
  std::filesystem::path path;
  EmptyDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "ascendo_no_fits_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path = tmpl;
  }
  ~EmptyDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

// Steering free from the pad: the same Table 3 injection, one solve (the start does
// not depend on the payload), re-flown from t = 0 without the rise and the kick onto
// the target, and a lower steering cost than the start after the prescribed kick.
// (The rise and kick, in the launch plane and within 0.55° of the vertical, are
// nearly a feasible steering of the free start, costing it about 1e-3 rad² s over
// their 15 s; the free start has the whole ascent to do better.)
TEST(Optimize, LiftoffStartOnThePaperCaseSteersLessThanTheKickStart) {
  const CaseFile c = load_default_case();
  const OptimizeReport kick = optimize(c.mission, table3_request(c, SteerFrom::kKick));
  const OptimizeReport lift = optimize(c.mission, table3_request(c, SteerFrom::kLiftoff));
  print("kick", kick);
  print("liftoff", lift);
  ASSERT_TRUE(kick.result.solved()) << kick.result.ipopt_status;
  ASSERT_TRUE(lift.result.solved()) << lift.result.ipopt_status;
  EXPECT_EQ(lift.status, "solved");
  EXPECT_EQ(lift.solves, 1);
  EXPECT_EQ(lift.start.time_s, 0.0);
  EXPECT_NEAR(lift.start.state(6), c.mission.vehicle.liftoff_mass_kg(), 1e-9);
  // The re-flown mission steers from t = 0: no rise, no kick.
  EXPECT_EQ(lift.mission.pitch.rise_duration_s, 0.0);
  EXPECT_EQ(lift.mission.pitch.kick_duration_s, 0.0);
  EXPECT_EQ(kick.mission.pitch.kick_duration_s, c.mission.pitch.kick_duration_s);
  // Re-flown within 0.5 km, 0.5 m/s, 0.02 deg of Table 3 (inertial).
  ASSERT_TRUE(lift.resimulated.has_value()) << lift.reflight_error;
  const FlightPoint& re = lift.resimulated->injection;
  EXPECT_NEAR(re.r_m, 6649.7e3, 500.0);
  EXPECT_NEAR(re.inertial_speed_mps, 8041.57, 0.5);
  EXPECT_NEAR(re.inertial_flight_angle_deg, 90.94, 0.02);
  EXPECT_TRUE(lift.resimulated->simulation.reached_orbit());
  // The same end mass (fixed burns and payload), a lower steering cost: measured with
  // the CLI 1.7556 (kick) and 1.7471 (lift-off) rad² s.
  EXPECT_NEAR(lift.solution.final_mass_kg, kick.solution.final_mass_kg, 1e-6);
  EXPECT_LT(lift.result.objective, kick.result.objective);
  EXPECT_NEAR(kick.result.objective, 1.7556, 1e-3);
  EXPECT_NEAR(lift.result.objective, 1.7471, 1e-3);
}

// The boosters case to a 250 x 800 km orbit, the final mass maximised with a last
// stage that may cut off after 30 s: the free start from the pad keeps more mass than
// the prescribed kick (measured with the CLI: 423.95 against 415.95 kg), and both
// re-flights reach the orbit carrying the mass the collocation says.
TEST(Optimize, LiftoffStartCarriesMoreFinalMassOnTheBoostersCase) {
  const CaseFile c = load_case_file(source("data/cases/boosters_andoya.toml"));
  const auto run = [&](SteerFrom from) {
    OptimizeRequest rq;
    rq.orbit.perigee_altitude_m = 250e3;
    rq.orbit.apogee_altitude_m = 800e3;
    rq.objective = AscentObjective::kMaximumFinalMass;
    rq.program.steer_from = from;
    rq.program.cutoff_min_s.assign(c.mission.vehicle.stages.size(), 0.0);
    rq.program.cutoff_min_s.back() = 30.0;
    rq.sim = c.sim;
    rq.fits_dir = source("data/fits");
    return optimize(c.mission, rq);
  };
  const OptimizeReport kick = run(SteerFrom::kKick);
  const OptimizeReport lift = run(SteerFrom::kLiftoff);
  print("boosters kick", kick);
  print("boosters liftoff", lift);
  const Stage& last = c.mission.vehicle.stages.back();
  for (const OptimizeReport* r : {&kick, &lift}) {
    ASSERT_TRUE(r->result.solved()) << r->result.ipopt_status;
    EXPECT_EQ(r->status, "solved") << (r->verification ? r->verification->failures() : r->reflight_error);
    // The last stage cuts off inside its window, and the final mass is the payload,
    // its structure and the propellant it did not burn.
    EXPECT_GT(r->solution.last_burn_s, 30.0);
    EXPECT_LT(r->solution.last_burn_s, last.burn_time_s);
    EXPECT_NEAR(r->solution.final_mass_kg,
                c.mission.vehicle.payload_kg + last.structure_kg +
                    last.mdot_kgps() * (last.burn_time_s - r->solution.last_burn_s),
                1e-6);
    ASSERT_TRUE(r->resimulated.has_value());
    EXPECT_NEAR(r->resimulated->injection.mass_kg, r->solution.final_mass_kg, 1e-6);
  }
  EXPECT_GT(lift.solution.final_mass_kg, kick.solution.final_mass_kg);
  EXPECT_NEAR(kick.solution.final_mass_kg, 415.95, 0.05);
  EXPECT_NEAR(lift.solution.final_mass_kg, 423.95, 0.05);
}

// Lift in the optimiser's force model: the paper case with CL = 0.1 optimises, and
// its re-flight (the simulator's lift, the tables) agrees with its collocation as
// closely as the paper case's does (within twice its gap; measured -19.9 m /
// -11.6 mm/s for CL = 0 and -22.0 m / -15.0 mm/s for CL = 0.1). The same steering
// re-flown without lift misses by far more: both consumers do fly the lift.
TEST(Optimize, LiftingVehicleReflightAgreesAsCloselyAsThePaperCase) {
  const CaseFile c = load_default_case();
  CaseFile lifting = c;
  lifting.mission.vehicle.aero.cl = 0.1;
  const OptimizeReport paper = optimize(c.mission, table3_request(c, SteerFrom::kKick));
  const OptimizeReport cl = optimize(lifting.mission, table3_request(lifting, SteerFrom::kKick));
  print("CL 0", paper);
  print("CL 0.1", cl);
  ASSERT_TRUE(paper.result.solved());
  ASSERT_TRUE(cl.result.solved()) << cl.result.ipopt_status;
  EXPECT_EQ(cl.status, "solved");
  ASSERT_TRUE(paper.resimulated && paper.collocation_injection);
  ASSERT_TRUE(cl.resimulated && cl.collocation_injection);
  EXPECT_EQ(cl.mission.vehicle.aero.cl, 0.1);
  const auto gap = [](const OptimizeReport& r) {
    return std::pair<double, double>{r.resimulated->injection.r_m - r.collocation_injection->r_m,
                                     r.resimulated->injection.inertial_speed_mps -
                                         r.collocation_injection->inertial_speed_mps};
  };
  const auto [dr0, dv0] = gap(paper);
  const auto [dr1, dv1] = gap(cl);
  EXPECT_LT(std::fabs(dr1), 2.0 * std::fabs(dr0));
  EXPECT_LT(std::fabs(dv1), 2.0 * std::fabs(dv0));
  EXPECT_NE(cl.result.objective, paper.result.objective);
  // The CL = 0.1 steering flown by a vehicle without lift.
  Mission no_lift = cl.mission;
  no_lift.vehicle.aero.cl = 0.0;
  const FlightPoint off = resimulate(no_lift, c.sim, cl.result).injection;
  std::printf("  CL 0.1 steering without lift: %.1f m, %.3f m/s from the collocation\n",
              off.r_m - cl.collocation_injection->r_m,
              off.inertial_speed_mps - cl.collocation_injection->inertial_speed_mps);
  EXPECT_GT(std::fabs(off.r_m - cl.collocation_injection->r_m), 10.0 * std::fabs(dr1));
}

// Exact smooth models need no fit: an exponential atmosphere with its own reference
// density and scale height (not the defaults 1.225 kg/m³, 7200 m), and a constant Cd
// (0.2, about the paper table's transonic mean), optimise with an empty fits
// directory, and the report names the models flown. A model that needs a fit is
// refused there, naming its key.
TEST(Optimize, ExactModelsNeedNoFitFile) {
  const CaseFile c = load_default_case();
  const EmptyDir empty;
  const ExponentialAtmosphere expo(1.30, 7000.0);
  const CdTable constant({0.0, 1.0}, {0.2, 0.2}, "test: vehicle.cd_constant");

  OptimizeRequest rq = table3_request(c, SteerFrom::kKick);
  rq.fits_dir = empty.path.string();
  Mission both = c.mission;
  both.atmosphere = expo;
  both.vehicle.aero.cd_model = constant;
  const OptimizeReport exact = optimize(both, rq);
  print("exponential + constant Cd", exact);
  ASSERT_TRUE(exact.result.solved()) << exact.result.ipopt_status;
  EXPECT_EQ(exact.status, "solved") << (exact.verification ? exact.verification->failures() : exact.reflight_error);
  EXPECT_EQ(exact.atmosphere_model, "exponential atmosphere (rho0 1.3 kg/m3, scale height 7000 m, T 288.15 K)");
  EXPECT_EQ(exact.cd_model, "constant Cd 0.200000 (test: vehicle.cd_constant)");
  ASSERT_TRUE(exact.resimulated.has_value());
  EXPECT_NEAR(exact.resimulated->injection.r_m, 6649.7e3, 1e3);

  // Each exact model alone, the other from the fits of data/.
  Mission expo_only = c.mission;
  expo_only.atmosphere = expo;
  Mission cd_only = c.mission;
  cd_only.vehicle.aero.cd_model = constant;
  const auto key_of = [&](const Mission& m) {
    try {
      optimize(m, rq);
    } catch (const InputError& e) {
      return std::string(e.key());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(key_of(expo_only), "vehicle.cd_table");
  EXPECT_EQ(key_of(cd_only), "models.atmosphere");
  EXPECT_EQ(key_of(c.mission), "models.atmosphere");
  rq.fits_dir = source("data/fits");
  const OptimizeReport e = optimize(expo_only, rq);
  const OptimizeReport k = optimize(cd_only, rq);
  print("exponential", e);
  print("constant Cd", k);
  EXPECT_EQ(e.status, "solved");
  EXPECT_EQ(k.status, "solved");
  EXPECT_EQ(e.atmosphere_model, exact.atmosphere_model);
  EXPECT_EQ(k.cd_model, exact.cd_model);
  EXPECT_NE(e.cd_model.find("data/fits/"), std::string::npos) << e.cd_model;
  EXPECT_NE(k.atmosphere_model.find("data/fits/"), std::string::npos) << k.atmosphere_model;
  // The models are flown, not only named: each run ends elsewhere than the paper's
  // (1.7556 rad² s with the ARDC fit and the Cd table, measured with the CLI).
  EXPECT_GT(std::fabs(e.result.objective - 1.7556), 1e-2);
  EXPECT_GT(std::fabs(k.result.objective - 1.7556), 5e-3);
}

TEST(Optimize, RequestValidationRefuses) {
  const CaseFile c = load_default_case();
  const auto refusal = [&](const OptimizeRequest& rq) {
    try {
      rq.validate(c.mission);
    } catch (const InputError& e) {
      return std::string(e.key()) + ": " + e.problem();
    }
    return std::string("(accepted)");
  };
  OptimizeRequest rq = table3_request(c, SteerFrom::kKick);
  EXPECT_EQ(refusal(rq), "(accepted)");
  OptimizeRequest none = rq;
  none.injection.reset();
  EXPECT_NE(refusal(none).find("target: no target"), std::string::npos) << refusal(none);
  OptimizeRequest both = rq;
  both.orbit.circular_altitude_m = 300e3;
  EXPECT_NE(refusal(both).find("target: give an injection state or orbit elements, not both"), std::string::npos)
      << refusal(both);
  // An inclination below the site's latitude without yaw.
  OptimizeRequest low = none;
  low.orbit.circular_altitude_m = 300e3;
  low.orbit.inclination_deg = 5.0;
  EXPECT_NE(refusal(low).find("inclination: "), std::string::npos) << refusal(low);
  EXPECT_NE(refusal(low).find("dog-leg"), std::string::npos) << refusal(low);
  low.program.allow_yaw = true;
  EXPECT_EQ(refusal(low), "(accepted)");
  // The program's own refusals come through the request.
  OptimizeRequest coast = rq;
  coast.program.coast_max_s = {5.0, 0.0, 0.0};
  EXPECT_NE(refusal(coast).find("coast_max_s[0]"), std::string::npos) << refusal(coast);
  OptimizeRequest solves = rq;
  solves.max_solves = 0;
  EXPECT_NE(refusal(solves).find("max_solves"), std::string::npos);
  // --steer-from words.
  EXPECT_EQ(steer_from_string("kick", "cli", "--steer-from"), SteerFrom::kKick);
  EXPECT_EQ(steer_from_string("liftoff", "cli", "--steer-from"), SteerFrom::kLiftoff);
  EXPECT_EQ(steer_from_string(to_string(SteerFrom::kLiftoff), "f", "k"), SteerFrom::kLiftoff);
  for (const char* bad : {"lift-off", "Kick", "", "pad"}) {
    try {
      steer_from_string(bad, "cli", "--steer-from");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "cli");
      EXPECT_EQ(e.key(), "--steer-from");
      EXPECT_NE(std::string(e.problem()).find("kick or liftoff"), std::string::npos) << e.problem();
    }
  }
}

}  // namespace
