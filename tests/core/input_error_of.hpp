#pragma once
// The message of the ascendo::InputError a callable throws, for tests that check
// what an error names (and what it must not quote).
#include <functional>
#include <string>

#include "ascendo/core/error.hpp"

namespace ascendo_test {

/// e.what() of the InputError `f` throws; "" when it throws none.
inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ascendo::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace ascendo_test
