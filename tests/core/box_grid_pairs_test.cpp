// Grid broad phase: the pairs of overlapping closed boxes, each once, against an independent
// all-pairs recomputation (random boxes of mixed sizes, boxes that only touch), both one set
// and two; it declines crowded input and leaves the pairs untouched.
#include "core/geometry/box_grid_pairs.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

using namespace shellmaps;
using Pairs = std::vector<std::pair<int, int>>;

namespace {

bool overlap(const std::vector<double>& b, size_t i, size_t j) {
  for (int d = 0; d < 3; ++d)
    if (b[6 * i + d] > b[6 * j + 3 + d] || b[6 * j + d] > b[6 * i + 3 + d]) return false;
  return true;
}

Pairs all_pairs(const std::vector<double>& b, size_t first_b) {
  const size_t n = b.size() / 6;
  Pairs out;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      if (first_b < n && (i < first_b) == (j < first_b)) continue;
      if (!overlap(b, i, j)) continue;
      if (first_b < n)
        out.emplace_back(static_cast<int>(i), static_cast<int>(j - first_b));
      else
        out.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  std::sort(out.begin(), out.end());
  return out;
}

// n boxes in the unit cube: sizes spread over two orders of magnitude; `lattice` snaps the
// corners to multiples of 1/64, so that many boxes meet only in a face, an edge or a corner.
std::vector<double> random_boxes(size_t n, unsigned seed, bool lattice) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> b;
  for (size_t i = 0; i < n; ++i) {
    const double size = 0.002 * std::pow(100.0, u(rng));
    for (int d = 0; d < 3; ++d) b.push_back(u(rng));
    for (int d = 0; d < 3; ++d) b.push_back(b[6 * i + d] + size * u(rng));
    if (lattice)
      for (int c = 0; c < 6; ++c) b[6 * i + c] = std::round(b[6 * i + c] * 64) / 64;
  }
  return b;
}

Pairs grid(const std::vector<double>& b, size_t first_b, int threads) {
  Pairs p;
  EXPECT_TRUE(box_grid_pairs(b, first_b, threads, p));
  std::sort(p.begin(), p.end());
  EXPECT_TRUE(std::adjacent_find(p.begin(), p.end()) == p.end()) << "a pair found twice";
  return p;
}

}  // namespace

TEST(BoxGridPairs, OneSetAgreesWithAllPairs) {
  for (bool lattice : {false, true}) {
    const std::vector<double> b = random_boxes(1500, lattice ? 3 : 4, lattice);
    const Pairs expected = all_pairs(b, b.size() / 6);
    ASSERT_GT(expected.size(), 200u);
    EXPECT_EQ(grid(b, b.size() / 6, 1), expected);
    EXPECT_EQ(grid(b, b.size() / 6, 2), expected);
  }
}

TEST(BoxGridPairs, TwoSetsAgreeWithAllPairs) {
  for (bool lattice : {false, true}) {
    const std::vector<double> b = random_boxes(1500, lattice ? 5 : 6, lattice);
    const Pairs expected = all_pairs(b, 600);
    ASSERT_GT(expected.size(), 100u);
    EXPECT_EQ(grid(b, 600, 2), expected);
  }
}

TEST(BoxGridPairs, BoxesThatOnlyTouchArePairs) {
  // Unit cubes on a 3 x 3 x 3 lattice: every two that share a face, an edge or a corner.
  std::vector<double> b;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 3; ++z) b.insert(b.end(), {double(x), double(y), double(z), x + 1.0, y + 1.0, z + 1.0});
  const Pairs p = grid(b, b.size() / 6, 2);
  EXPECT_EQ(p, all_pairs(b, b.size() / 6));
  // Pairs of lattice cells at Chebyshev distance 1: (sum over axes) = (27 * 26 - ...) counted directly.
  int expected = 0;
  for (int i = 0; i < 27; ++i)
    for (int j = i + 1; j < 27; ++j)
      expected += std::abs(i / 9 - j / 9) <= 1 && std::abs(i / 3 % 3 - j / 3 % 3) <= 1 && std::abs(i % 3 - j % 3) <= 1;
  EXPECT_EQ(static_cast<int>(p.size()), expected);
}

TEST(BoxGridPairs, DeclinesCrowdedBoxesAndLeavesThePairs) {
  std::vector<double> b;
  for (int i = 0; i < 3000; ++i) b.insert(b.end(), {0, 0, 0, 1, 1, 1});  // all in one cell
  Pairs p{{7, 8}};
  EXPECT_FALSE(box_grid_pairs(b, b.size() / 6, 2, p));
  EXPECT_EQ(p, (Pairs{{7, 8}}));
  b = {0, 0, 0, 1, 1, std::nan("")};
  b.insert(b.end(), {0, 0, 0, 1, 1, 1});
  EXPECT_FALSE(box_grid_pairs(b, 2, 2, p));
}
