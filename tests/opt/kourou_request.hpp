#pragma once
// The request of docs/liquid-launcher.md for the Kourou example launcher
// (data/cases/liquid_kourou.toml and its variants): a 400 km circular orbit at
// maximum payload, the angle of attack within 5 deg and q within 45 kPa.
#include <string>

#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimize.hpp"

namespace ascendo::test {

inline opt::OptimizeRequest kourou_request(const CaseFile& c) {
  opt::OptimizeRequest rq;
  rq.orbit.circular_altitude_m = 400e3;
  rq.objective = opt::AscentObjective::kMaximumPayload;
  rq.limits.max_angle_of_attack_deg = 5.0;
  rq.limits.max_dynamic_pressure_pa = 45e3;
  rq.sim = c.sim;
  rq.fits_dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits";
  return rq;
}

}  // namespace ascendo::test
