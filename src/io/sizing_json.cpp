#include "ascendo/io/sizing_json.hpp"

#include <string>

#include "ascendo/core/error.hpp"

namespace ascendo {

nlohmann::json sizing_json(const StagingResult& r, const PropulsionSizing& p, double diameter_m) {
  if (p.stages.size() != r.stages.size())
    throw InputError("sizing_json", "motors", "one motor per stage is needed (" + std::to_string(r.stages.size()) +
                                                  "), got " + std::to_string(p.stages.size()));
  nlohmann::json j;
  j["requested_delta_v_mps"] = r.requested_delta_v_mps;
  j["delta_v_mps"] = r.delta_v_mps;
  j["payload_kg"] = r.payload_kg;
  j["liftoff_mass_kg"] = r.liftoff_mass_kg;
  j["lagrange_multiplier_spm"] = r.lagrange_multiplier_spm;
  j["g0_mps2"] = p.g0_mps2;
  j["diameter_m"] = diameter_m;
  nlohmann::json stages = nlohmann::json::array();
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    const StageSizing& s = r.stages[k];
    const StagePropulsion& q = p.stages[k];
    stages.push_back({{"name", std::to_string(k + 1)},
                      {"exhaust_velocity_mps", s.exhaust_velocity_mps},
                      {"structural_ratio", s.structural_ratio},
                      {"propellant_kg", s.propellant_kg},
                      {"structure_kg", s.structure_kg},
                      {"total_kg", s.total_kg},
                      {"payload_ratio", s.payload_ratio},
                      {"delta_v_mps", s.delta_v_mps},
                      {"thrust_to_weight", q.thrust_to_weight},
                      {"thrust_n", q.thrust_N},
                      {"mdot_kgps", q.mdot_kgps},
                      {"burn_time_s", q.burn_time_s}});
  }
  j["stages"] = std::move(stages);
  return j;
}

}  // namespace ascendo
