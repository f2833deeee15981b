#pragma once
// Limits checked on a TOML text before toml++ parses it. toml++ descends
// recursively into dotted keys, table headers, inline tables and arrays, so a
// hostile file (`a.a.a.….a = 1` with 50 000 components, 100 kB) overflows the
// stack inside the parser. The pre-scan below walks the text once, without
// recursion, and refuses it with an InputError naming the file and the line.
#include <cstddef>
#include <string>

namespace ascendo::detail {

/// Deepest nesting accepted: the components of the current table header, of the
/// key, and every enclosing inline table or array, added up. The case format
/// needs 3 (`[[vehicle.stages]]` then `name = ...`).
inline constexpr int kMaxTomlDepth = 32;
/// Longest key accepted (a dotted key with its dots and quotes), bytes.
inline constexpr std::size_t kMaxTomlKeyBytes = 256;
/// Longest line accepted, bytes.
inline constexpr std::size_t kMaxTomlLineBytes = 16384;

/// Throws InputError(source, "line N", problem) when `text` breaks a limit above.
void check_toml_limits(const std::string& text, const std::string& source);

}  // namespace ascendo::detail
