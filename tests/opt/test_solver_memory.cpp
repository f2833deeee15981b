// retain_freed_memory (opt/solver.hpp): a block larger than glibc's mmap threshold,
// freed and allocated again, reuses the pages it touched instead of faulting in new
// ones, as MUMPS's workspace does at every factorisation of a solve.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstddef>
#include <cstdlib>

#include "ascendo/opt/solver.hpp"

namespace {

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Allocates `bytes`, writes one byte per 4 KiB page, frees it; the minor page faults
// it took.
long faults_of_touched_block(std::size_t bytes) {
  const long before = minor_faults();
  auto* p = static_cast<volatile char*>(std::malloc(bytes));
  if (p == nullptr) return -1;
  for (std::size_t i = 0; i < bytes; i += 4096) p[i] = static_cast<char>(i);
  std::free(const_cast<char*>(p));
  return minor_faults() - before;
}

}  // namespace

TEST(RetainFreedMemory, ABlockAboveTheMmapThresholdReusesItsPages) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer replaces the allocator";
#else
  if (!ascendo::opt::retain_freed_memory())
    GTEST_SKIP() << "the allocator's settings are the environment's (MALLOC_*_, GLIBC_TUNABLES) or not glibc's";
  // 34 MB: the workspace MUMPS allocates at each factorisation of the boosters case at
  // 40 segments per phase, above glibc's largest default mmap threshold (32 MiB).
  const std::size_t bytes = 34u << 20;
  const long pages = static_cast<long>(bytes / 4096);
  const long first = faults_of_touched_block(bytes);
  ASSERT_GE(first, 0);
  // Mapped anew (glibc's default for such a block), every page would fault again.
  long again = 0;
  for (int k = 0; k < 5; ++k) again += faults_of_touched_block(bytes);
  EXPECT_LT(again, pages / 10) << "first allocation " << first << " faults, " << pages << " pages";
  // The setting is made once and reported the same to every caller.
  EXPECT_TRUE(ascendo::opt::retain_freed_memory());
#endif
}
