// The outcome label shared by the fuzz targets (fuzz_target.hpp).
#include <cctype>
#include <string>

#include "fuzz/fuzz_target.hpp"

namespace ascendo_fuzz {

std::string g_last_outcome;

const std::string& last_outcome() { return g_last_outcome; }

// Digits dropped and length capped, so that "stages[0]" and "stages[2]" or two values in
// a message give one label.
void set_outcome(const std::string& label) {
  g_last_outcome.clear();
  for (char ch : label) {
    if (g_last_outcome.size() >= 80) break;
    if (!std::isdigit(static_cast<unsigned char>(ch))) g_last_outcome += ch;
  }
}

}  // namespace ascendo_fuzz
