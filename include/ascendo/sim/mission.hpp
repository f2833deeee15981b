#pragma once
/// \file
/// Everything that defines one ascent: Earth, site, azimuth, vehicle, atmosphere,
/// the pitch-over program and the staging timeline. A case file (io/case_file.hpp)
/// produces one; the simulator and the optimiser consume it.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/environment/atmosphere.hpp"
#include "ascendo/environment/wind.hpp"
#include "ascendo/sim/steering_table.hpp"
#include "ascendo/vehicle/vehicle.hpp"

namespace ascendo {

/// Launch site. On a spherical Earth (EarthModel::flattening = 0) the latitude is
/// geocentric and the pad lies at r = Re + height_m; on the ellipsoid the latitude
/// and height are geodetic (the pad's ECEF position by GeographicLib::Geocentric,
/// sim/geodesy.hpp). Latitude and longitude are required (NaN until set).
struct LaunchSite {
  double latitude_deg = EarthModel::kUnset;
  double longitude_deg = EarthModel::kUnset;  ///< east positive
  double height_m = 0.0;                      ///< above the surface
};

/// How the turn starts. The vehicle rises vertically for `rise_duration_s`, then
/// holds its thrust at `kick_angle_deg` from the local vertical, towards the launch
/// azimuth, for `kick_duration_s`; from then on the thrust follows the
/// Earth-relative velocity (zero angle of attack: the paper's gravity turn).
///
/// The paper instead starts its spherical equations with "small nonzero" values of
/// V and ϑ; `initial_speed_mps` and `initial_flight_angle_deg` (Earth-relative,
/// towards the azimuth) reproduce that start when the rise and kick are set to 0.
/// The outcome is exponentially sensitive to them (docs/reproduction.md).
struct PitchProgram {
  double rise_duration_s = 5.0;
  double kick_angle_deg = 1.0;
  double kick_duration_s = 10.0;
  double initial_speed_mps = 0.0;
  double initial_flight_angle_deg = 0.0;
  /// Added to the thrust's angle from the local vertical after the kick, in the
  /// vertical plane of the relative velocity (positive: towards the horizon): a
  /// steering error of the gravity turn, drawn by dispersions (0: none).
  double gravity_turn_bias_deg = 0.0;
};

/// Staging timeline. Stage k+1 ignites when stage k separates, at stage k's
/// burnout plus `separation_offset_s` (negative: before burnout, the unburnt
/// propellant falls with the spent stage; positive: a coast with the spent stage
/// still attached).
struct StagingPlan {
  double separation_offset_s = 0.0;
  /// Optional coast before each ignition (one entry per stage, entry 0 must be 0):
  /// stage k+1 ignites `coast_before_s[k]` seconds after stage k separates. Empty:
  /// no coasts (the timeline above alone).
  std::vector<double> coast_before_s;
  double coast_before(std::size_t stage_index) const {
    return stage_index < coast_before_s.size() ? coast_before_s[stage_index] : 0.0;
  }
};

/// One ascent. The Earth, the site, the azimuth, the atmosphere and the vehicle have no defaults:
/// a field left unset (NaN, no stages) is refused by the simulator and the
/// optimiser with an InputError naming it. The paper's mission is the embedded case,
/// load_default_case() (io/case_file.hpp), read from data/cases/paper_guajira.toml.
struct Mission {
  std::string name;
  std::string source;  ///< the case file it came from, for messages
  EarthModel earth;    ///< required, e.g. EarthModel::paper()
  LaunchSite site;     ///< required
  double azimuth_deg = EarthModel::kUnset;  ///< required: launch azimuth, from north towards east
  Vehicle vehicle;
  /// Required, e.g. Ardc1959{} (the paper's) or UsStandard1976{}; read it through
  /// atmosphere_model(), which refuses an unset one.
  std::optional<AtmosphereModel> atmosphere;
  PitchProgram pitch;
  StagingPlan staging;
  /// Factor on the atmosphere's density at every altitude (1: the model as it is);
  /// dispersions vary it (sim/dispersion.hpp). The simulator flies flown_atmosphere().
  double density_scale = 1.0;
  /// An altitude-varying density error on top of density_scale (empty: none);
  /// dispersions draw it (sim/dispersion.hpp).
  DensityErrorProfile density_profile;
  /// Optional: the wind of [winds], in the relative velocity of the one force model
  /// (dynamics/ascent.hpp); none: still air over the rotating Earth.
  std::optional<WindProfile> wind;
  /// Optional: a steering table (flight.pitch_table) that `simulate` flies instead
  /// of the gravity turn (sim/steering_table.hpp). The optimiser chooses its own
  /// steering and ignores it.
  std::optional<SteeringTable> steering_table;
  /// Flies `table` instead of the gravity turn; a table that states the payload it
  /// was made for (SteeringTable::payload_kg) sets the vehicle's payload to it.
  /// A table with a throttle column (SteeringTable::throttle) replaces the schedule of
  /// each stage it names by its rows' throttle, from the table's first row of that
  /// stage (the schedule before it), its burn then lasting until the propellant is
  /// exhausted (Stage::fly_throttle); its rows' burn numbers are those of the vehicle
  /// so flown. Throws InputError (the table's file) when a named stage has no rows.
  void set_steering_table(SteeringTable table) {
    if (table.payload_kg) vehicle.payload_kg = *table.payload_kg;
    for (int sn : table.throttled_stages) {
      if (sn < 1 || sn > static_cast<int>(vehicle.stages.size()))
        throw InputError(table.source, "throttled_stage", "names stage " + std::to_string(sn) + ", which the vehicle does not have");
      Stage& st = vehicle.stages[static_cast<std::size_t>(sn - 1)];
      // The burn phases of the stage once it flies a dense schedule (no corner cuts).
      Vehicle v = vehicle;
      v.stages[static_cast<std::size_t>(sn - 1)].throttle = ThrottleSchedule::dense(st.throttle.points(), table.source, "throttle");
      const std::vector<BurnPhase> phases = v.burn_phases();
      // The stage's rows, burn by burn, interpolated as the angles are, within the
      // stage's bounds the table states.
      const std::pair<double, double> range = table.throttle_range(sn);
      std::vector<std::pair<double, double>> rows;
      double ignition_s = 0.0;
      for (std::size_t lo = 0; lo < table.t_s.size();) {
        std::size_t hi = lo + 1;
        while (hi < table.t_s.size() && table.burn[hi] == table.burn[lo]) ++hi;
        const std::size_t b = static_cast<std::size_t>(table.burn[lo] - 1);
        if (b < phases.size() && phases[b].stage == sn) {
          if (rows.empty() && sn > 1) ignition_s = table.t_s[lo];  // the stage's first row: its ignition
          for (const auto& q : table.throttle_samples(lo, hi, 8, range.first, range.second)) rows.emplace_back(q.first - ignition_s, q.second);
        }
        lo = hi;
      }
      if (rows.empty())
        throw InputError(table.source, "throttled_stage", "stage " + std::to_string(sn) + " has no rows in the table");
      st.fly_throttle(st.throttle.followed_by(rows.front().first, rows, table.source, "throttle"));
    }
    steering_table = std::move(table);
  }
  /// The wind for the force model: null without one, and for a calm profile (scale 0
  /// or every component 0), which is still air exactly.
  const WindProfile* wind_model() const { return wind && !wind->calm() ? &*wind : nullptr; }
  /// The same as a value (the optimiser's dynamics hold a copy).
  std::optional<WindProfile> wind_copy() const {
    return wind_model() ? wind : std::nullopt;
  }

  /// Throws InputError (file `source`) naming the first required field that is
  /// unset: the Earth (every earth.* field, also range-checked), site.latitude_deg,
  /// site.longitude_deg, flight.azimuth_deg. The simulator and the optimiser call it
  /// before their own range checks.
  void validate_required() const {
    earth.validate(source);
    const struct {
      const char* key;
      double value;
    } required[] = {{"site.latitude_deg", site.latitude_deg},
                    {"site.longitude_deg", site.longitude_deg},
                    {"flight.azimuth_deg", azimuth_deg}};
    for (const auto& r : required)
      if (std::isnan(r.value)) throw InputError(source, r.key, "is not set: a mission has no default for it");
    atmosphere_model();
  }

  /// The atmosphere; InputError (file `source`, key models.atmosphere) when unset.
  const AtmosphereModel& atmosphere_model() const {
    if (!atmosphere) throw InputError(source, "models.atmosphere", "is not set: a mission has no default for it");
    return *atmosphere;
  }

  /// The atmosphere with density_scale applied (InputError like atmosphere_model()).
  ScaledAtmosphere flown_atmosphere() const {
    return {atmosphere_model(), density_scale, density_profile.empty() ? nullptr : &density_profile};
  }
};

}  // namespace ascendo
