// The worker pool: every task runs once, and a task that throws reaches the caller.
#include "WorkerPool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <new>
#include <thread>
#include <vector>

using namespace slicecast;

TEST(WorkerPool, RunsEveryTaskOnce)
{
  WorkerPool pool;
  pool.SetThreadCount(3);
  std::vector<std::atomic<int>> runs(50);
  pool.Run(50, [&](int index, int) { ++runs[index]; });
  for (const std::atomic<int>& r : runs)
    EXPECT_EQ(r.load(), 1);
}

// An allocation that fails in a worker (or on the calling thread) is rethrown by Run once
// every started task has finished, instead of terminating the process; the tasks not yet
// started are skipped, and the pool runs the next batch as usual.
TEST(WorkerPool, RethrowsATasksExceptionOnTheCaller)
{
  for (int threads : { 1, 3 })
  {
    WorkerPool pool;
    pool.SetThreadCount(threads);
    std::atomic<int> ran{ 0 };
    EXPECT_THROW(pool.Run(200,
                   [&](int index, int) {
                     ++ran;
                     if (index == 5)
                       throw std::bad_alloc();
                     // Each other task takes a while, so that the pool stops long before the
                     // last one starts (with trivial tasks, 3 threads on 2 cores once ran all
                     // 200 before the failure was seen).
                     std::this_thread::sleep_for(std::chrono::milliseconds(1));
                   }),
      std::bad_alloc)
      << threads << " threads";
    EXPECT_LT(ran.load(), 200) << threads << " threads";
    std::atomic<int> again{ 0 };
    pool.Run(20, [&](int, int) { ++again; });
    EXPECT_EQ(again.load(), 20) << threads << " threads";
  }
}
