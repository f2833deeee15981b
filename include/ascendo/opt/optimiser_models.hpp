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
/// Where the fits are looked for is the caller's: a FitFinder, or one directory.
/// The CVODE re-flight (opt/from_simulation.hpp) flies the mission's own models, so
/// its verification covers the fits as well.

#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ascendo/environment/atmosphere.hpp"
#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/environment/smooth_atmosphere.hpp"
#include "ascendo/vehicle/aero.hpp"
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

/// A model of the mission that the optimiser flies only through a smooth fit, and
/// what identifies its fit: the content hash of the model (fit/fit_key.hpp).
struct FitNeed {
  std::string kind;          ///< the fit file's kind: "atmosphere" or "cd_mach"
  std::string case_key;      ///< "models.atmosphere" or "vehicle.cd_table"
  std::string name;          ///< the atmosphere's name, or the Cd table's source
  std::string file_name;     ///< the name `ascendo fit` gives the fit ("cd_paper.json")
  std::string content_hash;  ///< of the model: a fit is used only when its record equals it
  const AtmosphereModel* atmosphere = nullptr;  ///< kind "atmosphere": the mission's model
  const CdTable* cd_table = nullptr;            ///< kind "cd_mach": the mission's table
};

/// A fit file's text and the name it is known by in messages (its path, or
/// "<embedded>/data/fits/..." for a fit built into a library).
struct FitText {
  std::string name;
  std::string text;
};

/// Finds the fit of a FitNeed, or nothing. `why_not` (never null) may receive what
/// was found instead, for the message when nothing is.
using FitFinder = std::function<std::optional<FitText>(const FitNeed& need, std::string* why_not)>;

/// What of the mission needs a fit: none, one or both of its atmosphere and its Cd
/// table (see the file comment). The pointers point into `mission`.
std::vector<FitNeed> fit_needs(const Mission& mission);

/// The smooth models for `mission` (see the file comment), each fit from `find`.
/// A fit is used only when its recorded kind and content hash are the need's: a
/// finder that returns another is refused (InputError naming the fit). With no fit
/// found, throws InputError (the mission's file, the need's key) with `searched`
/// (where the finder looked: "in DIR"), what was found instead and `refit_hint`'s
/// advice (empty: none).
OptimiserModels load_optimiser_models(const Mission& mission, const FitFinder& find, const std::string& searched,
                                      const std::function<std::string(const FitNeed&)>& refit_hint = {});

/// The fit of `need` in the directory `dir`: the file `ascendo fit` names it first,
/// then every other *.json file of the directory in name order; nothing when none
/// has the need's kind and content hash. `why_not` receives what the file of the
/// preferred name was fitted to, if it exists.
std::optional<FitText> find_fit_in_dir(const std::string& dir, const FitNeed& need, std::string* why_not);

/// The smooth models for `mission` from the fits in `fits_dir` alone. With no
/// matching fit there, throws InputError (the mission's file, key vehicle.cd_table
/// or models.atmosphere) saying which fit was found and what it was fitted to, and
/// the `ascendo fit` command to run (ascendo::opt does not link Ceres, so it does
/// not refit; io/optimiser_fits.hpp searches further and fits what is missing).
/// Throws InputError naming the file for an invalid fit file.
OptimiserModels load_optimiser_models(const Mission& mission, const std::string& fits_dir);

extern template class AscentProgram<SmoothAtmosphere, SmoothCd>;
extern template class AscentProgram<ExponentialAtmosphere, SmoothCd>;

}  // namespace ascendo::opt
