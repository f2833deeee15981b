// The error types of include/ascendo/core/error.hpp: the message of an InputError is
// "file: key: problem" with empty slots left out (the form every reader's refusal takes
// and the CLI prints), its parts stay readable on their own, the three error kinds are
// distinct, and ASCENDO_CHECK aborts with the failed condition named.
#include "ascendo/core/error.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace {

using ascendo::InputError;

TEST(InputError, MessageJoinsTheNonEmptySlots) {
  EXPECT_STREQ(InputError("case.toml", "stage.1.isp_s", "must be positive").what(),
               "case.toml: stage.1.isp_s: must be positive");
  EXPECT_STREQ(InputError("", "segments", "at least 1").what(), "segments: at least 1");
  EXPECT_STREQ(InputError("cd.csv", "", "no rows").what(), "cd.csv: no rows");
  EXPECT_STREQ(InputError("", "", "bare problem").what(), "bare problem");
}

TEST(InputError, PartsAreKeptSeparately) {
  const InputError e("a.toml", "models.atmosphere", "unknown model \"x\"");
  EXPECT_EQ(e.file(), "a.toml");
  EXPECT_EQ(e.key(), "models.atmosphere");
  EXPECT_EQ(e.problem(), "unknown model \"x\"");
  // Copies carry the parts and the message (errors are rethrown through layers).
  const InputError copy = e;
  EXPECT_EQ(copy.key(), e.key());
  EXPECT_STREQ(copy.what(), e.what());
}

TEST(Errors, KindsAreDistinctRuntimeErrors) {
  const auto kind = [](const auto& thrower) -> std::string {
    try {
      thrower();
    } catch (const InputError&) {
      return "input";
    } catch (const ascendo::SolveError&) {
      return "solve";
    } catch (const ascendo::VerificationError&) {
      return "verification";
    } catch (const std::runtime_error&) {
      return "other";
    }
    return "none";
  };
  EXPECT_EQ(kind([] { throw InputError("f", "k", "p"); }), "input");
  EXPECT_EQ(kind([] { throw ascendo::SolveError("Ipopt failed"); }), "solve");
  EXPECT_EQ(kind([] { throw ascendo::VerificationError("re-flight disagrees"); }), "verification");
  EXPECT_EQ(kind([] { throw std::runtime_error("x"); }), "other");
  EXPECT_TRUE((std::is_base_of_v<std::runtime_error, ascendo::SolveError>));
  EXPECT_TRUE((std::is_base_of_v<std::runtime_error, ascendo::VerificationError>));
}

TEST(AscendoCheckDeathTest, AbortsNamingTheCondition) {
  const int n = 3;
  ASCENDO_CHECK(n == 3, "holds");  // a true condition does nothing
  EXPECT_DEATH(ASCENDO_CHECK(n == 4, "n must be four"),
               "ascendo internal error at .*test_error.cpp:[0-9]+: n must be four \\(n == 4\\)");
}

}  // namespace
