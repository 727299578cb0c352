#include "tests/support/counting_malloc.h"

#include <cstddef>

#if VMBEAM_COUNTING_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}
#endif

namespace vmbeam::test {
std::atomic<long> allocations{0};
std::atomic<bool> counting{false};
std::atomic<bool> quiet_counting{false};
}  // namespace vmbeam::test

extern "C" __attribute__((noinline)) void vmbeam_counted_allocation() { asm volatile(""); }

#if VMBEAM_COUNTING_MALLOC

namespace {
void count() {
  using namespace vmbeam::test;
  if (counting.load(std::memory_order_relaxed)) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    if (!quiet_counting.load(std::memory_order_relaxed)) vmbeam_counted_allocation();
  }
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
void* memalign(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** p, std::size_t alignment, std::size_t n) {
  count();
  *p = __libc_memalign(alignment, n);
  return *p == nullptr ? 12 /* ENOMEM */ : 0;
}
}
#endif  // VMBEAM_COUNTING_MALLOC
