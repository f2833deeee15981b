// retain_freed_memory (opt/solver.hpp): a block the size of MUMPS's workspace comes
// from the heap, not from a fresh mapping, and allocated again after a free it reuses
// the pages it touched, as the workspace does at every factorisation of a solve.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstddef>
#include <cstdlib>

#include "ascendo/opt/solver.hpp"

#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
#define ASCENDO_HAVE_MALLINFO2 1
#endif

TEST(RetainFreedMemory, AWorkspaceSizedBlockComesFromTheHeap) {
#if !defined(ASCENDO_HAVE_MALLINFO2)
  GTEST_SKIP() << "needs glibc 2.33 (mallinfo2)";
#else
  if (!ascendo::opt::retain_freed_memory())
    GTEST_SKIP() << "the allocator's settings are the environment's, or the allocator is not glibc's";
  // 34 MB: the workspace MUMPS allocates at each factorisation of the boosters case at
  // 40 segments per phase, above glibc's largest default mmap threshold (32 MiB).
  const std::size_t bytes = 34u << 20;
  for (int k = 0; k < 3; ++k) {
    const struct mallinfo2 before = mallinfo2();
    auto* p = static_cast<volatile char*>(std::malloc(bytes));
    ASSERT_NE(p, nullptr);
    for (std::size_t i = 0; i < bytes; i += 4096) p[i] = static_cast<char>(i);
    const struct mallinfo2 during = mallinfo2();
    // glibc counts mmapped blocks in hblks and their bytes in hblkhd: neither grows.
    EXPECT_EQ(during.hblks, before.hblks) << "allocation " << k << " was mmapped";
    EXPECT_EQ(during.hblkhd, before.hblkhd);
    EXPECT_GE(during.arena, bytes) << "the block is not in the heap";
    std::free(const_cast<char*>(p));
    // Freed, it stays in the heap (below the 512 MiB trim threshold).
    EXPECT_GE(mallinfo2().arena, bytes);
  }
  // The setting is made once and reported the same to every caller.
  EXPECT_TRUE(ascendo::opt::retain_freed_memory());
#endif
}
