// A program outside the ascendo tree, built against the installed package: it
// uses the header-only models and the compiled simulator and case-file reader, and
// gets the optimiser's models for a Cd table built in code in one call, the fit made
// in memory (no cache, no file).
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

#include "ascendo/environment/gravity.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/io/optimiser_fits.hpp"
#include "ascendo/sim/simulator.hpp"

int main() {
  const ascendo::EarthModel earth = ascendo::EarthModel::paper();
  const auto g = ascendo::gravity_local(earth, earth.radius_m, 0.0);
  const double expected = earth.mu_m3ps2 / (earth.radius_m * earth.radius_m) * (1.0 + 1.5 * earth.j2);
  if (std::fabs(g.radial_inward_mps2 - expected) > 1e-12) return 1;
  const ascendo::CaseFile c = ascendo::load_default_case();
  const ascendo::SimulationResult r = ascendo::simulate(c.mission, c.sim);
  if (!r.reached_orbit()) return 2;
  ascendo::Mission m = c.mission;
  m.vehicle.aero.cd_model = ascendo::CdTable({0.0, 1.0, 2.0, 5.0}, {0.2, 0.5, 0.35, 0.25}, "consumer table");
  ascendo::FitSearch search;
  search.use_cache = false;
  int notes = 0;
  search.note = [&notes](const std::string&) { ++notes; };
  const ascendo::opt::OptimiserModels models = ascendo::optimiser_models(m, search);
  // The fit passes through the table's peak within 0.02, and was made once.
  if (notes != 1 || std::fabs(models.cd(1.0) - 0.5) > 0.02) return 3;
  // The embedded atmosphere fit: ARDC 1959 at sea level, 1.225 kg/m^3.
  const auto& air = std::get<ascendo::SmoothAtmosphere>(models.atmosphere);
  if (std::fabs(air.at(0.0).density_kgpm3 - 1.225) > 1e-3) return 4;
  std::printf("consumer: data in %s, Cd(1) of the fit %.4f\n", ASCENDO_DATA_DIR, models.cd(1.0));
  std::printf("consumer ok: g(equator) = %.6f m/s^2, injection r = %.1f km\n", g.radial_inward_mps2,
              r.injection->r_m / 1e3);
  return 0;
}
