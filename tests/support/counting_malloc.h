// Counts heap allocations of an executable, for the no-allocation test and the benchmark.
#pragma once

#include <atomic>

// Linking counting_malloc.cpp into an executable replaces malloc and friends with counting
// wrappers around glibc's (glibc manual, "Replacing malloc"), so calls from Eigen, CHOLMOD and
// libstdc++ are all seen. The replaced allocator has no object to live in, so its switch and
// counter are namespace-scope atomics of that executable.
// Sanitizers that bring their own allocator (ASan, TSan, MSan) intercept malloc themselves; a
// second replacement would either not link (a duplicate malloc) or hand ASan memory it did not
// allocate. There the wrappers are left out, nothing is counted, and the no-allocation tests
// skip (GTEST_SKIP with this reason).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define VMBEAM_COUNTING_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define VMBEAM_COUNTING_MALLOC 0
#endif
#endif
#ifndef VMBEAM_COUNTING_MALLOC
#define VMBEAM_COUNTING_MALLOC 1
#endif

namespace vmbeam::test {
/// False in a sanitizer build whose allocator replaces malloc: nothing is counted.
inline constexpr bool counting_available = VMBEAM_COUNTING_MALLOC != 0;
/// Why counting is unavailable (for GTEST_SKIP).
inline constexpr const char* counting_unavailable_reason =
    "the sanitizer's allocator replaces malloc, so the counting wrappers are not built";
extern std::atomic<long> allocations;    ///< allocations counted while `counting`
extern std::atomic<bool> counting;       ///< count only while true
extern std::atomic<bool> quiet_counting; ///< count without calling the breakpoint hook
}  // namespace vmbeam::test

extern "C" {
/// A breakpoint target called for every counted allocation (unless quiet_counting):
/// gdb -ex 'break vmbeam_counted_allocation' -ex run -ex bt --args PROGRAM
void vmbeam_counted_allocation();
}
