// Morton codes (core/base/morton_code.h): every bit of x, y, z lands on bit 3 i + axis
// (recomputed bit by bit), bits above 21 are dropped, and the code orders a 2x2x2 block
// z-major as the Z curve does.
#include "core/base/morton_code.h"

#include <random>

#include <gtest/gtest.h>

using namespace shellmaps;

TEST(MortonCode, InterleavesTheBitsOfTheThreeAxes) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 1000; ++trial) {
    const std::uint64_t x = rng() & 0x1fffff, y = rng() & 0x1fffff, z = rng() & 0x1fffff;
    std::uint64_t expect = 0;
    for (int i = 0; i < 21; ++i)
      expect |= ((x >> i) & 1) << (3 * i) | ((y >> i) & 1) << (3 * i + 1) | ((z >> i) & 1) << (3 * i + 2);
    EXPECT_EQ(morton3(x, y, z), expect);
  }
}

TEST(MortonCode, DropsBitsAbove21AndOrdersABlockAlongTheZCurve) {
  EXPECT_EQ(morton3(1ULL << 21, 1ULL << 22, 1ULL << 40), 0u);
  for (std::uint64_t c = 0; c < 8; ++c) EXPECT_EQ(morton3(c & 1, (c >> 1) & 1, (c >> 2) & 1), c);
}
