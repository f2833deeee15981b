// Replaces every replaceable global allocation function of a test binary (plain, array,
// nothrow, sized and aligned forms) with counting versions over malloc/aligned_alloc and
// free. All forms must be replaced together: a form left to the library (for instance the
// nothrow new that std::stable_sort's temporary buffer uses) would pair its allocation
// with this file's free, which AddressSanitizer reports as alloc-dealloc-mismatch.
#include "fit/allocation_counter.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

std::atomic<long> g_allocations{0};

// One attempt per call of the new-handler, as [new.delete.single] asks: returns null
// only when there is no handler left to free memory.
void* allocate(std::size_t n, std::size_t alignment) noexcept {
  ++g_allocations;
  if (n == 0) n = 1;
  for (;;) {
    void* p = nullptr;
    if (alignment <= alignof(std::max_align_t)) {
      p = std::malloc(n);
    } else {
      // aligned_alloc wants a size that is a multiple of the alignment.
      const std::size_t rounded = (n + alignment - 1) / alignment * alignment;
      if (rounded >= n) p = std::aligned_alloc(alignment, rounded);
    }
    if (p) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) return nullptr;
    try {
      handler();
    } catch (...) {
      return nullptr;
    }
  }
}

void* allocate_or_throw(std::size_t n, std::size_t alignment) {
  if (void* p = allocate(n, alignment)) return p;
  throw std::bad_alloc();
}

}  // namespace

namespace ascendo_test {
long allocation_count() { return g_allocations.load(); }
}  // namespace ascendo_test

// ---- throwing forms ---------------------------------------------------------
void* operator new(std::size_t n) { return allocate_or_throw(n, 0); }
void* operator new[](std::size_t n) { return allocate_or_throw(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  return allocate_or_throw(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return allocate_or_throw(n, static_cast<std::size_t>(a));
}

// ---- nothrow forms ----------------------------------------------------------
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, 0); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(n, static_cast<std::size_t>(a));
}

// ---- every delete releases with free (malloc and aligned_alloc both pair with it) --
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
