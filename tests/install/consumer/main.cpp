// A program outside the ascendo tree, built against the installed package: it
// uses the header-only models and the compiled simulator and case-file reader.
#include <cmath>
#include <cstdio>

#include "ascendo/environment/gravity.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/simulator.hpp"

int main() {
  const ascendo::EarthModel earth = ascendo::EarthModel::paper();
  const auto g = ascendo::gravity_local(earth, earth.radius_m, 0.0);
  const double expected = earth.mu_m3ps2 / (earth.radius_m * earth.radius_m) * (1.0 + 1.5 * earth.j2);
  if (std::fabs(g.radial_inward_mps2 - expected) > 1e-12) return 1;
  const ascendo::CaseFile c = ascendo::load_default_case();
  const ascendo::SimulationResult r = ascendo::simulate(c.mission, c.sim);
  if (!r.reached_orbit()) return 2;
  std::printf("consumer ok: g(equator) = %.6f m/s^2, injection r = %.1f km\n", g.radial_inward_mps2,
              r.injection->r_m / 1e3);
  return 0;
}
