// The thread pool: every index of [0, n) computed exactly once for any thread count and size (inline
// below kMinParallel, chunked above), a job's exception reaches the caller, the pool is reusable.
#include "core/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace swarmform::core {
namespace {

TEST(ThreadPool, EveryIndexExactlyOnceForAnyThreadCountAndSize) {
  for (int threads : {0, 1, 2, 3, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads < 1 ? 1 : threads);
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, ThreadPool::kMinParallel - 1, ThreadPool::kMinParallel,
                          std::size_t{1000}, std::size_t{100003}}) {
      std::vector<std::atomic<int>> hits(n);
      pool.run(n, [&](std::size_t b, std::size_t e) {
        ASSERT_LE(b, e);
        ASSERT_LE(e, n);
        for (std::size_t i = b; i < e; ++i) hits[i].fetch_add(1, std::memory_order_relaxed);
      });
      for (std::size_t i = 0; i < n; ++i)
        ASSERT_EQ(hits[i].load(), 1) << "threads " << threads << " n " << n << " i " << i;
    }
  }
}

TEST(ThreadPool, SmallJobsRunInlineOnTheCaller) {
  ThreadPool pool(4);
  std::set<std::thread::id> ids;
  pool.run(ThreadPool::kMinParallel - 1, [&](std::size_t b, std::size_t e) {
    EXPECT_EQ(b, 0u);
    EXPECT_EQ(e, ThreadPool::kMinParallel - 1);
    ids.insert(std::this_thread::get_id());
  });
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(*ids.begin(), std::this_thread::get_id());
}

TEST(ThreadPool, LargeJobsAreSplitIntoChunksOfAtLeastKMinChunk) {
  ThreadPool pool(2);
  std::atomic<int> calls{0};
  pool.run(10000, [&](std::size_t b, std::size_t e) {
    calls.fetch_add(1);
    EXPECT_TRUE(e - b >= ThreadPool::kMinChunk || e == 10000u);
  });
  EXPECT_GT(calls.load(), 1);  // 4 chunks per thread: 10000 / 8 = 1250 items each
}

TEST(ThreadPool, AnExceptionInAChunkReachesTheCallerAndThePoolStaysUsable) {
  for (int threads : {1, 3}) {
    ThreadPool pool(threads);
    EXPECT_THROW(pool.run(5000,
                          [](std::size_t b, std::size_t e) {
                            if (b <= 4000 && 4000 < e) throw std::runtime_error("chunk failed");
                          }),
                 std::runtime_error);
    std::atomic<std::size_t> sum{0};
    pool.run(5000, [&](std::size_t b, std::size_t e) { sum.fetch_add(e - b); });
    EXPECT_EQ(sum.load(), 5000u);
  }
}

TEST(ThreadPool, ManyShortRunsInARow) {
  ThreadPool pool(3);
  std::vector<int> out(512, 0);
  for (int step = 0; step < 2000; ++step)
    pool.run(out.size(), [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) out[i] += 1;
    });
  for (int v : out) ASSERT_EQ(v, 2000);
}

}  // namespace
}  // namespace swarmform::core
