//===- ThreadPool.cpp - workers woken per batch, work taken from a counter ===//
//
// A batch publishes (task, ctx) and one range of indices per thread under the
// mutex and bumps the generation; each worker that sees a new generation takes
// indices from its own range's counter, then from the other ranges', until
// all are past their ends, then reports itself idle. The caller drains too
// (range 0 first), then waits until every worker has left the batch, so the
// task and its context outlive every call.
//
// Both waits spin for a while (kSpin) before they sleep on the condition
// variable: a worker for the next generation, the caller for the last worker
// to leave. On the 2-vCPU development VM a sleeping thread took 20-40 us to
// run again after its futex wake, once at the start of a batch (the worker)
// and once at its end (the caller): with the jobs themselves no slower on two
// threads than on one, that was the whole of the pool's loss on a batch of 64
// (docs/performance.md, "The targets"). A spinning thread sees the new
// generation or the idle count within a cache-line transfer. It spins only
// kSpin after its last batch, so between a game's frames it sleeps.
//
//===----------------------------------------------------------------------===//
#include "rigc/ThreadPool.h"

#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace rigc {

namespace {

/// How long a waiting thread checks its condition before it sleeps: several
/// wake-up latencies, far less than a frame.
constexpr std::chrono::microseconds kSpin{200};

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

/// Spins until `done()` or kSpin has passed; returns done().
template <typename Done> bool spinUntil(Done done) {
  const auto deadline = std::chrono::steady_clock::now() + kSpin;
  for (unsigned k = 1;; ++k) {
    if (done())
      return true;
    relax();
    // The clock is read every 64 checks: a few ns each, against a check of one load.
    if (k % 64 == 0 && std::chrono::steady_clock::now() > deadline)
      return done();
  }
}

} // namespace

ThreadPool::ThreadPool(unsigned workers) : ranges_(new Range[workers + 1]) {
  threads_.reserve(workers);
  for (unsigned i = 0; i < workers; ++i)
    threads_.emplace_back([this, i] { workerLoop(i + 1); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true, std::memory_order_relaxed);
  }
  wake_.notify_all();
  for (std::thread &t : threads_)
    t.join();
}

void ThreadPool::drain(unsigned slot) {
  const unsigned ranges = workerCount() + 1;
  for (unsigned k = 0; k < ranges; ++k) {
    Range &r = ranges_[(slot + k) % ranges];
    for (size_t i = r.next.fetch_add(1, std::memory_order_relaxed); i < r.end;
         i = r.next.fetch_add(1, std::memory_order_relaxed))
      task_(ctx_, i);
  }
}

void ThreadPool::run(size_t n, Task task, void *ctx) {
  if (n == 0)
    return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    ctx_ = ctx;
    const size_t ranges = threads_.size() + 1;
    for (size_t k = 0; k < ranges; ++k) {
      ranges_[k].next.store(k * n / ranges, std::memory_order_relaxed);
      ranges_[k].end = (k + 1) * n / ranges;
    }
    busy_.store(static_cast<unsigned>(threads_.size()), std::memory_order_relaxed);
    // Release: a worker that sees the new generation (spinning, without the
    // mutex) sees the task, its context and the ranges.
    generation_.store(generation_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }
  wake_.notify_all();
  drain(0);
  auto idle = [this] { return busy_.load(std::memory_order_acquire) == 0; };
  if (spinUntil(idle))
    return;
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, idle);
}

void ThreadPool::workerLoop(unsigned slot) {
  uint64_t seen = 0;
  auto woken = [&] {
    return stop_.load(std::memory_order_relaxed) || generation_.load(std::memory_order_acquire) != seen;
  };
  for (;;) {
    if (!spinUntil(woken)) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, woken);
    }
    if (stop_.load(std::memory_order_relaxed))
      return;
    seen = generation_.load(std::memory_order_acquire);
    drain(slot);
    // Release: the caller that sees busy_ reach 0 sees this worker's results.
    // Then the notification, under the mutex, so that a caller between its
    // check of busy_ and its sleep cannot miss it.
    if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_.notify_one();
    }
  }
}

} // namespace rigc
