// parallel_for on the kept workers (physics/worker_pool.h): every index
// handled once, in the chunks that make results independent of the thread
// count (and parallel_for_dynamic's runs), from one caller or from two at once (one of which then runs on
// threads of its own), and many regions in a row.
#include "physics/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace brownout::physics {
namespace {

// Marks each index with the chunk's first index: the same chunks as the
// arithmetic says, on any path.
std::vector<int> chunks_seen(size_t n, unsigned threads) {
  std::vector<int> first(n, -1);
  parallel_for(n, threads, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) first[i] = int(begin);
  }, 1);
  return first;
}

TEST(ParallelFor, EveryIndexOnceInFixedChunks) {
  for (unsigned threads : {1u, 2u, 3u, 8u})
    for (size_t n : {size_t(1), size_t(2), size_t(7), size_t(1000)}) {
      const std::vector<int> first = chunks_seen(n, threads);
      const unsigned used = unsigned(std::min<size_t>(threads, n));
      const size_t chunk = (n + used - 1) / used;
      for (size_t i = 0; i < n; ++i) EXPECT_EQ(first[i], int(i / chunk * chunk)) << n << " " << threads;
    }
}

// parallel_for_dynamic: every index exactly once, in runs of `grain`
// starting at multiples of it, each run on a thread index below the count
// asked for (more threads than cores too: the spawned-thread path).
TEST(ParallelForDynamic, EveryIndexOnceInRunsOfTheGrainOnThreadsBelowTheCount) {
  for (unsigned threads : {1u, 2u, 5u})
    for (size_t grain : {size_t(1), size_t(3), size_t(64)})
      for (size_t n : {size_t(0), size_t(1), size_t(10), size_t(1001)}) {
        std::vector<std::atomic<int>> seen(n);
        std::atomic<bool> bad_run{false}, bad_thread{false};
        parallel_for_dynamic(n, threads, grain, [&](unsigned thread, size_t begin, size_t end) {
          if (begin % grain != 0 || end - begin > grain || end > n || begin >= end) bad_run = true;
          if (thread >= threads) bad_thread = true;
          for (size_t i = begin; i < end; ++i) seen[i]++;
        });
        for (size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i].load(), 1) << i << " of " << n;
        EXPECT_FALSE(bad_run) << n << " " << grain << " " << threads;
        EXPECT_FALSE(bad_thread) << n << " " << grain << " " << threads;
      }
}

TEST(ParallelFor, ManyRegionsInARowAndFromTwoCallersAtOnce) {
  std::atomic<long> sum{0};
  auto many = [&] {
    for (int r = 0; r < 2000; ++r)
      parallel_for(64, 2, [&](size_t begin, size_t end) {
        long s = 0;
        for (size_t i = begin; i < end; ++i) s += long(i);
        sum += s;
      }, 1);
  };
  many();
  EXPECT_EQ(sum.load(), 2000L * 63 * 64 / 2);
  sum = 0;
  std::thread a(many), b(many);
  a.join();
  b.join();
  EXPECT_EQ(sum.load(), 2L * 2000 * 63 * 64 / 2);
}

// On a machine of two cores or more a region of two tasks runs on the kept
// workers (the other tests would pass on spawned threads alone).
TEST(ParallelFor, ARegionOfTwoRunsOnTheKeptWorkers) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one core";
  const size_t before = regions_run_on_workers();
  std::vector<int> seen(2, 0);
  parallel_for(2, 2, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) seen[i] = 1;
  }, 1);
  EXPECT_EQ(regions_run_on_workers(), before + 1);
  EXPECT_EQ(seen, std::vector<int>({1, 1}));
}

// An exception from either chunk reaches the caller once both are done,
// and the workers go on serving regions.
TEST(ParallelFor, AnExceptionInAChunkReachesTheCallerAndThePoolGoesOn) {
  for (size_t throwing : {size_t(0), size_t(1)}) {
    std::atomic<int> done{0};
    EXPECT_THROW(parallel_for(2, 2, [&](size_t begin, size_t) {
      if (begin == throwing) throw std::runtime_error("chunk");
      ++done;
    }, 1), std::runtime_error);
    EXPECT_EQ(done.load(), 1);
    std::atomic<int> count{0};
    parallel_for(100, 2, [&](size_t b, size_t e) { count += int(e - b); }, 1);
    EXPECT_EQ(count.load(), 100);
  }
}

// A region inside a region's task runs too (on threads of its own).
TEST(ParallelFor, ARegionInsideARegion) {
  std::atomic<int> count{0};
  parallel_for(2, 2, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
      parallel_for(10, 2, [&](size_t b, size_t e) { count += int(e - b); }, 1);
  }, 1);
  EXPECT_EQ(count.load(), 20);
}

}  // namespace
}  // namespace brownout::physics
