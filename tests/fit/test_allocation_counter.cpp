// The test allocation counter (allocation_counter.cpp) counts every replaceable form of
// operator new once, returns storage with the requested alignment, and pairs each form
// with its delete (a mismatch is an AddressSanitizer report in the sanitizer build).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <new>
#include <vector>

#include "fit/allocation_counter.hpp"

namespace {

struct alignas(128) Wide {
  double v[4];
};

// A new-expression whose result is unused may be elided; storing it here keeps it.
void* volatile g_sink = nullptr;
template <class T>
T* keep(T* p) {
  g_sink = p;
  return p;
}

bool aligned_to(const void* p, std::size_t a) { return reinterpret_cast<std::uintptr_t>(p) % a == 0; }

TEST(AllocationCounter, CountsEveryFormOnce) {
  const long before = ascendo_test::allocation_count();
  int* a = keep(new int(1));
  int* b = keep(new int[3]);
  int* c = keep(new (std::nothrow) int(2));
  int* d = keep(new (std::nothrow) int[5]);
  Wide* e = keep(new Wide);
  Wide* f = keep(new Wide[2]);
  Wide* g = keep(new (std::nothrow) Wide);
  Wide* h = keep(new (std::nothrow) Wide[3]);
  EXPECT_EQ(ascendo_test::allocation_count() - before, 8);
  for (const void* p : {static_cast<const void*>(c), static_cast<const void*>(d)}) EXPECT_NE(p, nullptr);
  for (const Wide* p : {e, f, g, h}) {
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(aligned_to(p, alignof(Wide)));
  }
  delete a;
  delete[] b;
  delete c;
  delete[] d;
  delete e;
  delete[] f;
  delete g;
  delete[] h;
  // Explicit calls of the sized and nothrow deletes.
  void* s = ::operator new(24);
  ::operator delete(s, 24);
  void* t = ::operator new(40, std::nothrow);
  ::operator delete(t, std::nothrow);
  void* u = ::operator new(100, std::align_val_t{256});
  EXPECT_TRUE(aligned_to(u, 256));
  ::operator delete(u, 100, std::align_val_t{256});
  EXPECT_EQ(ascendo_test::allocation_count() - before, 11);
}

TEST(AllocationCounter, SeesTheTemporaryBufferOfStableSort) {
  // libstdc++'s stable_sort takes its buffer with the nothrow operator new: the form the
  // counter once lacked, so that the buffer was freed by the wrong function.
  std::vector<double> v(1000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>((i * 7919) % 1000);
  const long before = ascendo_test::allocation_count();
  std::stable_sort(v.begin(), v.end());
  EXPECT_GE(ascendo_test::allocation_count() - before, 1);
  EXPECT_TRUE(std::is_sorted(v.begin(), v.end()));
}

}  // namespace
