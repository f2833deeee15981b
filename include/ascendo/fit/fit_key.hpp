#pragma once
/// \file
/// What a fit was fitted to, so that a fit is found by the content of the table or
/// model it replaces, never by a file name alone.
///
/// Every fit file (data/fits/*.json) records under "source" the path or name it was
/// made from and "content_hash", the FNV-1a 64 hash (core/fnv1a.hpp) of a canonical
/// text of the content:
///  - a Cd table: "cd_table/1\n" and one line "%.17g,%.17g\n" of Mach and Cd per
///    node, in order (round-trip exact, so only the numbers count: not comments,
///    spacing or the file's name);
///  - an atmosphere model: "atmosphere/1\n" and one line "%.0f,%.9g,%.9g,%.9g,%.9g\n"
///    of altitude, density, pressure, temperature and speed of sound every 2 km from
///    0 to 1000 km (nine digits, well above the last-bit differences of the libm
///    functions the models call).
/// A loader compares the hash of the case's own table or model with the file's and
/// refuses a mismatch (opt::load_optimiser_models).

#include <cstdio>
#include <string>

#include "ascendo/core/fnv1a.hpp"
#include "ascendo/environment/atmosphere.hpp"
#include "ascendo/vehicle/aero.hpp"

namespace ascendo {

/// The content hash of a Cd table's nodes.
inline std::string cd_table_content_hash(const CdTable& table) {
  std::uint64_t h = fnv1a64("cd_table/1\n");
  char buf[80];
  for (std::size_t k = 0; k < table.mach().size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.17g,%.17g\n", table.mach()[k], table.cd()[k]);
    h = fnv1a64(buf, h);
  }
  return fnv1a64_text(h);
}

/// The content hash of an atmosphere given as a function of geometric altitude
/// (m) returning an AtmosphereState<double>.
template <class Sampler>
std::string atmosphere_content_hash(const Sampler& sample) {
  std::uint64_t h = fnv1a64("atmosphere/1\n");
  char buf[160];
  for (int km = 0; km <= 1000; km += 2) {
    const double z = km * 1e3;
    const AtmosphereState<double> s = sample(z);
    std::snprintf(buf, sizeof buf, "%.0f,%.9g,%.9g,%.9g,%.9g\n", z, s.density_kgpm3, s.pressure_Pa,
                  s.temperature_K, s.speed_of_sound_mps);
    h = fnv1a64(buf, h);
  }
  return fnv1a64_text(h);
}

inline std::string atmosphere_content_hash(const AtmosphereModel& model) {
  return atmosphere_content_hash([&model](double z) { return evaluate(model, z); });
}

/// The "kind" and "source" of a fit file: what it was fitted to.
struct FitSource {
  std::string kind;          ///< "cd_mach" or "atmosphere"
  std::string source;        ///< the table's path or the model's name
  std::string content_hash;  ///< empty for a file written before fits recorded it
};

/// Reads the header of the fit file `path` (defined in ascendo::fit_models).
/// Throws InputError naming the file for an unreadable or malformed file.
FitSource read_fit_source(const std::string& path);
/// The same from the file's text; `name` stands for the file in messages.
FitSource read_fit_source_text(const std::string& text, const std::string& name);

}  // namespace ascendo
