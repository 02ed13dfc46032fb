// The fixed grid's pairs against an independent all-pairs recomputation: random boxes of mixed
// sizes, boxes that only touch, query boxes outside the grid; sorted, each once, the same for
// any thread count.
#include "core/geometry/fixed_box_grid.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

using namespace shellmaps;
using Pairs = std::vector<std::pair<int, int>>;

namespace {

std::vector<double> random_boxes(int count, double span, std::mt19937& rng) {
  std::uniform_real_distribution<double> at(-span, span), size(0.0, 1.0);
  std::vector<double> b;
  for (int i = 0; i < count; ++i) {
    const double s = i % 17 == 0 ? 4.0 * size(rng) : 0.3 * size(rng);  // a few large ones
    for (int d = 0; d < 3; ++d) b.push_back(at(rng));
    for (int d = 0; d < 3; ++d) b.push_back(b[b.size() - 3] + s);
  }
  return b;
}

Pairs all_pairs(const std::vector<double>& q, const std::vector<double>& g) {
  Pairs p;
  for (size_t i = 0; i < q.size() / 6; ++i)
    for (size_t j = 0; j < g.size() / 6; ++j) {
      bool hit = true;
      for (int d = 0; d < 3; ++d) hit = hit && q[6 * i + d] <= g[6 * j + 3 + d] && g[6 * j + d] <= q[6 * i + 3 + d];
      if (hit) p.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  return p;
}

TEST(FixedBoxGrid, PairsAreTheOverlappingOnesSortedAndOnce) {
  std::mt19937 rng(3);
  const std::vector<double> fixed = random_boxes(700, 5.0, rng);
  std::vector<double> query = random_boxes(900, 7.0, rng);  // some outside the grid's extent
  // A box that only touches fixed box 0 on a face, and one far outside everything.
  query.insert(query.end(), {fixed[3], fixed[1], fixed[2], fixed[3] + 1, fixed[4], fixed[5]});
  query.insert(query.end(), {100, 100, 100, 101, 101, 101});
  FixedBoxGrid grid;
  EXPECT_FALSE(grid.built());
  build_fixed_box_grid(fixed, grid);
  ASSERT_TRUE(grid.built());
  const Pairs expected = all_pairs(query, fixed);  // (i, j) in ascending order
  EXPECT_GT(expected.size(), 300u);  // enough overlaps to mean something
  for (int threads : {1, 2, 3}) EXPECT_EQ(fixed_box_grid_pairs(grid, query, threads), expected) << threads;
  const Pairs touching = fixed_box_grid_pairs(grid, {fixed[3], fixed[1], fixed[2], fixed[3] + 1, fixed[4], fixed[5]}, 1);
  EXPECT_NE(std::find(touching.begin(), touching.end(), std::make_pair(0, 0)), touching.end());
}

}  // namespace
