// The one thread pool (src/batch/worker_pool.hpp): every index runs once, on the pool's threads
// and the caller (run) or on the started threads alone while the caller watches (run_watched).
#include "batch/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace aif::batch {
namespace {

TEST(WorkerPool, RunTakesEveryIndexOnce) {
  WorkerPool pool(3);
  std::vector<std::atomic<int>> runs(100);
  pool.run(runs.size(), [&](size_t i) { ++runs[i]; });
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i], 1) << i;
}

TEST(WorkerPool, RunRethrowsTheLowestFailingIndexAfterRunningTheRest) {
  WorkerPool pool(2);
  std::atomic<int> ran{0};
  try {
    pool.run(10, [&](size_t i) {
      ++ran;
      if (i == 7 || i == 3) throw std::runtime_error("index " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "index 3");
  }
  EXPECT_EQ(ran, 10);
}

TEST(WorkerPool, RunWatchedRunsOnTheStartedThreadsWhileTheCallerWatches) {
  WorkerPool pool(3);
  ASSERT_EQ(pool.threads(), 3) << pool.refused();
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::atomic<int>> runs(40);
  std::atomic<bool> on_caller{false}, watched{false};
  std::vector<bool> calls;  // watch's argument, call by call (the caller's thread alone)
  pool.run_watched(
      runs.size(),
      [&](size_t i) {
        if (std::this_thread::get_id() == caller) on_caller = true;
        // Index 0 holds its thread until the caller has watched once (10 s at most).
        for (int k = 0; i == 0 && !watched && k < 10000; ++k)
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ++runs[i];
      },
      std::chrono::milliseconds(1), [&](bool finished) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        calls.push_back(finished);
        if (!finished) watched = true;
      });
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i], 1) << i;
  EXPECT_FALSE(on_caller);
  ASSERT_GE(calls.size(), 2u);
  EXPECT_FALSE(calls.front());
  EXPECT_TRUE(calls.back());
  for (size_t k = 0; k + 1 < calls.size(); ++k) EXPECT_FALSE(calls[k]) << k;
}

TEST(WorkerPool, RunWatchedWithNothingToDoReportsTheEndAlone) {
  WorkerPool pool(1);
  std::vector<bool> calls;
  pool.run_watched(0, [](size_t) { FAIL(); }, std::chrono::milliseconds(1),
                   [&](bool finished) { calls.push_back(finished); });
  EXPECT_EQ(calls, std::vector<bool>{true});
}

TEST(WorkerPool, RunWatchedNeedsAStartedThread) {
  WorkerPool pool(1);
  EXPECT_THROW(pool.run_watched(3, [](size_t) {}, std::chrono::milliseconds(1), [](bool) {}),
               std::logic_error);
}

}  // namespace
}  // namespace aif::batch
