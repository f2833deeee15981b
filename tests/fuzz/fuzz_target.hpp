#pragma once
// Shared by the fuzz targets (case_target.cpp, cli_target.cpp) and the mutation driver
// (mutation_driver.cpp). Each target defines LLVMFuzzerTestOneInput, so it links either
// with libFuzzer (clang, -fsanitize=fuzzer) or with the mutation driver (any compiler).
//
// A target returns normally for every input the program handles as designed (success or
// a refused input); anything else escapes as an exception (Finding for a wrong outcome,
// or whatever the program let through), which libFuzzer reports as a crash and the
// mutation driver records with the input.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

// ASCENDO_FUZZ_SANITIZED: built with AddressSanitizer (gcc or clang), whose report and
// death-callback hooks the targets and the driver then use.
#if defined(__SANITIZE_ADDRESS__)
#define ASCENDO_FUZZ_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ASCENDO_FUZZ_SANITIZED 1
#endif
#endif
#ifdef ASCENDO_FUZZ_SANITIZED
#include <sanitizer/common_interface_defs.h>
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace ascendo_fuzz {

/// An outcome the program must never give (for the CLI, an exit status other than 0, 2, 3).
struct Finding : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A short label of the last input's outcome ("ok", "input-error: vehicle.stages[].burn_time_s",
/// "skipped", ...), digits removed; the mutation driver keeps inputs whose label is new as
/// seeds for further mutation (a cheap stand-in for coverage feedback).
const std::string& last_outcome();

}  // namespace ascendo_fuzz
