#pragma once
/// \file
/// The optimiser's smooth models for any mission in one call, with the fits it
/// needs found wherever they are, or made:
///
///     opt::OptimiserModels m = ascendo::optimiser_models(mission);
///
/// For each model that needs a fit (opt::fit_needs: a tabulated atmosphere, a Cd
/// table that is not constant), the fit whose recorded content hash is the model's
/// (fit/fit_key.hpp) is looked for, in order:
///  1. FitSearch::fits_dir (`optimize --fits DIR`), when given;
///  2. DIR/fits of each directory of the data search path (io/data_path.hpp:
///     ASCENDO_DATA, the installed share/ascendo, the source tree of a build);
///  3. the fits built into the library (those of data/fits/: ARDC 1959, US 1976 and
///     the paper's Cd table);
///  4. the user cache (fits_cache_dir(): FILE kind-HASH.json); an entry that cannot be
///     read or is not the fit it is named for is made again, not trusted;
/// and when none has it, the fit is made (Ceres, as `ascendo fit` makes it), written
/// atomically into the cache, and a one-line note says which fit was made and where
/// it was cached. A C++ program with a Cd table built in code gets its models with
/// this call and no file at all.

#include <functional>
#include <string>

#include "ascendo/opt/optimiser_models.hpp"
#include "ascendo/sim/mission.hpp"

namespace ascendo {

/// Where optimiser_models looks for fits, and whether it makes the missing ones.
struct FitSearch {
  std::string fits_dir;        ///< searched first; empty: none
  bool data_path = true;       ///< DIR/fits of the data search path
  bool built_in = true;        ///< the fits built into the library
  bool use_cache = true;       ///< the user cache: read, and written with the fits made
  std::string cache_dir;       ///< empty: fits_cache_dir()
  bool make_missing = true;    ///< fit what is found nowhere (else: InputError naming the key)
  /// Receives the one-line note of each fit made; empty: printed on stderr as
  /// "ascendo: note: ...".
  std::function<void(const std::string&)> note;
};

/// The smooth models for `mission` (see the file comment). Throws InputError for an
/// invalid fit file found on the way (naming it), for a missing fit when
/// make_missing is off, and for a model that cannot be fitted (the fitter's error).
opt::OptimiserModels optimiser_models(const Mission& mission, const FitSearch& search = {});

/// The cache file of a fit: DIR/KIND-HASH.json, HASH the content hash's 16 hex
/// digits (e.g. cd_mach-1f0c3a4e5b6d7089.json).
std::string fit_cache_file(const std::string& cache_dir, const std::string& kind, const std::string& content_hash);

}  // namespace ascendo
