// The data search path and the user cache directory (io/data_path.hpp).
#include "ascendo/io/data_path.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "ascendo/core/error.hpp"
#include "ascendo/core/files.hpp"
#include "io/embedded_data.hpp"

// Set by src/io/sources.cmake: the installed data relative to the installed
// executable's and library's directories, the build tree's library directory and
// the source tree's data directory.
#ifndef ASCENDO_BINDIR_TO_DATADIR
#error "ASCENDO_BINDIR_TO_DATADIR is set by src/io/sources.cmake"
#endif

namespace ascendo {
namespace {

namespace fs = std::filesystem;

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// The canonical form of `p`, or `p` itself when it cannot be resolved.
fs::path canonical_or_self(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p : c;
}

// The file of the running executable (Linux: /proc/self/exe); empty if unknown.
fs::path executable_file() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

// The shared library holding this function (ascendo::io); empty if unknown.
fs::path library_file() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<const void*>(&library_file), &info) == 0 || info.dli_fname == nullptr) return {};
  return canonical_or_self(info.dli_fname);
}

void add_unique(std::vector<DataDir>& dirs, const fs::path& p, const char* origin) {
  if (!is_dir(p)) return;
  const std::string path = canonical_or_self(p).string();
  for (const DataDir& d : dirs)
    if (d.path == path) return;
  dirs.push_back({path, origin});
}

}  // namespace

std::vector<DataDir> data_search_path() {
  std::vector<DataDir> dirs;
  if (const char* env = std::getenv("ASCENDO_DATA")) {
    const std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t end = std::min(list.find(':', start), list.size());
      const std::string item = list.substr(start, end - start);
      if (!item.empty()) {
        if (!is_dir(item))
          throw InputError("ASCENDO_DATA", item, "not a directory (ASCENDO_DATA lists data directories, separated by ':')");
        add_unique(dirs, item, "ASCENDO_DATA");
      }
      start = end + 1;
    }
  }
  const fs::path lib = library_file();
  const bool build_tree =
      !lib.empty() && lib.parent_path() == canonical_or_self(fs::path(ASCENDO_BUILD_LIBRARY_DIR));
  if (build_tree) {
    add_unique(dirs, ASCENDO_SOURCE_DATA_DIR, "source tree");
  } else {
    if (const fs::path exe = executable_file(); !exe.empty())
      add_unique(dirs, exe.parent_path() / ASCENDO_BINDIR_TO_DATADIR, "installed");
    if (!lib.empty()) add_unique(dirs, lib.parent_path() / ASCENDO_LIBDIR_TO_DATADIR, "installed");
  }
  return dirs;
}

std::string find_data_file(const std::string& relative) {
  for (const DataDir& d : data_search_path()) {
    const fs::path p = fs::path(d.path) / relative;
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return {};
}

DataText read_data_file(const std::string& relative) {
  if (const std::string path = find_data_file(relative); !path.empty())
    return {path, read_user_file(path, "data file")};
  if (const std::string* text = detail::embedded_file("data/" + relative)) return {"<embedded>/data/" + relative, *text};
  std::string searched;
  for (const DataDir& d : data_search_path()) searched += (searched.empty() ? "" : ", ") + d.path;
  throw InputError("data/" + relative, "",
                   "not found in the data search path (" + (searched.empty() ? std::string("empty") : searched) +
                       ") and not built into ascendo; set ASCENDO_DATA to a data directory");
}

std::string user_cache_dir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && xdg[0] == '/') return (fs::path(xdg) / "ascendo").string();
  const char* home = std::getenv("HOME");
  if (home && home[0] != '\0') return (fs::path(home) / ".cache" / "ascendo").string();
  return {};
}

std::string fits_cache_dir() {
  const std::string d = user_cache_dir();
  return d.empty() ? d : (fs::path(d) / "fits").string();
}

}  // namespace ascendo
