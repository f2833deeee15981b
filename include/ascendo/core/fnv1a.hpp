#pragma once
/// \file
/// FNV-1a, 64-bit (Fowler, Noll, Vo): a small non-cryptographic hash of bytes, used
/// to key derived data (fits) by the content they were derived from. It detects
/// accidental mismatches (another table, an edited file); it is no defence against
/// someone crafting a collision. Offset basis 14695981039346656037, prime
/// 1099511628211, as published with the algorithm.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace ascendo {

inline constexpr std::uint64_t kFnv1a64OffsetBasis = 14695981039346656037ull;
inline constexpr std::uint64_t kFnv1a64Prime = 1099511628211ull;

/// FNV-1a of `bytes`, continuing from `hash` (the offset basis for a new hash).
constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = kFnv1a64OffsetBasis) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnv1a64Prime;
  }
  return hash;
}

/// "fnv1a64:" and the hash as 16 lower-case hex digits.
inline std::string fnv1a64_text(std::uint64_t hash) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

}  // namespace ascendo
