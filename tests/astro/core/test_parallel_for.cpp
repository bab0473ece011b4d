// parallel_for (astro/core/parallel_for.hpp): every index once, results per index, the first exception rethrown,
// nested and concurrent calls (the helper busy) run on the caller, and a thread_local cache of the helper survives
// from one call to the next (the reason the helper is persistent).
#include "astro/core/parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace dragfleet::astro {
namespace {

TEST(ParallelFor, RunsEveryIndexOnceWithResultsPerIndex) {
  for (std::size_t n : {0u, 1u, 2u, 3u, 17u, 1000u}) {
    std::vector<int> hits(n, 0);
    std::vector<double> out(n, 0.0);
    parallel_for(n, [&](std::size_t i) {
      ++hits[i];
      out[i] = 0.5 * static_cast<double>(i);
    });
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(hits[i], 1) << "n = " << n << ", i = " << i;
      EXPECT_EQ(out[i], 0.5 * static_cast<double>(i));
    }
  }
}

TEST(ParallelFor, UsesTwoThreadsWhenTheMachineHasThem) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one core";
  // Each index waits until the other thread has taken one, so a single thread would never finish the first index
  // - bounded so that a failure is a failed expectation, not a hang.
  std::atomic<int> started{0};
  std::set<std::thread::id> ids;
  std::mutex m;
  bool both = false;
  for (int attempt = 0; attempt < 50 && !both; ++attempt) {
    started = 0;
    ids.clear();
    parallel_for(2, [&](std::size_t) {
      ++started;
      for (int k = 0; k < 2000000 && started.load() < 2; ++k) std::this_thread::yield();
      std::lock_guard<std::mutex> lock(m);
      ids.insert(std::this_thread::get_id());
    });
    both = ids.size() == 2;
  }
  EXPECT_TRUE(both);
}

TEST(ParallelFor, RethrowsTheFirstExceptionAfterEveryIndexRan) {
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for(100,
                            [&](std::size_t i) {
                              ++ran;
                              if (i % 10 == 3) throw std::runtime_error("index " + std::to_string(i));
                            }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 100);
  // The helper is free again afterwards.
  std::vector<int> out(64, 0);
  parallel_for(out.size(), [&](std::size_t i) { out[i] = static_cast<int>(i); });
  EXPECT_EQ(std::accumulate(out.begin(), out.end(), 0), 63 * 64 / 2);
}

TEST(ParallelFor, NestedAndConcurrentCallsComplete) {
  std::vector<std::vector<int>> out(8, std::vector<int>(50, 0));
  parallel_for(out.size(), [&](std::size_t i) {
    parallel_for(out[i].size(), [&](std::size_t j) { out[i][j] = static_cast<int>(i * 100 + j); });
  });
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (std::size_t j = 0; j < out[i].size(); ++j) ASSERT_EQ(out[i][j], static_cast<int>(i * 100 + j));
  }
  // Four threads calling at once (dragfleetd's job workers): one of them gets the helper, the others run alone.
  std::vector<std::thread> callers;
  std::vector<long> sums(4, 0);
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&sums, c] {
      for (int round = 0; round < 200; ++round) {
        std::vector<long> v(97, 0);
        parallel_for(v.size(), [&](std::size_t i) { v[i] = static_cast<long>(i) + c; });
        sums[c] += std::accumulate(v.begin(), v.end(), 0L);
      }
    });
  }
  for (auto& t : callers) t.join();
  for (int c = 0; c < 4; ++c) EXPECT_EQ(sums[c], 200L * (96L * 97L / 2 + 97L * c));
}

TEST(ParallelFor, TheHelpersThreadLocalStateSurvivesBetweenCalls) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one core";
  // Thread ids of the threads that ran an index, over many calls: with a persistent helper there are at most two
  // (the caller and the helper), however many calls are made.
  std::set<std::thread::id> ids;
  std::mutex m;
  for (int call = 0; call < 200; ++call) {
    parallel_for(8, [&](std::size_t) {
      std::lock_guard<std::mutex> lock(m);
      ids.insert(std::this_thread::get_id());
    });
  }
  EXPECT_LE(ids.size(), 2u);
  EXPECT_GE(ids.size(), 1u);
}

}  // namespace
}  // namespace dragfleet::astro
