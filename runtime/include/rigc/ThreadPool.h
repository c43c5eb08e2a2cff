//===- ThreadPool.h - a fixed set of worker threads for batches of pose jobs ===//
//
// parallelFor(n, fn) calls fn(i) once for every i < n, spread over the
// workers and the calling thread, and returns when all calls are done. Each
// thread owns an equal contiguous range of indices, taken through its own
// atomic counter, and helps the others' ranges once its own is done. So with
// the same n every frame a character is evaluated by the same thread (its
// buffers stay in that core's cache) unless a thread falls behind, and a call
// never waits on a lock; the mutex and condition variable only wake the
// workers at the start of a batch and signal its end, and only when they have
// been idle for a while: a waiting thread first spins about 200 us on the
// generation or the idle count (a sleeping thread's wake-up cost 20-40 us on
// the development VM, twice per batch; ThreadPool.cpp). One batch runs at a
// time per pool.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace rigc {

class ThreadPool {
public:
  /// `workers` threads besides the caller (0: everything runs on the caller).
  explicit ThreadPool(unsigned workers);
  ~ThreadPool();
  ThreadPool(const ThreadPool &) = delete;
  ThreadPool &operator=(const ThreadPool &) = delete;

  unsigned workerCount() const { return static_cast<unsigned>(threads_.size()); }

  /// fn(i) for every i < n. `fn` is called concurrently and must be thread-safe.
  template <typename Fn> void parallelFor(size_t n, Fn &&fn) {
    run(n, [](void *ctx, size_t i) { (*static_cast<Fn *>(ctx))(i); }, &fn);
  }

private:
  using Task = void (*)(void *, size_t);
  void run(size_t n, Task task, void *ctx);
  void workerLoop(unsigned slot);
  void drain(unsigned slot);

  /// One thread's range of the current batch (slot 0: the caller), on a cache
  /// line of its own.
  struct alignas(64) Range {
    std::atomic<size_t> next{0};
    size_t end = 0;
  };

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  /// Written under mutex_ (so a sleeping worker cannot miss it), read by
  /// spinning workers without it.
  std::atomic<uint64_t> generation_{0};
  std::atomic<unsigned> busy_{0}; ///< workers inside the current batch
  std::atomic<bool> stop_{false};
  Task task_ = nullptr;
  void *ctx_ = nullptr;
  std::unique_ptr<Range[]> ranges_; ///< workers + 1
};

} // namespace rigc
