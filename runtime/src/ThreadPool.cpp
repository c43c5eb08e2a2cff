//===- ThreadPool.cpp - workers woken per batch, work taken from a counter ===//
//
// A batch publishes (task, ctx) and one range of indices per thread under the
// mutex and bumps the generation; each worker that sees a new generation takes
// indices from its own range's counter, then from the other ranges', until
// all are past their ends, then reports itself idle. The caller drains too
// (range 0 first), then waits until every worker has left the batch, so the
// task and its context outlive every call.
//
//===----------------------------------------------------------------------===//
#include "rigc/ThreadPool.h"

namespace rigc {

ThreadPool::ThreadPool(unsigned workers) : ranges_(new Range[workers + 1]) {
  threads_.reserve(workers);
  for (unsigned i = 0; i < workers; ++i)
    threads_.emplace_back([this, i] { workerLoop(i + 1); });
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
    busy_ = static_cast<unsigned>(threads_.size());
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return busy_ == 0; });
}

void ThreadPool::workerLoop(unsigned slot) {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_)
        return;
      seen = generation_;
    }
    drain(slot);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--busy_ == 0)
        finished_.notify_one();
    }
  }
}

} // namespace rigc
