#pragma once
/// \file
/// A sized vehicle as the [vehicle] table of a case file (`ascendo size --toml`),
/// which `ascendo simulate --vehicle FILE` (load_case_with_vehicle) reads back over
/// a case: payload_kg, diameter_m and one [[vehicle.stages]] per stage with
/// propellant_kg, structure_kg, exhaust_velocity_mps and burn_time_s. Every number
/// is written as the shortest decimal that reads back to the same double
/// (round_trip_text), so the file flies exactly the masses that were sized. The
/// thrust and mass flow follow from these (thrust = ve * propellant / burn time) and
/// appear only in comments, as do the ideal Delta-V and T/W; the aerodynamics are
/// not sized and come from the case.

#include <string>

#include "ascendo/vehicle/staging.hpp"

namespace ascendo {

/// The TOML text, comments included. `motors` has one stage per stage of `staging`
/// (InputError otherwise).
std::string vehicle_toml(const StagingResult& staging, const PropulsionSizing& motors, double diameter_m);

}  // namespace ascendo
