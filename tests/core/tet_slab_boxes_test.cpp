// Tests of core/geometry/tet_slab_boxes.h: every point of a tet (and of its eps-widened region) lies in
// one of its slab boxes, long thin tets get several boxes that stay inside the tet's padded
// bounding box, and a compact tet gets one.
#include "core/geometry/tet_slab_boxes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace shellmaps {
namespace {

bool in_some_box(const std::vector<SlabBox>& boxes, const double p[3]) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const SlabBox& b) {
    return p[0] >= b.lo[0] && p[0] <= b.hi[0] && p[1] >= b.lo[1] && p[1] <= b.hi[1] && p[2] >= b.lo[2] &&
           p[2] <= b.hi[2];
  });
}

TEST(TetSlabBoxes, CoverTheWidenedTetAndStayInItsBox) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double eps = 1e-9;
  for (int t = 0; t < 200; ++t) {
    double c[12];
    const double stretch = t % 2 ? 20.0 : 1.0;  // every other tet long and thin along a random-ish axis
    for (int k = 0; k < 12; ++k) c[k] = u(rng) * (k % 3 == t % 3 ? stretch : 1.0);
    const std::vector<SlabBox> boxes = slab_boxes(c, eps);
    ASSERT_FALSE(boxes.empty());
    ASSERT_LE(boxes.size(), 16u);
    double lo[3], hi[3], extent = 0;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min({c[a], c[3 + a], c[6 + a], c[9 + a]});
      hi[a] = std::max({c[a], c[3 + a], c[6 + a], c[9 + a]});
      extent = std::max(extent, hi[a] - lo[a]);
    }
    for (const SlabBox& b : boxes)
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(b.lo[a], lo[a] - 8.1 * eps * extent);
        EXPECT_LE(b.hi[a], hi[a] + 8.1 * eps * extent);
      }
    for (int i = 0; i < 200; ++i) {
      double l[4], s = 0;
      for (double& x : l) s += (x = u(rng));
      for (double& x : l) x /= s;
      if (i % 4 == 0) {  // on the boundary, pushed out by eps/2 in one coordinate
        const int j = i / 4 % 4;
        const double moved = l[j] + 0.5 * eps;
        l[j] = -0.5 * eps;
        for (int q = 0; q < 4; ++q)
          if (q != j) l[q] += moved / 3.0;
      }
      double p[3] = {0, 0, 0};
      for (int j = 0; j < 4; ++j)
        for (int a = 0; a < 3; ++a) p[a] += l[j] * c[3 * j + a];
      EXPECT_TRUE(in_some_box(boxes, p)) << "tet " << t << ", point " << i;
    }
  }
  const double regular[12] = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
  EXPECT_EQ(slab_boxes(regular, eps).size(), 1u);
  const double thin[12] = {0, 0, 0, 0.1, 0, 0, 0, 0.1, 0, 0.05, 0.05, 10};
  EXPECT_GT(slab_boxes(thin, eps).size(), 4u);
}

}  // namespace
}  // namespace shellmaps
