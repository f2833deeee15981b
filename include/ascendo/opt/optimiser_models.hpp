#pragma once
/// \file
/// The smooth (C2) models the optimiser flies in place of the mission's own, and
/// where they come from. Ipopt needs second derivatives; the simulator's tables
/// (linear layers, PCHIP Cd) have kinks, so the collocation uses:
///  - the atmosphere: the mission's own when it is smooth (the exponential law with
///    its parameters, or a fit given as models.atmosphere_fit), otherwise the fit in
///    the fits directory whose recorded content hash is that of the mission's model;
///  - the drag coefficient: the mission's own smooth Cd (vehicle.cd_fit), a constant
///    Cd exactly (vehicle.cd_constant, or a table of one value), or the fit of the
///    mission's Cd table found by its content hash.
/// The CVODE re-flight (opt/from_simulation.hpp) flies the mission's own models, so
/// its verification covers the fits as well.

#include <string>
#include <variant>

#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/environment/smooth_atmosphere.hpp"
#include "ascendo/vehicle/smooth_cd.hpp"
#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/sim/mission.hpp"

namespace ascendo::opt {

/// The atmospheres the optimiser can fly (the smooth ones).
using OptimiserAtmosphere = std::variant<SmoothAtmosphere, ExponentialAtmosphere>;

/// Smooth models for the optimiser and what they are.
struct OptimiserModels {
  OptimiserAtmosphere atmosphere;
  SmoothCd cd;
  std::string atmosphere_file;  ///< the fit file, or a description of the exact model
  std::string cd_file;
};

/// The smooth models for `mission` (see the file comment). A fit is never chosen
/// by its name alone: with no matching fit in `fits_dir`, throws InputError (the
/// mission's file, key vehicle.cd_table or models.atmosphere) saying which fit was
/// found and what it was fitted to, and the `ascendo fit` command to run
/// (ascendo::opt does not link Ceres, so it does not refit). Throws InputError
/// naming the file for an invalid fit file.
OptimiserModels load_optimiser_models(const Mission& mission, const std::string& fits_dir);

extern template class AscentProgram<SmoothAtmosphere, SmoothCd>;
extern template class AscentProgram<ExponentialAtmosphere, SmoothCd>;

}  // namespace ascendo::opt
