// core/thread_pool.h: every task runs exactly once whatever the thread count, worker ids stay in
// range, a job inside a task runs on that thread alone, errors come back to the caller, and the
// progress reports end at (total, total).
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/thread_pool.h"

using namespace cglab;

TEST(ThreadPool, HardwareThreadsIsAtLeastOne) { EXPECT_GE(hardware_threads(), 1); }

TEST(ThreadPool, EveryTaskRunsOnceOnAnyThreadCount) {
  for (const int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (const int tasks : {1, 2, 7, 1000}) {
      std::vector<std::atomic<int>> seen(static_cast<std::size_t>(tasks));
      pool.run(static_cast<std::size_t>(tasks), [&](std::size_t t) { ++seen[t]; });
      for (int t = 0; t < tasks; ++t)
        ASSERT_EQ(seen[static_cast<std::size_t>(t)].load(), 1) << threads << " threads, task " << t;
    }
  }
}

TEST(ThreadPool, WorkersStayWithinTheThreadsAsked) {
  ThreadPool pool(4);
  for (const int threads : {1, 2, 4}) {
    std::mutex mutex;
    std::set<int> workers;
    std::set<std::thread::id> ids;
    pool.for_each(
        200,
        [&](int, int worker) {
          std::this_thread::yield();
          std::lock_guard lock(mutex);
          workers.insert(worker);
          ids.insert(std::this_thread::get_id());
        },
        {}, threads);
    EXPECT_LE(static_cast<int>(ids.size()), threads);
    for (const int w : workers) {
      EXPECT_GE(w, 0);
      EXPECT_LT(w, threads);
    }
  }
}

// run() with a thread limit, as a lab whose update runs on fewer threads than the shared pool
// holds draws with them (the particles lab's colours and splat bands).
TEST(ThreadPool, RunStaysWithinTheThreadsAsked) {
  ThreadPool pool(4);
  for (const int threads : {1, 2}) {
    std::mutex mutex;
    std::set<std::thread::id> ids;
    pool.run(
        200,
        [&](std::size_t) {
          std::this_thread::yield();
          std::lock_guard lock(mutex);
          ids.insert(std::this_thread::get_id());
        },
        threads);
    EXPECT_LE(static_cast<int>(ids.size()), threads);
    if (threads == 1) {
      EXPECT_EQ(*ids.begin(), std::this_thread::get_id()) << "one thread: the caller's";
    }
  }
}

TEST(ThreadPool, NestedJobRunsOnItsThreadAsWorkerZero) {
  ThreadPool pool(3);
  std::atomic<int> inner_total{0}, wrong{0};
  pool.for_each(6, [&](int, int) {
    const auto outer_thread = std::this_thread::get_id();
    pool.for_each(5, [&](int, int worker) {
      if (worker != 0 || std::this_thread::get_id() != outer_thread) ++wrong;
      ++inner_total;
    });
  });
  EXPECT_EQ(inner_total.load(), 30);
  EXPECT_EQ(wrong.load(), 0);
}

TEST(ThreadPool, ErrorReachesTheCallerAndThePoolStaysUsable) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.for_each(100,
                             [](int t, int) {
                               if (t == 17) throw std::runtime_error("tile 17");
                             }),
               std::runtime_error);
  std::atomic<int> count{0};
  pool.for_each(100, [&](int, int) { ++count; });
  EXPECT_EQ(count.load(), 100);
}

TEST(ThreadPool, ProgressIsMonotonicAndEndsAtTheTotal) {
  for (const int threads : {1, 2}) {
    ThreadPool pool(threads);
    std::vector<std::pair<int, int>> reports;
    std::atomic<int> count{0};
    pool.for_each(
        40, [&](int, int) { ++count; }, [&](int done, int total) { reports.emplace_back(done, total); });
    EXPECT_EQ(count.load(), 40);
    ASSERT_FALSE(reports.empty());
    EXPECT_EQ(reports.back(), std::make_pair(40, 40));
    for (std::size_t k = 1; k < reports.size(); ++k) EXPECT_LE(reports[k - 1].first, reports[k].first);
  }
}

TEST(ThreadPool, GrowAddsThreads) {
  ThreadPool pool(1);
  pool.grow(3);
  EXPECT_EQ(pool.size(), 3);
  pool.grow(2);  // never shrinks
  EXPECT_EQ(pool.size(), 3);
}
