// FNV-1a 64 against the test vectors published with the algorithm (Noll's FNV
// reference test suite), and its incremental form.
#include <gtest/gtest.h>

#include "ascendo/core/fnv1a.hpp"

namespace {

using namespace ascendo;

TEST(Fnv1a64, PublishedVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);  // the offset basis
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
  static_assert(fnv1a64("") == kFnv1a64OffsetBasis, "constexpr");
}

TEST(Fnv1a64, IncrementalEqualsWhole) {
  EXPECT_EQ(fnv1a64("bar", fnv1a64("foo")), fnv1a64("foobar"));
  // Bytes above 0x7f are hashed as unsigned.
  EXPECT_EQ(fnv1a64("\xff"), (kFnv1a64OffsetBasis ^ 0xffull) * kFnv1a64Prime);
}

TEST(Fnv1a64, Text) {
  EXPECT_EQ(fnv1a64_text(fnv1a64("a")), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a64_text(1), "fnv1a64:0000000000000001");
}

}  // namespace
