#pragma once
// Data files compiled into the library (generated from data/ at build time by
// cmake/embed_files.cmake), so that the default case runs without an installation.
#include <string>
#include <vector>

namespace ascendo::detail {
/// The text of an embedded file by its path relative to the source tree
/// (e.g. "data/cases/paper_guajira.toml"), or nullptr.
const std::string* embedded_file(const std::string& relative_path);
/// The paths of every embedded file, in name order.
std::vector<std::string> embedded_paths();
}  // namespace ascendo::detail
