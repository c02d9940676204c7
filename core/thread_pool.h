#pragma once
// A fixed set of worker threads for short, repeated data-parallel jobs (the simulation's per-step
// loops over agents): run() splits [0, n) into contiguous chunks and returns when all are done. Which
// thread computes a chunk is unspecified, so a job whose chunks write disjoint outputs from shared
// read-only inputs gives the same bits for any thread count.
// - Fewer than kMinParallel items run inline on the calling thread: a hand-off costs more than it
//   saves (the paper scenario's 30 agents took 78 ms on 2 threads vs 34 ms on 1 with a
//   condition-variable wake-up per step).
// - Chunks are claimed from one atomic ticket by every thread, the caller included: a worker that
//   is descheduled (the cores are shared) or still waking up simply claims nothing, so 2 threads
//   are not held up by a slow one beyond the chunk it is already computing.
// - A waiting thread spins briefly (in a run the next step comes within microseconds) before it
//   blocks in std::atomic::wait (a futex), so an idle pool costs no CPU.
// Not for long independent tasks that need their own cancellation (run() blocks its caller).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmform::core {

class ThreadPool {
 public:
  // Below this many items the split does not pay (sim_step_bench BM_PaperRun, N = 30 split into
  // chunks of 8 on 2 threads: at best 5% faster on an idle machine while a second core spins, and
  // several times slower when another process holds that core); N = 300 gains 1.4-1.8x.
  static constexpr std::size_t kMinParallel = 128;
  static constexpr std::size_t kMinChunk = 32;  // items per claim
  static constexpr int kSpins = 4000;           // ~0.1 ms of pause instructions before blocking

  using Job = std::function<void(std::size_t begin, std::size_t end)>;

  // `threads` in total, the caller of run() included (values below 1 count as 1: no worker thread).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return count_; }

  // Calls f(begin, end) on chunks covering [0, n) exactly once each, and returns when all are done.
  // An exception thrown by f is rethrown here (the first one; the other chunks still run). Not
  // reentrant: one run() at a time, from one thread.
  void run(std::size_t n, const Job& f);

 private:
  void work();
  void loop();

  int count_;
  std::vector<std::thread> workers_;
  // The job: written by run() before the ticket is published, read only by a thread holding a chunk.
  const Job* job_ = nullptr;
  std::size_t total_ = 0, chunk_ = 1;
  std::uint32_t chunks_ = 0;
  std::atomic<std::uint64_t> ticket_{0};
  std::atomic<std::uint32_t> done_{0}, generation_{0};
  std::atomic<bool> stop_{false};
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace swarmform::core
