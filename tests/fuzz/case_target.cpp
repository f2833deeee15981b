// Fuzz target: bytes -> case-file text -> ascendo's case loader (parse_case_text, the
// function behind every command's CASE argument). The loader must accept the text or
// refuse it with ascendo::InputError; any other exception, a crash or a hang is a finding.
//
// Relative paths in the case (cd_table, cd_fit, atmosphere_fit) resolve against the
// corpus directory tests/fuzz/corpus/case/, as when the CLI reads a corpus file, so that
// mutated copies of the committed cases still reach their tables; absolute paths are
// followed as a hostile case file would have them.
#include <string>

#include "ascendo/core/error.hpp"
#include "ascendo/io/case_file.hpp"
#include "fuzz/fuzz_target.hpp"

namespace ascendo_fuzz {
void set_outcome(const std::string& label);
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ascendo::parse_case_text(text, "fuzz.toml", ASCENDO_SOURCE_DIR "/tests/fuzz/corpus/case");
    ascendo_fuzz::set_outcome("ok");
  } catch (const ascendo::InputError& e) {
    // Key plus the problem's first words: one label per check that refused the input.
    const std::string& p = e.problem();
    std::size_t cut = 0;
    for (int words = 0; words < 3 && cut != std::string::npos; ++words) {
      cut = p.find(' ', cut == 0 ? 0 : cut + 1);
    }
    ascendo_fuzz::set_outcome("input-error: " + e.key() + ": " + p.substr(0, cut));
  } catch (const ascendo::SolveError& e) {
    throw ascendo_fuzz::Finding(std::string("SolveError from the case loader: ") + e.what());
  }
  return 0;
}
