#pragma once
/// \file
/// The `ascendo size --json` document: the optimal staging of a stack for an ideal
/// Delta-V (vehicle/staging.hpp, size_stages) and the motors sized from T/W
/// (size_propulsion). Masses in kg, speeds in m/s, thrust in N, mass flow in kg/s,
/// times in s, the Lagrange multiplier in s/m; stages are named "1", "2", ... from
/// the first to burn, as in a case file.

#include <nlohmann/json.hpp>

#include "ascendo/vehicle/staging.hpp"

namespace ascendo {

/// requested_delta_v_mps, delta_v_mps (Tsiolkovsky on the sized masses), payload_kg,
/// liftoff_mass_kg, lagrange_multiplier_spm, g0_mps2, diameter_m, and per stage: name,
/// exhaust_velocity_mps, structural_ratio, propellant_kg, structure_kg, total_kg (the
/// ignition mass), payload_ratio, delta_v_mps, thrust_to_weight, thrust_n, mdot_kgps,
/// burn_time_s. `motors` has one stage per stage of `staging`; `diameter_m` is the
/// vehicle's diameter, which the sizing does not set. Throws InputError when the
/// stage counts differ.
nlohmann::json sizing_json(const StagingResult& staging, const PropulsionSizing& motors, double diameter_m);

}  // namespace ascendo
