#include "ascendo/io/vehicle_toml.hpp"

#include <cstdarg>
#include <cstdio>

#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"

namespace ascendo {
namespace {

// printf onto the end of `out` (the comment lines give rounded figures).
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void append(std::string& out, const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);  // any length: %.1f of 1e300 is 302 characters
  va_end(args);
  if (n > 0) {
    const std::size_t at = out.size();
    out.resize(at + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(&out[at], static_cast<std::size_t>(n) + 1, format, again);
    out.resize(at + static_cast<std::size_t>(n));
  }
  va_end(again);
}

}  // namespace

std::string vehicle_toml(const StagingResult& r, const PropulsionSizing& p, double diameter_m) {
  if (p.stages.size() != r.stages.size())
    throw InputError("vehicle_toml", "motors", "one motor per stage is needed (" + std::to_string(r.stages.size()) +
                                                   "), got " + std::to_string(p.stages.size()));
  std::string out;
  append(out, "# Sized by `ascendo size`: ideal Delta-V %s m/s, lift-off mass %.3f kg,\n",
         round_trip_text(r.requested_delta_v_mps).c_str(), r.liftoff_mass_kg);
  append(out, "# thrust from T/W at ignition with g0 = %s m/s^2.\n", round_trip_text(p.g0_mps2).c_str());
  out += "[vehicle]\n";
  out += "payload_kg = " + round_trip_text(r.payload_kg) + "\n";
  out += "diameter_m = " + round_trip_text(diameter_m) + "\n";
  out += "# aerodynamics are not sized here: add cd_table (or cd_constant) and cl\n";
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    const StageSizing& s = r.stages[k];
    const StagePropulsion& q = p.stages[k];
    out += "\n[[vehicle.stages]]\n";
    out += "name = \"" + std::to_string(k + 1) + "\"\n";
    out += "propellant_kg = " + round_trip_text(s.propellant_kg) + "\n";
    out += "structure_kg = " + round_trip_text(s.structure_kg) + "\n";
    out += "exhaust_velocity_mps = " + round_trip_text(s.exhaust_velocity_mps) + "\n";
    out += "burn_time_s = " + round_trip_text(q.burn_time_s) + "  # thrust = ve * propellant / burn_time\n";
    append(out, "# thrust_n = %.1f, mdot_kgps = %.3f (T/W %s at ignition mass %.2f kg), ideal dV %.1f m/s\n",
           q.thrust_N, q.mdot_kgps, round_trip_text(q.thrust_to_weight).c_str(), q.ignition_mass_kg, s.delta_v_mps);
  }
  return out;
}

}  // namespace ascendo
