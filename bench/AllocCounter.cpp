//===- AllocCounter.cpp - counts every heap allocation of rigc-bench --------===//
//
// The runtime promises that a pose job and a rig evaluation allocate nothing
// (docs/runtime-api.md). This file replaces the global operator new / delete
// of the whole rigc-bench binary with malloc / free plus, while counting is
// switched on, one relaxed atomic increment per allocation on every thread (a
// ThreadPool worker's allocation counts as much as the caller's), so the job
// and VM benchmarks can read the count before and after each timed evaluation
// and report `allocs/iter`. Switched off (the default, and during the compile
// benchmarks, which allocate a lot) it costs one relaxed load. Replacement is per binary:
// test/unit/pose/NoAllocationTest.cpp has its own for the test executable.
//
//===----------------------------------------------------------------------===//
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace rigc_bench {
namespace {
std::atomic<uint64_t> allocations{0};
std::atomic<bool> counting{false};
} // namespace

/// Heap allocations made by any thread of this process through operator new
/// while counting was on.
uint64_t allocationCount() { return allocations.load(std::memory_order_relaxed); }
/// Counting is off by default: the locked increment would cost the
/// allocation-heavy compile benchmarks several percent. The job and VM
/// benchmarks turn it on around their timed loops (a plain load when off).
void setAllocationCounting(bool on) { counting.store(on, std::memory_order_relaxed); }

inline void count() {
  if (counting.load(std::memory_order_relaxed))
    allocations.fetch_add(1, std::memory_order_relaxed);
}
} // namespace rigc_bench

namespace {
void *allocate(std::size_t size) {
  rigc_bench::count();
  if (void *p = std::malloc(size ? size : 1))
    return p;
  throw std::bad_alloc();
}
void *allocateAligned(std::size_t size, std::align_val_t align) {
  rigc_bench::count();
  const std::size_t a = static_cast<std::size_t>(align);
  // aligned_alloc wants a multiple of the alignment.
  const std::size_t rounded = ((size ? size : 1) + a - 1) / a * a;
  if (void *p = std::aligned_alloc(a, rounded))
    return p;
  throw std::bad_alloc();
}
} // namespace

void *operator new(std::size_t size) { return allocate(size); }
void *operator new[](std::size_t size) { return allocate(size); }
void *operator new(std::size_t size, const std::nothrow_t &) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void *operator new[](std::size_t size, const std::nothrow_t &) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void *operator new(std::size_t size, std::align_val_t align) { return allocateAligned(size, align); }
void *operator new[](std::size_t size, std::align_val_t align) {
  return allocateAligned(size, align);
}
void *operator new(std::size_t size, std::align_val_t align, const std::nothrow_t &) noexcept {
  try {
    return allocateAligned(size, align);
  } catch (...) {
    return nullptr;
  }
}
void *operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t &) noexcept {
  try {
    return allocateAligned(size, align);
  } catch (...) {
    return nullptr;
  }
}

void operator delete(void *p) noexcept { std::free(p); }
void operator delete[](void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t) noexcept { std::free(p); }
void operator delete(void *p, const std::nothrow_t &) noexcept { std::free(p); }
void operator delete[](void *p, const std::nothrow_t &) noexcept { std::free(p); }
void operator delete(void *p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void *p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void *p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void *p, std::align_val_t, const std::nothrow_t &) noexcept { std::free(p); }
void operator delete[](void *p, std::align_val_t, const std::nothrow_t &) noexcept {
  std::free(p);
}
