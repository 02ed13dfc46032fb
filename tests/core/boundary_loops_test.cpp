// Boundary loops (core/mesh/boundary_loops.h): closed-form counts on small edge graphs (a
// triangle, two squares in two components, a bow tie pinched at one vertex, an open chain),
// independent of the order the edges come in.
#include "core/mesh/boundary_loops.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

using namespace shellmaps;

namespace {

using Edges = std::vector<std::array<int, 2>>;

int loops(int n, const Edges& e, const std::vector<int>& comp, std::vector<int>& per) {
  per.assign(comp.empty() ? 1 : std::max(1, *std::max_element(comp.begin(), comp.end()) + 1), 0);
  return count_boundary_loops(n, e, comp, per);
}

}  // namespace

TEST(BoundaryLoops, CountsClosedFormCases) {
  std::vector<int> per;
  EXPECT_EQ(loops(3, {}, {0, 0, 0}, per), 0);
  EXPECT_EQ(loops(3, {{0, 1}, {1, 2}, {2, 0}}, {0, 0, 0}, per), 1);
  EXPECT_EQ(per, std::vector<int>{1});
  // Two squares, one per component.
  const Edges squares{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  EXPECT_EQ(loops(8, squares, {0, 0, 0, 0, 1, 1, 1, 1}, per), 2);
  EXPECT_EQ(per, (std::vector<int>{1, 1}));
  // A bow tie: two triangles' boundaries pinched at vertex 0 count as two loops.
  EXPECT_EQ(loops(5, {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {3, 4}, {4, 0}}, {0, 0, 0, 0, 0}, per), 2);
  // An open chain (odd-degree ends, only in non-manifold meshes) counts as one loop.
  EXPECT_EQ(loops(4, {{0, 1}, {1, 2}, {2, 3}}, {0, 0, 0, 0}, per), 1);
  // A vertex in no component adds to the total only.
  EXPECT_EQ(loops(3, {{0, 1}, {1, 2}, {2, 0}}, {-1, -1, -1}, per), 1);
  EXPECT_EQ(per, std::vector<int>{0});
}

TEST(BoundaryLoops, TheEdgeOrderDoesNotChangeTheCount) {
  Edges e;
  const int rings = 5, len = 7;
  for (int r = 0; r < rings; ++r)
    for (int i = 0; i < len; ++i) e.push_back({r * len + i, r * len + (i + 1) % len});
  std::vector<int> comp(rings * len, 0), per;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    std::shuffle(e.begin(), e.end(), rng);
    for (auto& x : e)
      if (rng() % 2) std::swap(x[0], x[1]);
    EXPECT_EQ(loops(rings * len, e, comp, per), rings);
  }
}
