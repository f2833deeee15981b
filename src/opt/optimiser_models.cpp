// The optimiser's smooth models and the fits they come from (opt/optimiser_models.hpp).
#include "ascendo/opt/optimiser_models.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <variant>
#include <vector>

#include "ascendo/core/error.hpp"
#include "ascendo/fit/fit_json.hpp"
#include "ascendo/fit/fit_key.hpp"

namespace ascendo::opt {
namespace {

// A constant Cd as the optimiser's smooth model: a clamped cubic spline whose six
// coefficients all equal `cd` is that constant exactly (the B-spline basis sums to
// one), with flat ends.
SmoothCd constant_cd(double cd, const std::string& source) {
  return SmoothCd(CubicBSpline({0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0}, std::vector<double>(6, cd), source), source);
}

// The fit in `dir` whose recorded content hash is `hash` and whose kind is `kind`:
// `preferred` (the name `ascendo fit` gives it) first, then every other *.json file
// of the directory in name order. Empty when none matches; `seen` collects what the
// preferred file was fitted to, for the message.
std::string find_fit(const std::filesystem::path& dir, const std::string& preferred, const std::string& kind,
                     const std::string& hash, std::string& seen) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // A preferred file that exists is read whatever it is: the reader refuses a FIFO,
  // a directory or a device by name, without blocking.
  if (fs::exists(preferred, ec)) {
    try {
      const FitSource src = read_fit_source(preferred);
      if (src.kind == kind && src.content_hash == hash) return preferred;
      seen = preferred + " was fitted to " + src.source + " (" +
             (src.content_hash.empty() ? std::string("no content hash recorded") : src.content_hash) + ")";
    } catch (const InputError& e) {
      seen = e.what();  // not a usable fit file: say why, and look at the others
    }
  }
  std::vector<std::string> others;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code file_ec;  // a file that cannot be stat'ed is skipped, the scan goes on
    if (it->path().extension() == ".json" && it->path().string() != preferred && it->is_regular_file(file_ec))
      others.push_back(it->path().string());
  }
  std::sort(others.begin(), others.end());
  for (const std::string& f : others) {
    try {
      const FitSource src = read_fit_source(f);
      if (src.kind == kind && src.content_hash == hash) return f;
    } catch (const InputError&) {
      // not a fit file: not a candidate
    }
  }
  return {};
}

}  // namespace

OptimiserModels load_optimiser_models(const Mission& mission, const std::string& fits_dir) {
  namespace fs = std::filesystem;

  OptimiserModels m;
  const fs::path dir(fits_dir);
  const auto refit = [&](const std::string& key, const std::string& what, const std::string& hash,
                         const std::string& seen, const std::string& command) {
    throw InputError(mission.source, key,
                     "no fit in " + fits_dir + " was made from " + what + " (content hash " + hash + ")" +
                         (seen.empty() ? "" : "; " + seen) + ": the optimiser uses a fit only of the model it "
                         "replaces; run `" + command + " --out " + fits_dir + "` (or pass --fits DIR)");
  };

  if (const auto* smooth = std::get_if<SmoothAtmosphere>(&mission.atmosphere)) {
    // models.atmosphere_fit: already C2, the optimiser flies the case's own fit.
    m.atmosphere = *smooth;
    m.atmosphere_file = smooth->source();
  } else if (const auto* expo = std::get_if<ExponentialAtmosphere>(&mission.atmosphere)) {
    // The exponential law is smooth: the optimiser flies it exactly, with the case's parameters.
    m.atmosphere = *expo;
    char buf[160];
    std::snprintf(buf, sizeof buf, "exponential atmosphere (rho0 %.6g kg/m3, scale height %.6g m, T %.6g K)",
                  expo->rho0_kgpm3(), expo->scale_height_m(), expo->temperature_K());
    m.atmosphere_file = buf;
  } else {
    const std::string name = atmosphere_name(mission.atmosphere);
    const std::string hash = atmosphere_content_hash(mission.atmosphere);
    std::string seen;
    m.atmosphere_file = find_fit(dir, (dir / ("atmosphere_" + name + ".json")).string(), "atmosphere", hash, seen);
    if (m.atmosphere_file.empty())
      refit("models.atmosphere", "the case's atmosphere '" + name + "'", hash, seen, "ascendo fit --density " + name);
    m.atmosphere = SmoothAtmosphere::from_json(m.atmosphere_file);
  }

  const AeroModel& aero = mission.vehicle.aero;
  if (const auto* smooth = std::get_if<SmoothCd>(&aero.cd_model)) {
    // vehicle.cd_fit: already a C2 model, the optimiser flies the mission's own Cd.
    m.cd = *smooth;
    m.cd_file = smooth->source();
    return m;
  }
  const auto* table = std::get_if<CdTable>(&aero.cd_model);
  if (!table)
    throw InputError(mission.source, "vehicle.cd_table",
                     "the optimiser needs a Cd table with a smooth fit, or a smooth Cd");
  const std::vector<double>& cd = table->cd();
  if (std::all_of(cd.begin(), cd.end(), [&](double c) { return c == cd.front(); })) {
    // A constant Cd (vehicle.cd_constant, or a table of one value) needs no fit.
    m.cd_file = "constant Cd " + std::to_string(cd.front()) + " (" + table->source() + ")";
    m.cd = constant_cd(cd.front(), m.cd_file);
    return m;
  }
  // `ascendo fit` names the fit of TABLE.csv TABLE.json; any fit of the same nodes will do.
  const std::string hash = cd_table_content_hash(*table);
  std::string seen;
  m.cd_file = find_fit(dir, (dir / (fs::path(table->source()).stem().string() + ".json")).string(), "cd_mach",
                       hash, seen);
  if (m.cd_file.empty())
    refit("vehicle.cd_table", "the Cd table " + table->source(), hash, seen, "ascendo fit --cd " + table->source());
  m.cd = SmoothCd::from_json(m.cd_file);
  return m;
}

}  // namespace ascendo::opt
