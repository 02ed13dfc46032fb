// Tests for core/shell/height_ceiling.h (spec §10): radii, the projection, the active set, the figures.
#include "core/shell/height_ceiling.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>


using namespace shellmaps;

TEST(HeightCeiling, RadiiGrowLinearlyWithTheLayer) {
  const Eigen::VectorXd h = (Eigen::VectorXd(2) << 0.5, 2.0).finished();
  const Eigen::VectorXd c = ceiling_radii(h, 4, 1.5);
  ASSERT_EQ(c.size(), 8);
  for (int l = 1; l <= 4; ++l)
    for (int i = 0; i < 2; ++i) EXPECT_DOUBLE_EQ(c[(l - 1) * 2 + i], 1.5 * h[i] * l / 4.0);
  EXPECT_TRUE(std::isinf(ceiling_radii(h, 1, std::numeric_limits<double>::infinity())[0]));
}

TEST(HeightCeiling, ClampProjectsOntoTheBallAndLeavesInsidePointsAlone) {
  MatrixX3d base(2, 3);
  base << 0, 0, 0, 1, 1, 1;
  MatrixX3d top(2, 3);
  top << 3, 4, 0,      // |r| = 5 > 2: moved to (1.2, 1.6, 0)
      1, 1, 1.5;       // |r| = 0.5 < 2: kept
  const MatrixX3d before = top;
  EXPECT_EQ(clamp_to_ceiling(base, top, Eigen::Vector2d(2, 2)), 1);
  EXPECT_NEAR((top.row(0) - Eigen::RowVector3d(1.2, 1.6, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(top.row(1), before.row(1));
  // Idempotent: a projected point is not moved again beyond rounding.
  const MatrixX3d once = top;
  clamp_to_ceiling(base, top, Eigen::Vector2d(2, 2));
  EXPECT_NEAR((top - once).norm(), 0, 1e-15);
}

TEST(HeightCeiling, ActiveSetHoldsOnlyVerticesOnTheCeilingPushedOutward) {
  MatrixX3d base = MatrixX3d::Zero(3, 3);
  MatrixX3d top(3, 3);
  top << 0, 0, 1,  // on the ceiling, pushed outward: active
      0, 0, 1,     // on the ceiling, pulled inward: free
      0, 0, 0.5;   // inside: free
  Eigen::MatrixXd G(3, 3);
  G << 0.3, 0, -1,  // -G . r = 1 > 0
      0, 0, 1, 0, 0, -1;
  MatrixX3d normal;
  EXPECT_EQ(ceiling_active_set(base, top, G, Eigen::Vector3d(1, 1, 1), normal), 1);
  EXPECT_EQ(normal.row(0), Eigen::RowVector3d(0, 0, 1));
  EXPECT_EQ(normal.row(1).squaredNorm(), 0);
  remove_normal_components(normal, G);
  EXPECT_DOUBLE_EQ(G(0, 2), 0);  // the radial part is gone, the tangential part kept
  EXPECT_DOUBLE_EQ(G(0, 0), 0.3);
  EXPECT_DOUBLE_EQ(G(1, 2), 1);
}

TEST(HeightCeiling, OffsetPerHeightOfTwoLayers) {
  // Two base vertices of a degenerate "mesh" are enough for the figures: layer 1 at 0.3 h and
  // 0.5 h (per layer height h / 2: ratios 0.6 and 1.0), layer 2 at 0.8 h and 0.9 h.
  Shell s;
  s.base_vertices = 2;
  s.layers = 2;
  s.X.resize(6, 3);
  const Eigen::Vector2d h(1.0, 2.0);
  s.X << 0, 0, 0, 5, 0, 0,  //
      0, 0, 0.3, 5, 0, 1.0,  //
      0, 0, 0.8, 5, 0, 1.8;
  const OffsetPerHeight o = offset_per_height(s, h);
  EXPECT_NEAR(o.max, 1.0, 1e-15);
  EXPECT_NEAR(o.mean, 0.5 * (0.8 + 0.9), 1e-15);
}
