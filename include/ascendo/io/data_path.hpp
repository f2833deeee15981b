#pragma once
/// \file
/// Where ascendo finds its data files (the tables and fits of data/) and where it
/// caches what it computes, wherever the program runs.
///
/// The data search path, in order (docs/data-files.md):
///  1. the directories of the environment variable ASCENDO_DATA (separated by ':'),
///     each laid out like data/ (aero/, cases/, fits/, ...);
///  2. the installed data, share/ascendo of the installation prefix, found relative
///     to the running executable (bin/../share/ascendo) and to the ascendo library
///     (lib/../share/ascendo), so that an installed tree can be moved as a whole;
///  3. the source tree's data/, only when the ascendo library is the one of the build
///     tree (a run from the build directory, before any installation).
/// A command's explicit directory (`optimize --fits DIR`) comes before all of them,
/// and the data built into the library (the default case, its Cd table and the fits
/// of the built-in models) after them.
///
/// The user cache holds fits made on first use (io/optimiser_fits.hpp):
/// $XDG_CACHE_HOME/ascendo when XDG_CACHE_HOME is an absolute path, otherwise
/// $HOME/.cache/ascendo. Nothing is written into the current directory.

#include <string>
#include <vector>

namespace ascendo {

/// A directory of the data search path and why it is on it.
struct DataDir {
  std::string path;
  std::string origin;  ///< "ASCENDO_DATA", "installed" or "source tree"
};

/// The data search path (see the file comment): existing directories only. Throws
/// InputError("ASCENDO_DATA", ...) when an entry of ASCENDO_DATA is not a directory.
std::vector<DataDir> data_search_path();

/// The first file `relative` (e.g. "aero/cd_paper.csv") found under a directory of
/// the data search path; empty when none has it.
std::string find_data_file(const std::string& relative);

/// A data file's text and the name it is known by in messages.
struct DataText {
  std::string name;  ///< its path, or "<embedded>/data/RELATIVE" for the built-in copy
  std::string text;
};

/// The data file `relative` from the data search path, or else the copy built into
/// the library. Throws InputError naming the file when neither exists.
DataText read_data_file(const std::string& relative);

/// The user cache directory of ascendo (see the file comment); empty when neither
/// XDG_CACHE_HOME nor HOME is set. Not created here.
std::string user_cache_dir();

/// The directory of cached fits: user_cache_dir() + "/fits" (empty likewise).
std::string fits_cache_dir();

}  // namespace ascendo
