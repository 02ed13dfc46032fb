// Tests of core/base/radix_sort.h: the order of std::stable_sort by the high 32 bits, on random keys
// (many ties, full 32-bit range, one key for all), empty and one-element arrays, on 1-3 threads.
#include "core/base/radix_sort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace shellmaps {
namespace {

void expect_stable_order(const std::vector<std::uint64_t>& v) {
  std::vector<std::uint64_t> expected = v;
  std::stable_sort(expected.begin(), expected.end(),
                   [](std::uint64_t a, std::uint64_t b) { return (a >> 32) < (b >> 32); });
  for (int threads : {1, 2, 3}) {
    std::vector<std::uint64_t> sorted = v;
    radix_sort_by_high32(sorted, threads);
    EXPECT_EQ(sorted, expected) << threads << " thread(s)";
  }
}

TEST(RadixSort, MatchesAStableSortByTheHighBits) {
  std::mt19937_64 rng(11);
  for (std::uint64_t key_range : {std::uint64_t(7), std::uint64_t(5000), std::uint64_t(0xffffffff)}) {
    std::uniform_int_distribution<std::uint64_t> key(0, key_range);
    std::vector<std::uint64_t> v(300000);  // several blocks
    for (size_t i = 0; i < v.size(); ++i) v[i] = key(rng) << 32 | (rng() & 0xffffffffULL);
    expect_stable_order(v);
  }
  std::vector<std::uint64_t> same(1000);
  for (size_t i = 0; i < same.size(); ++i) same[i] = std::uint64_t(0xabcdef12) << 32 | (999 - i);
  expect_stable_order(same);
  expect_stable_order({});
  expect_stable_order({std::uint64_t(5) << 32 | 3});
}

}  // namespace
}  // namespace shellmaps
