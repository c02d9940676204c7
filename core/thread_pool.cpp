#include "core/thread_pool.h"

#include <algorithm>

namespace swarmform::core {

namespace {

void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

ThreadPool::ThreadPool(int threads) : count_(std::max(1, threads)) {
  for (int k = 1; k < count_; ++k) workers_.emplace_back([this] { loop(); });
}

ThreadPool::~ThreadPool() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::run(std::size_t n, const Job& f) {
  if (count_ == 1 || n < kMinParallel || n >= (std::size_t{1} << 31)) {
    f(0, n);
    return;
  }
  job_ = &f;
  total_ = n;
  chunk_ = std::max(kMinChunk, (n + 4 * static_cast<std::size_t>(count_) - 1) / (4 * static_cast<std::size_t>(count_)));
  chunks_ = static_cast<std::uint32_t>((n + chunk_ - 1) / chunk_);
  error_ = nullptr;
  done_.store(0, std::memory_order_relaxed);
  ticket_.store(static_cast<std::uint64_t>(chunks_) << 32, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  work();
  for (int k = 0; k < kSpins && done_.load(std::memory_order_acquire) != chunks_; ++k) pause();
  for (std::uint32_t d = done_.load(std::memory_order_acquire); d != chunks_; d = done_.load(std::memory_order_acquire))
    done_.wait(d, std::memory_order_acquire);
  job_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

// Claims and computes chunks until none is left. The ticket holds (chunks << 32 | next): a thread
// reads the job only after claiming a chunk, and run() cannot start the next job before that chunk
// is done, so a late thread never sees a half-written job.
void ThreadPool::work() {
  for (;;) {
    std::uint64_t t = ticket_.load(std::memory_order_acquire);
    do {
      if ((t & 0xffffffffu) >= (t >> 32)) return;
    } while (!ticket_.compare_exchange_weak(t, t + 1, std::memory_order_acq_rel, std::memory_order_acquire));
    const std::size_t b = static_cast<std::size_t>(t & 0xffffffffu) * chunk_;
    const std::size_t e = std::min(total_, b + chunk_);
    try {
      (*job_)(b, e);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
    if (done_.fetch_add(1, std::memory_order_acq_rel) + 1 == static_cast<std::uint32_t>(t >> 32)) done_.notify_one();
  }
}

void ThreadPool::loop() {
  std::uint32_t seen = 0;
  for (;;) {
    std::uint32_t g = generation_.load(std::memory_order_acquire);
    for (int s = 0; s < kSpins && g == seen; ++s) {
      pause();
      g = generation_.load(std::memory_order_acquire);
    }
    while (g == seen) {
      generation_.wait(seen, std::memory_order_acquire);
      g = generation_.load(std::memory_order_acquire);
    }
    seen = g;
    if (stop_.load(std::memory_order_relaxed)) return;
    work();
  }
}

}  // namespace swarmform::core
