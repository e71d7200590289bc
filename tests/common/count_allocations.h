// Counts calls to the global operator new, for the tests that a warm loop allocates nothing.
// It replaces operator new and delete for the whole test program, which is harmless (it only
// counts): include it in exactly one source file of a program. Box2D's own pools
// (b2Alloc -> malloc) are not counted.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace depbench::test {

inline std::atomic<long> g_allocations{0};

/// Calls to operator new in this process so far.
inline long AllocationCount() { return g_allocations.load(std::memory_order_relaxed); }

}  // namespace depbench::test

void* operator new(std::size_t size) {
  depbench::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
