// Counts heap allocations by wrapping glibc's malloc, for the tests and
// benchmarks that check a controller step does no heap work. Include it in
// exactly one translation unit of a program (it defines malloc). Not under
// the sanitizers, which bring their own allocator: there
// AUVDIVE_COUNT_ALLOCATIONS is undefined and heap_allocations() is -1.
#pragma once

#include <atomic>
#include <cstddef>

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
namespace auvdive::testing::detail {
inline std::atomic<long> allocation_count{0};
}
extern "C" void* __libc_malloc(size_t size);
extern "C" void* malloc(size_t size) {
  auvdive::testing::detail::allocation_count.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#define AUVDIVE_COUNT_ALLOCATIONS 1
#endif

namespace auvdive::testing {

// Heap allocations so far in this process, or -1 if they are not counted.
inline long heap_allocations() {
#ifdef AUVDIVE_COUNT_ALLOCATIONS
  return detail::allocation_count.load(std::memory_order_relaxed);
#else
  return -1;
#endif
}

}  // namespace auvdive::testing
