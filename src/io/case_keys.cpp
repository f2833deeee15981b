// The key table of the case format and the JSON Schema made from it.
#include "ascendo/io/case_keys.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/sim/simulator.hpp"
#include "ascendo/sim/dispersion.hpp"
#include "ascendo/sim/mission.hpp"

namespace ascendo {
namespace {

using T = CaseKeyType;

// One row, filled by chained setters so that each key reads as one line of the table.
struct Row {
  CaseKey k;
  Row(const char* section, const char* name, CaseKeyType type, std::string description) {
    k.section = section;
    k.name = name;
    k.type = type;
    k.description = std::move(description);
  }
  Row& required() { k.required = true; return *this; }
  Row& unit(const char* u) { k.unit = u; return *this; }
  Row& def(double v) {
    k.default_number = v;
    k.default_text = k.type == CaseKeyType::kInteger ? std::to_string(static_cast<long long>(v)) : round_trip_text(v);
    return *this;
  }
  Row& def_text(const char* text) { k.default_text = text; return *this; }
  Row& range(double lo, double hi) { k.minimum = lo; k.maximum = hi; return *this; }
  Row& min(double lo, bool exclusive = false) { k.minimum = lo; k.minimum_exclusive = exclusive; return *this; }
  Row& max(double hi, bool exclusive = false) { k.maximum = hi; k.maximum_exclusive = exclusive; return *this; }
  Row& choices(std::vector<std::string> c) { k.choices = std::move(c); return *this; }
  Row& note(const char* n) { k.range_note = n; return *this; }
  Row& example(const char* toml) { k.example = toml; return *this; }
  operator CaseKey() const { return k; }  // NOLINT: rows convert into the table
};

constexpr const char* kDurationNote = "0, or at least 0.001 s (a shorter segment stops the integrator)";

// The keys shared by a core stage and a booster group: its motor and masses. The
// upper limits (docs/reliability.md) are a hundred times the largest launchers
// flown, far from where thrust, mass flow or T/W overflow; a spent stage lighter
// than 10 g stops the integrator (drag over mass).
void add_motor_rows(std::vector<CaseKey>& rows, const char* s) {
  const double max_ve = 1e5;
  const bool booster = std::string(s) == "vehicle.boosters";
  rows.push_back(Row(s, "propellant_kg", T::kNumber, "propellant mass, all burnt during burn_time_s")
                     .required().unit("kg").range(1e-2, 1e9).example(booster ? "3000.0" : "9200.0"));
  rows.push_back(Row(s, "structure_kg", T::kNumber, "dry mass (tanks, engines, interstage), dropped at separation")
                     .required().unit("kg").range(1e-2, 1e9).example(booster ? "400.0" : "850.0"));
  rows.push_back(Row(s, "exhaust_velocity_mps", T::kNumber,
                     "effective exhaust velocity; give exactly one of this, isp_s and isp_vac_s")
                     .unit("m/s").min(0.0, true).max(max_ve).example(booster ? "2400.0" : "2991.0"));
  rows.push_back(Row(s, "isp_s", T::kNumber,
                     "specific impulse, flown as isp_s x 9.80665 m/s^2 (no pressure term); give exactly one of this, isp_vac_s and exhaust_velocity_mps")
                     .unit("s").min(0.0, true).max(max_ve / kG0_mps2).example(booster ? "245.0" : "305.0"));
  rows.push_back(Row(s, "burn_time_s", T::kNumber,
                     std::string("burn duration at full thrust; thrust = ve x propellant_kg / burn_time_s, at most ") +
                         number_text(Vehicle::kMaxThrustN) + " N; give exactly one of this and thrust_vac_n" +
                         (booster ? "" : " (with a throttle schedule the burn lasts until the propellant is exhausted)"))
                     .unit("s").range(1e-3, 1e6).example(booster ? "45.0" : "150.0"));
  // Engines (vehicle/engine.hpp): vacuum Isp with a sea-level Isp or a nozzle exit
  // area, thrust T = T_vac - p_a A_e.
  rows.push_back(Row(s, "isp_vac_s", T::kNumber,
                     "vacuum specific impulse; give exactly one of this, isp_s and exhaust_velocity_mps; with isp_sl_s or "
                     "nozzle_exit_area_m2 the thrust falls with the ambient pressure, T = T_vac - p_a A_e")
                     .unit("s").min(0.0, true).max(max_ve / kG0_mps2).example(booster ? "265.0" : "311.0"));
  rows.push_back(Row(s, "isp_sl_s", T::kNumber,
                     "sea-level specific impulse (at 101325 Pa), at most isp_vac_s; sets the exit area "
                     "A_e = (isp_vac_s - isp_sl_s) g0 mdot / 101325 Pa; needs isp_vac_s, give at most one of this and nozzle_exit_area_m2")
                     .unit("s").min(0.0, true).max(max_ve / kG0_mps2).example(booster ? "240.0" : "282.0"));
  rows.push_back(Row(s, "nozzle_exit_area_m2", T::kNumber,
                     "nozzle exit area of one engine; needs isp_vac_s, give at most one of this and isp_sl_s")
                     .unit("m^2").min(0.0, true).max(1e3).example(booster ? "0.05" : "0.3"));
  rows.push_back(Row(s, "engines", T::kInteger,
                     booster ? "engines per booster (thrust_vac_n and nozzle_exit_area_m2 are per engine)"
                             : "engines of the stage (thrust_vac_n and nozzle_exit_area_m2 are per engine)")
                     .def(1).range(1, 1000).example("9"));
  rows.push_back(Row(s, "thrust_vac_n", T::kNumber,
                     "vacuum thrust of one engine at full throttle; sets the mass flow engines x thrust_vac_n / (g0 Isp_vac) "
                     "and the burn time; give exactly one of this and burn_time_s")
                     .unit("N").min(0.0, true).max(Vehicle::kMaxThrustN).example(booster ? "20000.0" : "24000.0"));
}

std::vector<CaseKey> make_rows() {
  const SimOptions sim;
  std::vector<CaseKey> r;
  // The top level: the format version and the sections.
  r.push_back(Row("", "format", T::kString, "version of the case format; optional, only this value is accepted")
                  .choices({kCaseFormat})
                  .example("\"ascendo-case/1\""));
  r.push_back(Row("", "case", T::kTable, "name and description of the case"));
  r.push_back(Row("", "earth", T::kTable, "constants of the Earth model (gravity with J2, rotation)"));
  r.push_back(Row("", "site", T::kTable, "the launch site").required());
  r.push_back(Row("", "flight", T::kTable, "the launch azimuth and epoch").required());
  r.push_back(Row("", "pitch_program", T::kTable, "vertical rise, pitch kick, then gravity turn"));
  r.push_back(Row("", "staging", T::kTable, "the timeline between the burns"));
  r.push_back(Row("", "models", T::kTable, "the atmosphere model"));
  r.push_back(Row("", "vehicle", T::kTable, "payload, aerodynamics, stages and boosters").required());
  r.push_back(Row("", "simulation", T::kTable, "integrator settings of `ascendo simulate`"));
  r.push_back(Row("", "tolerances", T::kTable, "integrator tolerances"));
  r.push_back(Row("", "output", T::kTable, "trajectory sampling"));
  r.push_back(Row("", "winds", T::kTable, "an altitude profile of the horizontal wind, in the aerodynamics of every consumer"));
  r.push_back(Row("", "target", T::kTable, "injection state `ascendo optimize` aims at when no --target is given"));
  r.push_back(Row("", "dispersions", T::kTable, "uncertain parameters flown by `ascendo disperse` (docs/dispersions.md)"));

  r.push_back(Row("case", "name", T::kString, "short name, used in messages and output folder names").def_text("\"\"")
                  .example("\"mahia_two_stage\""));
  r.push_back(Row("case", "description", T::kString, "free text, not used by the program")
                  .example("\"two-stage launcher from Mahia\""));

  const EarthModel earth = EarthModel::paper();
  r.push_back(Row("earth", "shape", T::kString,
                  "\"sphere\": a sphere of radius_m with the constants below, geocentric latitudes; "
                  "\"wgs84\": the WGS 84 ellipsoid with its own a, GM, J2, rotation and EGM2008's J3 and J4, "
                  "geodetic latitudes and heights (then none of the four keys below may be given; docs/model.md)")
                  .def_text("\"sphere\"").choices({"sphere", "wgs84"})
                  .example("\"wgs84\""));
  r.push_back(Row("earth", "radius_m", T::kNumber, "equatorial radius; the launch site lies on the sphere of this radius")
                  .unit("m").def(earth.radius_m).range(1e5, 1e8)
                  .example("6378137.0"));
  r.push_back(Row("earth", "mu_m3ps2", T::kNumber, "gravitational parameter GM")
                  .unit("m^3/s^2").def(earth.mu_m3ps2).range(1e9, 1e20)
                  .example("3.986004418e14"));
  r.push_back(Row("earth", "j2", T::kNumber, "second zonal harmonic (0: central gravity)").def(earth.j2).range(0.0, 0.01)
                  .example("1.08263e-3"));
  r.push_back(Row("earth", "omega_radps", T::kNumber, "rotation rate (0: a non-rotating Earth)")
                  .unit("rad/s").def(earth.omega_radps).range(0.0, 1e-3)
                  .example("7.292115e-5"));

  r.push_back(Row("site", "latitude_deg", T::kNumber,
                  "latitude, north positive: geocentric on the sphere, geodetic with earth.shape = \"wgs84\"")
                  .required().unit("deg").min(-89.9, true).max(89.9, true)
                  .example("-39.26"));
  r.push_back(Row("site", "longitude_deg", T::kNumber, "longitude, east positive")
                  .required().unit("deg").range(-180.0, 360.0)
                  .example("177.86"));
  r.push_back(Row("site", "height_m", T::kNumber,
                  "height of the pad above the surface: above the sphere (radius_m + height_m from the centre), "
                  "or the geodetic height above the WGS 84 ellipsoid")
                  .unit("m").def(0.0).range(-500.0, 1e4)
                  .example("10.0"));
  r.push_back(Row("site", "name", T::kString, "name of the site, not used by the program")
                  .example("\"Mahia\""));

  r.push_back(Row("flight", "azimuth_deg", T::kNumber, "launch azimuth from north, clockwise (90: due east)")
                  .required().unit("deg").min(-360.0, true).max(360.0)
                  .example("90.0"));
  r.push_back(Row("flight", "launch_epoch_utc", T::kString,
                  "UTC of lift-off, YYYY-MM-DDThh:mm:ss[.f]Z: the inertial frame becomes the CIRS of lift-off "
                  "(the Earth turned by its rotation angle then, UT1 = UTC), so the RAAN, right ascensions and "
                  "`simulate --oem` states (GCRF, docs/exports.md) are real; the flight over the Earth is unchanged")
                  .example("\"2027-03-21T09:41:27Z\""));
  r.push_back(Row("flight", "pitch_table", T::kString,
                  "CSV steering table (columns t_s, pitch_deg, yaw_deg, optional burn; e.g. the pitch_program.csv of "
                  "`ascendo optimize --csv`), relative to the case file, flown by `ascendo simulate` instead of the "
                  "gravity turn (docs/model.md)")
                  .example("\"paper_pitch_program.csv\""));
  r.push_back(Row("flight", "pitch_table_end", T::kString,
                  "after a burn's last table row: hold the last pitch and yaw, or follow the Earth-relative velocity")
                  .def_text("\"hold\"").choices({"hold", "gravity_turn"})
                  .example("\"gravity_turn\""));

  const PitchProgram pitch;
  r.push_back(Row("pitch_program", "rise_duration_s", T::kNumber, "vertical rise after lift-off")
                  .unit("s").def(pitch.rise_duration_s).range(0.0, 1e4).note(kDurationNote)
                  .example("8.0"));
  r.push_back(Row("pitch_program", "kick_angle_deg", T::kNumber,
                  "thrust angle from the vertical, towards the azimuth, held during the kick")
                  .unit("deg").def(pitch.kick_angle_deg).min(0.0).max(90.0, true)
                  .example("2.9"));
  r.push_back(Row("pitch_program", "kick_duration_s", T::kNumber, "duration of the pitch kick; then zero angle of attack")
                  .unit("s").def(pitch.kick_duration_s).range(0.0, 1e4).note(kDurationNote)
                  .example("10.0"));
  r.push_back(Row("pitch_program", "initial_speed_mps", T::kNumber,
                  "Earth-relative speed at lift-off (the paper's \"small nonzero\" start; 0 on a pad)")
                  .unit("m/s").def(pitch.initial_speed_mps).min(0.0).max(1000.0, true)
                  .example("1.0"));
  r.push_back(Row("pitch_program", "initial_flight_angle_deg", T::kNumber,
                  "flight angle from the vertical at lift-off, towards the azimuth")
                  .unit("deg").def(pitch.initial_flight_angle_deg).min(0.0).max(90.0, true)
                  .example("0.5"));

  r.push_back(Row("staging", "separation_offset_s", T::kNumber,
                  "stage k+1 ignites at stage k's burnout plus this (negative: before burnout, the rest "
                  "of the propellant falls with the stage); `ascendo optimize` needs 0")
                  .unit("s").def(0.0).range(-1e4, 1e4)
                  .note("0, or at least 0.001 s in magnitude; more than minus the shortest burn time")
                  .example("2.0"));
  r.push_back(Row("staging", "coast_before_s", T::kNumberArray,
                  "coast before each ignition, one entry per stage (entry 0, before lift-off, is 0): stage k+1 "
                  "ignites coast_before_s[k] s after stage k separates")
                  .unit("s").def_text("[]").range(0.0, 1e6).note("each entry 0, or at least 0.001 s")
                  .example("[0.0, 30.0]"));

  r.push_back(Row("winds", "altitude_m", T::kNumberArray,
                  "altitudes of the profile, strictly increasing; give exactly one of this and file")
                  .unit("m").range(-1e6, 1e6).example("[0.0, 12000.0]"));
  r.push_back(Row("winds", "east_mps", T::kNumberArray, "wind towards the east at each altitude")
                  .unit("m/s").range(-WindProfile::kMaxSpeedMps, WindProfile::kMaxSpeedMps).example("[3.0, 35.0]"));
  r.push_back(Row("winds", "north_mps", T::kNumberArray, "wind towards the north at each altitude")
                  .unit("m/s").range(-WindProfile::kMaxSpeedMps, WindProfile::kMaxSpeedMps).example("[0.0, 5.0]"));
  r.push_back(Row("winds", "file", T::kString,
                  "CSV profile with columns altitude_m, east_mps, north_mps, relative to the case file; give exactly "
                  "one of this and altitude_m")
                  .example("\"example_winds.csv\""));
  r.push_back(Row("winds", "scale", T::kNumber, "factor on the whole profile (0: still air)")
                  .def(1.0).range(0.0, 100.0).example("1.5"));
  r.push_back(Row("winds", "rotation_deg", T::kNumber,
                  "turns the wind vector clockwise seen from above (from north towards east)")
                  .unit("deg").def(0.0).range(-360.0, 360.0).example("90.0"));

  r.push_back(Row("models", "atmosphere", T::kString,
                  "atmosphere model (docs/model-atmosphere.md); give at most one of this and atmosphere_fit")
                  .def_text("\"ardc1959\"").choices({"ardc1959", "us1976", "exponential"})
                  .example("\"us1976\""));
  r.push_back(Row("models", "atmosphere_fit", T::kString,
                  "a smooth atmosphere fit written by `ascendo fit` (JSON), relative to the case file")
                  .example("\"../fits/atmosphere_us1976.json\""));
  const ExponentialAtmosphere exp_atm;
  r.push_back(Row("models", "exponential_rho0_kgpm3", T::kNumber, "sea-level density of rho0 exp(-z/H); only with atmosphere = \"exponential\"")
                  .unit("kg/m^3").def(exp_atm.rho0_kgpm3()).range(1e-6, 1e3)
                  .example("1.225"));
  r.push_back(Row("models", "exponential_scale_height_m", T::kNumber, "scale height H; only with atmosphere = \"exponential\"")
                  .unit("m").def(exp_atm.scale_height_m()).range(1e2, 1e6)
                  .example("7200.0"));
  r.push_back(Row("models", "exponential_temperature_K", T::kNumber,
                  "temperature of the isothermal exponential atmosphere (speed of sound, Mach); only with atmosphere = \"exponential\"")
                  .unit("K").def(exp_atm.temperature_K()).range(1.0, 1e4)
                  .example("288.15"));

  r.push_back(Row("vehicle", "payload_kg", T::kNumber, "payload mass, carried to the end of the last burn")
                  .required().unit("kg").range(0.0, 1e9)
                  .example("300.0"));
  r.push_back(Row("vehicle", "diameter_m", T::kNumber,
                  "body diameter; reference area pi d^2 / 4. Give exactly one of this and reference_area_m2")
                  .unit("m").min(0.0, true).max(1e3)
                  .example("1.2"));
  r.push_back(Row("vehicle", "reference_area_m2", T::kNumber, "aerodynamic reference area; give exactly one of this and diameter_m")
                  .unit("m^2").min(0.0, true).max(1e6)
                  .example("1.131"));
  r.push_back(Row("vehicle", "cl", T::kNumber, "lift coefficient per radian of angle of attack (0: no lift)")
                  .def(0.0).range(-10.0, 10.0)
                  .example("0.05"));
  r.push_back(Row("vehicle", "cd_table", T::kString,
                  "drag coefficient against Mach, a CSV table (mach,cd) relative to the case file; give exactly one of "
                  "cd_table, cd_constant and cd_fit")
                  .example("\"../aero/cd_paper.csv\""));
  r.push_back(Row("vehicle", "cd_constant", T::kNumber, "a drag coefficient independent of Mach; give exactly one of cd_table, cd_constant and cd_fit")
                  .range(0.0, 100.0)
                  .example("0.3"));
  r.push_back(Row("vehicle", "cd_fit", T::kString,
                  "a smooth Cd(Mach) fit written by `ascendo fit` (JSON), relative to the case file; give exactly one "
                  "of cd_table, cd_constant and cd_fit")
                  .example("\"../fits/cd_paper.json\""));
  r.push_back(Row("vehicle", "stages", T::kArrayOfTables, "the core stages, first to burn first; at least one").required());
  r.push_back(Row("vehicle", "boosters", T::kArrayOfTables, "groups of strap-on boosters burning beside a core stage"));
  r.push_back(Row("vehicle", "jettison", T::kArrayOfTables,
                  "masses dropped in flight (a payload fairing, ...): at a time, an altitude or a falling dynamic pressure"));

  r.push_back(Row("vehicle.stages", "name", T::kString, "name in reports").def_text("its number, \"1\", \"2\", ...").example("\"core-1\""));
  add_motor_rows(r, "vehicle.stages");
  r.push_back(Row("vehicle.stages", "throttle", T::kNumberArray,
                  "throttle schedule: fractions of full thrust and mass flow, each in (0, 1], at the times of throttle_t_s "
                  "(linear between them, the last held); the burn ends when the propellant is exhausted")
                  .example("[1.0, 1.0, 0.7, 0.7, 1.0]"));
  r.push_back(Row("vehicle.stages", "throttle_t_s", T::kNumberArray,
                  "times of the throttle points after the stage's ignition: the first 0, strictly increasing; "
                  "one per throttle entry")
                  .unit("s").example("[0.0, 30.0, 40.0, 60.0, 70.0]"));
  r.push_back(Row("vehicle.stages", "throttle_min", T::kNumber,
                  "lower bound of a throttle the optimiser chooses (a liquid stage, given by thrust_vac_n); with "
                  "throttle_max. The schedule (throttle) is then its start, and the burn lasts until the propellant is exhausted")
                  .note("0 < throttle_min <= throttle_max <= 1").example("0.6"));
  r.push_back(Row("vehicle.stages", "throttle_max", T::kNumber,
                  "upper bound of a throttle the optimiser chooses; with throttle_min")
                  .note("0 < throttle_min <= throttle_max <= 1").example("1.0"));
  r.push_back(Row("vehicle.stages", "propellant_type", T::kString,
                  "\"liquid\" or \"solid\"; a solid stage cannot restart")
                  .def_text("\"liquid\"").choices({"liquid", "solid"}).example("\"liquid\""));
  r.push_back(Row("vehicle.stages", "restart_cutoff_s", T::kNumberArray,
                  "engine restarts of a liquid stage: the engine shuts down after these seconds of burning since the "
                  "ignition (strictly increasing, within the burn), coasts restart_coast_s and re-ignites; the "
                  "propellant left is shared by the burns; no throttle schedule or boosters on the stage; "
                  "timed jettisons of the stage count burning seconds; `ascendo optimize` chooses the split and the coasts")
                  .unit("s").example("[180.0]"));
  r.push_back(Row("vehicle.stages", "restart_coast_s", T::kNumberArray,
                  "the unpowered coast after each cut-off of restart_cutoff_s, one per entry, each in [0.001, 1e6] s; "
                  "`ascendo optimize` frees it in (0, 2 x this]")
                  .unit("s").example("[1500.0]"));

  r.push_back(Row("vehicle.boosters", "name", T::kString, "name in reports").def_text("its number, \"1\", \"2\", ...").example("\"ground-lit\""));
  r.push_back(Row("vehicle.boosters", "count", T::kInteger, "identical boosters in the group").def(1).range(1, 1000).example("2"));
  add_motor_rows(r, "vehicle.boosters");
  r.push_back(Row("vehicle.boosters", "stage", T::kInteger, "the core stage they burn beside (1: the first)")
                  .def(1).min(1).note("at most the number of stages").example("1"));
  r.push_back(Row("vehicle.boosters", "ignition_delay_s", T::kNumber, "ignition after that stage's ignition (0: lit with it)")
                  .unit("s").def(0.0).range(0.0, 1e6).note(kDurationNote).example("45.0"));

  r.push_back(Row("vehicle.jettison", "name", T::kString, "name in reports").def_text("its number, \"1\", \"2\", ...").example("\"fairing\""));
  r.push_back(Row("vehicle.jettison", "mass_kg", T::kNumber, "mass dropped, part of the vehicle until then")
                  .required().unit("kg").min(0.0, true).max(1e9).example("120.0"));
  r.push_back(Row("vehicle.jettison", "time_s", T::kNumber,
                  "dropped this long after the ignition of `stage`, within its burn; give exactly one of time_s, "
                  "altitude_m, dynamic_pressure_below_pa and heat_flux_below_w_m2")
                  .unit("s").range(1e-3, 1e6).example("100.0"));
  r.push_back(Row("vehicle.jettison", "stage", T::kInteger, "with time_s: the core stage whose ignition starts the clock (1: lift-off)")
                  .def(1).min(1).note("at most the number of stages").example("1"));
  r.push_back(Row("vehicle.jettison", "altitude_m", T::kNumber,
                  "dropped when the vehicle climbs through this geodetic altitude (the optimiser places the drop "
                  "at a boundary of free time on it)")
                  .unit("m").min(0.0, true).max(1e7).example("110000.0"));
  r.push_back(Row("vehicle.jettison", "dynamic_pressure_below_pa", T::kNumber,
                  "dropped when the dynamic pressure falls through this value (the optimiser likewise)")
                  .unit("Pa").min(0.0, true).max(1e7).example("50.0"));
  r.push_back(Row("vehicle.jettison", "heat_flux_below_w_m2", T::kNumber,
                  "dropped when the free-molecular heat flux 1/2 rho |v_rel|^3 falls through this value (the "
                  "optimiser likewise)")
                  .unit("W/m^2").min(0.0, true).max(1e9).example("1135.0"));
  r.push_back(Row("vehicle.jettison", "drag_area_m2", T::kNumber,
                  "drag reference area of the dropped body; with cd, the simulator follows it to impact as a body "
                  "of its own (without both the mass just leaves)")
                  .unit("m^2").range(0.0, 1e4).example("6.0"));
  r.push_back(Row("vehicle.jettison", "cd", T::kNumber,
                  "constant drag coefficient of the dropped body (with drag_area_m2; D = q cd A)")
                  .range(0.0, 100.0).example("1.2"));

  r.push_back(Row("simulation", "integrator", T::kString, "adams: CVODE Adams; bdf: CVODE BDF; ida: IDA (DAE form)")
                  .def_text("\"adams\"").choices({"adams", "bdf", "ida"})
                  .example("\"bdf\""));
  r.push_back(Row("simulation", "max_coast_s", T::kNumber, "a spent stage still flying this long after separation is taken to be in orbit")
                  .unit("s").def(sim.max_coast_s).range(1.0, SimOptions::kMaxCoastS)
                  .example("20000.0"));
  r.push_back(Row("simulation", "max_steps", T::kInteger, "integrator steps per flight segment before the flight is stopped")
                  .def(static_cast<double>(sim.max_steps)).range(10, static_cast<double>(SimOptions::kMaxSteps))
                  .example("500000"));
  r.push_back(Row("simulation", "propagate_stages", T::kBoolean, "follow the spent stages and boosters to impact")
                  .def_text(sim.propagate_stages ? "true" : "false")
                  .example("false"));

  r.push_back(Row("tolerances", "rtol", T::kNumber, "relative tolerance of the integrator").def(sim.rtol).range(1e-14, 1e-2)
                  .example("1e-10"));
  r.push_back(Row("tolerances", "atol_position_m", T::kNumber, "absolute tolerance on each position component")
                  .unit("m").def(sim.atol_position_m).range(1e-12, 1e6)
                  .example("1e-3"));
  r.push_back(Row("tolerances", "atol_velocity_mps", T::kNumber, "absolute tolerance on each velocity component")
                  .unit("m/s").def(sim.atol_velocity_mps).range(1e-12, 1e6)
                  .example("1e-6"));
  r.push_back(Row("tolerances", "atol_mass_kg", T::kNumber, "absolute tolerance on the mass")
                  .unit("kg").def(sim.atol_mass_kg).range(1e-12, 1e6)
                  .example("1e-5"));

  r.push_back(Row("output", "step_s", T::kNumber, "spacing of the trajectory samples (0: the events only)")
                  .unit("s").def(sim.output_step_s).range(0.0, SimOptions::kMaxOutputStepS).note("0, or at least 0.001 s")
                  .example("0.5"));

  r.push_back(Row("target", "radius_km", T::kNumber, "radius of the injection point from the Earth's centre")
                  .required().unit("km").max(1e6).note("at least earth.radius_m / 1000 + 80 km")
                  .example("6649.7"));
  r.push_back(Row("target", "inertial_speed_mps", T::kNumber, "inertial speed at injection")
                  .required().unit("m/s").range(1.0, 1e5)
                  .example("8041.57"));
  r.push_back(Row("target", "inertial_flight_angle_deg", T::kNumber, "inertial flight angle at injection, from the local vertical (90: horizontal)")
                  .required().unit("deg").range(1e-6, 180.0 - 1e-6)
                  .example("90.94"));

  r.push_back(Row("dispersions", "parameters", T::kArrayOfTables,
                  "one uncertain parameter per table, each with its own distribution; the nominal flight ignores them"));
  std::vector<std::string> quantities = dispersed_quantity_names();
  r.push_back(Row("dispersions.parameters", "quantity", T::kString,
                  "what varies. Relative, a fraction of the nominal value: thrust (burn time / (1 + x), same "
                  "propellant and ve), exhaust_velocity (ve and Isp x (1 + x)), propellant_mass (propellant and burn "
                  "time x (1 + x), same thrust), structure_mass, cd_scale (every Cd x (1 + x)), density_scale (air "
                  "density x (1 + x) at all altitudes). Absolute, added to the nominal: kick_angle_deg [deg], "
                  "kick_time_s (start of the kick) [s], separation_time_s [s], ignition_time_s (a booster group's "
                  "ignition delay, or the coast before stage 2 and above) [s], azimuth_deg [deg]; with a [winds] "
                  "profile, wind_scale (relative: the profile's scale x (1 + x)) and wind_direction_deg (absolute: "
                  "added to its rotation, clockwise from above) [deg]; density_profile (relative: air density x "
                  "(1 + e(h)), e normal at the knots altitudes_km, correlated over correlation_km, linear between "
                  "them); pitch_bias_deg (absolute: added to the thrust's angle from the vertical after the kick, "
                  "towards the horizon) [deg]. cd_scale with mach_min or mach_max scales Cd in that Mach range only")
                  .required().choices(quantities).example("\"thrust\""));
  r.push_back(Row("dispersions.parameters", "stage", T::kInteger,
                  "the core stage of a per-motor quantity (thrust, exhaust_velocity, propellant_mass, structure_mass, "
                  "ignition_time_s); give exactly one of stage and booster for those, neither for the others")
                  .min(1).note("at most the number of stages").example("1"));
  r.push_back(Row("dispersions.parameters", "booster", T::kInteger,
                  "the booster group (1: the first [[vehicle.boosters]]) of a per-motor quantity, instead of a stage")
                  .min(1).note("at most the number of booster groups").example("1"));
  r.push_back(Row("dispersions.parameters", "distribution", T::kString,
                  "normal: mean 0, sigma; uniform: between lower and upper; truncated_normal: normal(0, sigma) "
                  "restricted to [lower, upper]")
                  .def_text("\"normal\"").choices({"normal", "uniform", "truncated_normal"}).example("\"truncated_normal\""));
  r.push_back(Row("dispersions.parameters", "sigma", T::kNumber,
                  "standard deviation (normal, truncated_normal), in the quantity's unit (a fraction for relative ones)")
                  .min(0.0, true).max(1e4).note("at most 0.1 for a relative quantity with the normal distribution")
                  .example("0.005"));
  r.push_back(Row("dispersions.parameters", "lower", T::kNumber,
                  "lower bound of the deviation (uniform, truncated_normal), in the quantity's unit")
                  .range(-1e4, 1e4).note("above -1 for a relative quantity; below upper").example("-0.01"));
  r.push_back(Row("dispersions.parameters", "upper", T::kNumber,
                  "upper bound of the deviation (uniform, truncated_normal), in the quantity's unit")
                  .range(-1e4, 1e4).note("above lower").example("0.01"));
  r.push_back(Row("dispersions.parameters", "mach_min", T::kNumber,
                  "cd_scale only: the lowest Mach number of the range it scales (the range holds mach_min <= M < mach_max)")
                  .def(0.0).range(0.0, 100.0).example("0.8"));
  r.push_back(Row("dispersions.parameters", "mach_max", T::kNumber,
                  "cd_scale only: the Mach number where the range it scales ends (excluded); default: no upper end")
                  .range(0.0, 100.0).note("above mach_min").example("1.2"));
  r.push_back(Row("dispersions.parameters", "altitudes_km", T::kNumberArray,
                  "density_profile only: the knot altitudes of the density error, strictly increasing; below the "
                  "first and above the last the error holds its end value")
                  .unit("km").range(-1.0, 1000.0).example("[0, 10, 20, 40, 60, 80]"));
  r.push_back(Row("dispersions.parameters", "correlation_km", T::kNumber,
                  "density_profile only: correlation length L of the knot errors, covariance sigma^2 exp(-|dh| / L); "
                  "default: infinite (one error at every altitude, as density_scale)")
                  .unit("km").min(0.0, true).max(1e9).example("15"));
  return r;
}

std::string bound_text(double v) { return number_text(v); }

nlohmann::json key_schema(const CaseKey& k);

// The schema of one section: an object with a property per row.
nlohmann::json section_schema(const std::string& section, const std::string& description) {
  nlohmann::json s = {{"type", "object"}, {"additionalProperties", false}};
  if (!description.empty()) s["description"] = description;
  nlohmann::json props = nlohmann::json::object();
  nlohmann::json required = nlohmann::json::array();
  for (const CaseKey& k : case_keys()) {
    if (k.section != section) continue;
    props[k.name] = key_schema(k);
    if (k.required) required.push_back(k.name);
  }
  s["properties"] = props;
  if (!required.empty()) s["required"] = required;
  nlohmann::json all = nlohmann::json::array();
  for (const CaseKeyGroup& g : case_key_groups()) {
    if (g.section != section) continue;
    if (g.exactly_one) {
      nlohmann::json one = nlohmann::json::array();
      for (const std::string& key : g.keys) one.push_back({{"required", {key}}});
      all.push_back({{"oneOf", one}});
    } else {
      for (std::size_t i = 0; i < g.keys.size(); ++i)
        for (std::size_t j = i + 1; j < g.keys.size(); ++j)
          all.push_back({{"not", {{"required", {g.keys[i], g.keys[j]}}}}});
    }
  }
  if (!all.empty()) s["allOf"] = all;
  return s;
}

void add_bounds(nlohmann::json& s, const CaseKey& k) {
  if (k.minimum) s[k.minimum_exclusive ? "exclusiveMinimum" : "minimum"] = *k.minimum;
  if (k.maximum) s[k.maximum_exclusive ? "exclusiveMaximum" : "maximum"] = *k.maximum;
}

nlohmann::json key_schema(const CaseKey& k) {
  std::string text = k.description;
  if (!k.unit.empty()) text += " [" + k.unit + "]";
  if (!k.range_note.empty()) text += "; range: " + k.range_note;
  const std::string sub = k.dotted();
  switch (k.type) {
    case T::kTable: return section_schema(sub, text);
    case T::kArrayOfTables: {
      nlohmann::json s = {{"type", "array"}, {"description", text}, {"items", section_schema(sub, "")}};
      if (k.required) s["minItems"] = 1;
      return s;
    }
    case T::kNumberArray: {
      nlohmann::json item = {{"type", "number"}};
      add_bounds(item, k);
      return {{"type", "array"}, {"description", text}, {"items", item}};
    }
    default: break;
  }
  nlohmann::json s = {{"description", text}};
  if (k.type == T::kNumber) s["type"] = "number";
  if (k.type == T::kInteger) s["type"] = "integer";
  if (k.type == T::kBoolean) s["type"] = "boolean";
  if (k.type == T::kString) s["type"] = "string";
  if (k.type == T::kNumber || k.type == T::kInteger) add_bounds(s, k);
  if (!k.choices.empty()) s["enum"] = k.choices;
  if (k.default_number) {
    s["default"] = *k.default_number;
  } else if (k.type == T::kBoolean && !k.default_text.empty()) {
    s["default"] = k.default_text == "true";
  } else if (k.type == T::kString && k.default_text.size() >= 2 && k.default_text.front() == '"') {
    s["default"] = k.default_text.substr(1, k.default_text.size() - 2);
  }
  if (!k.unit.empty()) s["x-unit"] = k.unit;
  if (!k.example.empty()) s["examples"] = {nlohmann::json::parse(k.example)};  // these TOML values are JSON too
  return s;
}

}  // namespace

const char* to_string(CaseKeyType type) {
  switch (type) {
    case T::kTable: return "table";
    case T::kArrayOfTables: return "array of tables";
    case T::kNumber: return "number";
    case T::kInteger: return "integer";
    case T::kBoolean: return "boolean";
    case T::kString: return "string";
    case T::kNumberArray: return "array of numbers";
  }
  return "?";
}

std::string CaseKey::range_text() const {
  if (!choices.empty()) {
    std::string out = "one of ";
    for (std::size_t i = 0; i < choices.size(); ++i) out += (i ? ", " : "") + ("\"" + choices[i] + "\"");
    return out;
  }
  if (minimum && maximum) {
    return std::string(minimum_exclusive ? "(" : "[") + bound_text(*minimum) + ", " + bound_text(*maximum) +
           (maximum_exclusive ? ")" : "]");
  }
  if (minimum) return std::string(minimum_exclusive ? "> " : ">= ") + bound_text(*minimum);
  if (maximum) return std::string(maximum_exclusive ? "< " : "<= ") + bound_text(*maximum);
  return "";
}

bool CaseKey::in_range(double v) const {
  if (minimum && !(minimum_exclusive ? v > *minimum : v >= *minimum)) return false;
  if (maximum && !(maximum_exclusive ? v < *maximum : v <= *maximum)) return false;
  return true;
}

const std::vector<CaseKey>& case_keys() {
  static const std::vector<CaseKey> rows = make_rows();
  return rows;
}

const std::vector<CaseKeyGroup>& case_key_groups() {
  static const std::vector<CaseKeyGroup> groups = {
      {"models", {"atmosphere", "atmosphere_fit"}, false},
      {"winds", {"altitude_m", "file"}, true},
      {"vehicle", {"diameter_m", "reference_area_m2"}, true},
      {"vehicle", {"cd_table", "cd_constant", "cd_fit"}, true},
      {"vehicle.stages", {"exhaust_velocity_mps", "isp_s", "isp_vac_s"}, true},
      {"vehicle.boosters", {"exhaust_velocity_mps", "isp_s", "isp_vac_s"}, true},
      {"vehicle.stages", {"burn_time_s", "thrust_vac_n"}, true},
      {"vehicle.boosters", {"burn_time_s", "thrust_vac_n"}, true},
      {"vehicle.stages", {"isp_sl_s", "nozzle_exit_area_m2"}, false},
      {"vehicle.boosters", {"isp_sl_s", "nozzle_exit_area_m2"}, false},
      {"vehicle.jettison", {"time_s", "altitude_m", "dynamic_pressure_below_pa", "heat_flux_below_w_m2"}, true},
  };
  return groups;
}

const CaseKey* find_case_key(const std::string& section, const std::string& name) {
  for (const CaseKey& k : case_keys())
    if (k.section == section && k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> case_sections() {
  std::vector<std::string> out;
  for (const CaseKey& k : case_keys()) {
    bool seen = false;
    for (const std::string& s : out) seen = seen || s == k.section;
    if (!seen) out.push_back(k.section);
  }
  return out;
}

std::string case_schema_json(int indent) {
  nlohmann::json s = section_schema("", "An ascendo case file (TOML): one ascent, its site, vehicle and models. "
                                        "Units are SI unless a key's name says otherwise. Reference: docs/case-file.md.");
  nlohmann::json doc;
  doc["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  doc["$id"] = std::string("https://ascendo.invalid/schema/") + kCaseFormat + ".json";
  doc["title"] = kCaseFormat;
  for (auto it = s.begin(); it != s.end(); ++it) doc[it.key()] = it.value();
  return doc.dump(indent) + "\n";
}

std::string case_keys_json(int indent) {
  nlohmann::json rows = nlohmann::json::array();
  for (const CaseKey& k : case_keys()) {
    std::string range = k.range_text();
    if (!k.range_note.empty()) range += (range.empty() ? "" : "; ") + k.range_note;
    rows.push_back({{"section", k.section},
                    {"key", k.name},
                    {"type", to_string(k.type)},
                    {"required", k.required},
                    {"unit", k.unit},
                    {"default", k.default_text},
                    {"range", range},
                    {"example", k.example},
                    {"description", k.description}});
  }
  return rows.dump(indent) + "\n";
}

}  // namespace ascendo
