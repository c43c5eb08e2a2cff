//===- ThreadPool.cpp - workers woken per batch, work taken from a counter ===//
//
// A batch publishes (task, ctx, count) under the mutex and bumps the
// generation; each worker that sees a new generation takes indices from the
// atomic counter until it runs past `count`, then reports itself idle. The
// caller drains too, then waits until every worker has left the batch, so
// the task and its context outlive every call.
//
//===----------------------------------------------------------------------===//
#include "rigc/ThreadPool.h"

namespace rigc {

ThreadPool::ThreadPool(unsigned workers) {
  threads_.reserve(workers);
  for (unsigned i = 0; i < workers; ++i)
    threads_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread &t : threads_)
    t.join();
}

void ThreadPool::drain() {
  for (size_t i = next_.fetch_add(1, std::memory_order_relaxed); i < count_;
       i = next_.fetch_add(1, std::memory_order_relaxed))
    task_(ctx_, i);
}

void ThreadPool::run(size_t n, Task task, void *ctx) {
  if (n == 0)
    return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    ctx_ = ctx;
    count_ = n;
    next_.store(0, std::memory_order_relaxed);
    busy_ = static_cast<unsigned>(threads_.size());
    ++generation_;
  }
  wake_.notify_all();
  drain();
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return busy_ == 0; });
}

void ThreadPool::workerLoop() {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_)
        return;
      seen = generation_;
    }
    drain();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--busy_ == 0)
        finished_.notify_one();
    }
  }
}

} // namespace rigc
