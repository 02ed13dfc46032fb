// The deterministic block loop (core/base/parallel_for.h): every index once, block-ordered sums
// bit-identical for any thread count, nested loops and loops from several caller threads at
// once (the helper pool serves one, the others run on threads of their own), many loops in a
// row on the pool.
#include "core/base/parallel_for.h"

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

using namespace shellmaps;

namespace {

// Block-ordered sum of sin(i) over [0, count).
double block_sum(long long count, long long bs, int threads) {
  std::vector<double> part((count + bs - 1) / bs, 0.0);
  parallel_for_blocks(count, bs, threads, [&](long long b, long long s, long long e) {
    double acc = 0;
    for (long long i = s; i < e; ++i) acc += std::sin(0.001 * static_cast<double>(i));
    part[b] = acc;
  });
  double sum = 0;
  for (double p : part) sum += p;
  return sum;
}

}  // namespace

TEST(ParallelFor, EveryIndexOnceAndBitIdenticalSums) {
  for (long long count : {1LL, 7LL, 1000LL, 100003LL})
    for (long long bs : {1LL, 64LL, 4096LL}) {
      const double ref = block_sum(count, bs, 1);
      for (int threads : {2, 3, 8}) {
        std::vector<std::atomic<int>> hits(static_cast<size_t>(count));
        parallel_for_blocks(count, bs, threads, [&](long long, long long s, long long e) {
          for (long long i = s; i < e; ++i) hits[i].fetch_add(1);
        });
        for (long long i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << count << " " << bs << " " << threads;
        EXPECT_EQ(block_sum(count, bs, threads), ref);
      }
    }
}

TEST(ParallelFor, NestedLoopsAndConcurrentCallers) {
  const double ref = block_sum(20000, 100, 1);
  // Nested: each outer block runs an inner loop (the pool is busy with the outer one).
  std::vector<double> inner(8, 0.0);
  parallel_for_blocks(8, 1, 3, [&](long long b, long long, long long) { inner[b] = block_sum(20000, 100, 2); });
  for (double v : inner) EXPECT_EQ(v, ref);
  // Four caller threads at once, each with many loops.
  std::vector<double> got(4, 0.0);
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c)
    callers.emplace_back([&, c] {
      double last = 0;
      for (int rep = 0; rep < 50; ++rep) last = block_sum(20000, 100, 2);
      got[c] = last;
    });
  for (auto& t : callers) t.join();
  for (double v : got) EXPECT_EQ(v, ref);
}

TEST(ParallelFor, ManyShortLoopsInARow) {
  // Loops far shorter than a thread's wake-up: every one completes with every block done.
  long long total = 0;
  for (int rep = 0; rep < 5000; ++rep) {
    std::atomic<long long> sum{0};
    parallel_for_blocks(4, 1, 2, [&](long long b, long long, long long) { sum.fetch_add(b + 1); });
    total += sum.load();
  }
  EXPECT_EQ(total, 5000LL * 10);
}
