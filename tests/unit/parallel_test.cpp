// parallelFor (the loaders' one place for threads) and PhaseTimes (--timings).
#include "lightpack/error.hpp"
#include "lightpack/parallel.hpp"
#include "lightpack/timings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <set>
#include <thread>

namespace lightpack {
namespace {

TEST(Parallel, RunsEveryIndexOnce) {
  std::vector<std::atomic<int>> runs(1000);
  parallelFor(runs.size(), [&](std::size_t i) { runs[i]++; });
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].load(), 1) << i;
  parallelFor(0, [](std::size_t) { FAIL() << "no work for an empty range"; });
}

TEST(Parallel, UsesSeveralThreadsAndTheCountItIsGiven) {
  setenv("LIGHTPACK_THREADS", "3", 1);
  EXPECT_EQ(workerCount(), 3);
  // The first three items wait for each other: a thread held by one cannot take another, so
  // they meet only if three threads run them (else the wait times out after 10 s).
  std::mutex lock;
  std::condition_variable met;
  std::set<std::thread::id> threads;
  int arrived = 0;
  parallelFor(64, [&](std::size_t i) {
    std::unique_lock guard(lock);
    threads.insert(std::this_thread::get_id());
    if (i >= 3) return;
    ++arrived;
    met.notify_all();
    met.wait_for(guard, std::chrono::seconds(10), [&] { return arrived == 3; });
  });
  EXPECT_EQ(arrived, 3);
  EXPECT_EQ(threads.size(), 3u);
  setenv("LIGHTPACK_THREADS", "1", 1);
  threads.clear();
  parallelFor(8, [&](std::size_t) { threads.insert(std::this_thread::get_id()); });
  EXPECT_EQ(threads.size(), 1u);
  EXPECT_EQ(*threads.begin(), std::this_thread::get_id()) << "one thread: the caller's";
  setenv("LIGHTPACK_THREADS", "none", 1);
  EXPECT_EQ(workerCount(), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())))
      << "a value that is not a count falls back to the hardware's";
  unsetenv("LIGHTPACK_THREADS");
}

TEST(Parallel, RethrowsTheLowestFailingIndexAfterAllRan) {
  for (const char* threads : {"1", "4"}) {
    setenv("LIGHTPACK_THREADS", threads, 1);
    std::atomic<int> ran{0};
    try {
      parallelFor(50, [&](std::size_t i) {
        ++ran;
        if (i == 7 || i == 31) throw Error("index " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "index 7") << threads << " threads";
    }
    EXPECT_EQ(ran.load(), 50) << "the other work still runs";
  }
  unsetenv("LIGHTPACK_THREADS");
}

TEST(PhaseTimes, AddsByPhaseInTheOrderFirstRun) {
  PhaseTimes times;
  times.add("parse", 2);
  times.add("decode", 5);
  times.add("parse", 1.5);
  ASSERT_EQ(times.phases().size(), 2u);
  EXPECT_EQ(times.phases()[0].phase, "parse");
  EXPECT_DOUBLE_EQ(times.of("parse"), 3.5);
  EXPECT_DOUBLE_EQ(times.of("decode"), 5);
  EXPECT_DOUBLE_EQ(times.of("upload"), 0);
  EXPECT_DOUBLE_EQ(times.total(), 8.5);
  {
    const PhaseTimer timer(&times, "sleep");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GE(times.of("sleep"), 4.0);
  { const PhaseTimer nothing(nullptr, "ignored"); }
  EXPECT_EQ(times.phases().size(), 3u);
}

}  // namespace
}  // namespace lightpack
