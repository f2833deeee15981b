// The [vehicle] table written by include/ascendo/io/vehicle_toml.hpp, read back by
// the case-file reader over the paper's case: the vehicle flown is exactly the one
// sized (same doubles), and its thrust, which the reader derives from
// ve * propellant / burn time, is the thrust the motors were sized for.
#include "ascendo/io/vehicle_toml.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/io/case_file.hpp"

namespace {

using namespace ascendo;
namespace fs = std::filesystem;

struct Sized {
  StagingResult masses;
  PropulsionSizing motors;
};

// Two unequal stages: the masses have no short decimal form.
Sized two_stages() {
  StagingRequest req;
  req.delta_v_mps = 9700.0;
  req.payload_kg = 200.0;
  req.stages = {{2200.0, 0.1}, {2600.0, 0.12}};
  Sized s;
  s.masses = size_stages(req);
  s.motors = size_propulsion(s.masses.vehicle(), {1.4, 1.0}, 9.8);
  return s;
}

TEST(VehicleToml, ReadsBackAsTheSizedVehicleExactly) {
  const Sized s = two_stages();
  const std::string text = vehicle_toml(s.masses, s.motors, 1.75);
  const fs::path file = fs::temp_directory_path() / ("ascendo_vehicle_toml_" + std::to_string(::getpid()) + ".toml");
  {
    std::ofstream out(file);
    out << text;
  }
  CaseFile c;
  try {
    c = load_case_with_vehicle("", file.string());
  } catch (const InputError& e) {
    fs::remove(file);
    FAIL() << e.what() << "\n" << text;
  }
  fs::remove(file);
  const Vehicle& v = c.mission.vehicle;
  EXPECT_EQ(v.payload_kg, 200.0);
  // The reference area is the circle of the diameter written.
  EXPECT_NEAR(v.aero.reference_area_m2, 0.25 * 3.14159265358979323846 * 1.75 * 1.75, 1e-15);
  ASSERT_EQ(v.stages.size(), 2u);  // the case's three stages are replaced
  for (std::size_t k = 0; k < 2; ++k) {
    const ascendo::StageSizing& m = s.masses.stages[k];
    const ascendo::StagePropulsion& q = s.motors.stages[k];
    EXPECT_EQ(v.stages[k].name, std::to_string(k + 1));
    EXPECT_EQ(v.stages[k].propellant_kg, m.propellant_kg);
    EXPECT_EQ(v.stages[k].structure_kg, m.structure_kg);
    EXPECT_EQ(v.stages[k].exhaust_velocity_mps, m.exhaust_velocity_mps);
    EXPECT_EQ(v.stages[k].burn_time_s, q.burn_time_s);
    EXPECT_NEAR(v.stages[k].thrust_N(), q.thrust_N, 1e-12 * q.thrust_N);
  }
  EXPECT_NEAR(v.liftoff_mass_kg(), s.masses.liftoff_mass_kg, 1e-9 * s.masses.liftoff_mass_kg);
  // The aerodynamics are not sized: they stay the case's.
  EXPECT_EQ(c.mission.vehicle.aero.cl, load_default_case().mission.vehicle.aero.cl);
}

TEST(VehicleToml, WritesWholeNumbersAsFloats) {
  // A payload of 200 kg must read as a TOML float, "200.0", not the integer 200.
  const Sized s = two_stages();
  const std::string text = vehicle_toml(s.masses, s.motors, 2.0);
  EXPECT_NE(text.find("\npayload_kg = 200.0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ndiameter_m = 2.0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nexhaust_velocity_mps = 2200.0\n"), std::string::npos) << text;
}

TEST(VehicleToml, RefusesMotorsForAnotherStack) {
  Sized s = two_stages();
  s.motors.stages.pop_back();
  EXPECT_THROW(vehicle_toml(s.masses, s.motors, 2.0), InputError);
}

}  // namespace
