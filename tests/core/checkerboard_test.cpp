// Tests of core/mapping/checkerboard.h: the parity of cube (i, j, k) is (i + j + k) mod 2 in closed
// form, one cell step along any axis flips it, two steps keep it, and bad input is refused.
#include "core/mapping/checkerboard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace shellmaps {
namespace {

TEST(Checkerboard, ParityOfCubeIJKIsTheirSumModTwo) {
  const double cell = 0.37;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> frac(0.01, 0.99);
  std::uniform_int_distribution<int> idx(-20, 20);
  for (int n = 0; n < 2000; ++n) {
    const int i = idx(rng), j = idx(rng), k = idx(rng);
    const double p[3] = {(i + frac(rng)) * cell, (j + frac(rng)) * cell, (k + frac(rng)) * cell};
    const int expected = ((i + j + k) % 2 + 2) % 2;
    ASSERT_EQ(checkerboard_parity(p, cell), expected) << i << " " << j << " " << k;
    // One step along an axis flips the colour; two steps keep it.
    for (int axis = 0; axis < 3; ++axis) {
      double q[3] = {p[0], p[1], p[2]};
      q[axis] += cell;
      EXPECT_EQ(checkerboard_parity(q, cell), 1 - expected);
      q[axis] += cell;
      EXPECT_EQ(checkerboard_parity(q, cell), expected);
    }
  }
}

TEST(Checkerboard, ArrayVersionMatchesAndScalesWithTheCell) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  MatrixX3d P(500, 3);
  for (int i = 0; i < P.rows(); ++i) P.row(i) << u(rng), u(rng), u(rng);
  Eigen::VectorXi a, b;
  ASSERT_TRUE(checkerboard(P, 0.5, a).ok());
  ASSERT_TRUE(checkerboard((2.0 * P.array()).matrix(), 1.0, b).ok());  // scale invariance
  EXPECT_EQ(a, b);
  for (int i = 0; i < P.rows(); ++i) EXPECT_EQ(a[i], checkerboard_parity(&P(i, 0), 0.5));
  // Moving the points and the origin together changes nothing (shift by a non-multiple of the cell).
  const Eigen::Vector3d shift(0.13, -0.71, 0.29);
  MatrixX3d Q = P;
  Q.rowwise() += shift.transpose();
  Eigen::VectorXi c;
  ASSERT_TRUE(checkerboard(Q, 0.5, c, shift).ok());
  EXPECT_EQ(a, c);
  // Roughly half of each colour (independent cells).
  EXPECT_GT(a.sum(), 150);
  EXPECT_LT(a.sum(), 350);
}

TEST(Checkerboard, BadInputIsRefused) {
  MatrixX3d P(1, 3);
  P << 0.1, std::nan(""), 0.0;
  Eigen::VectorXi parity;
  ASSERT_TRUE(checkerboard(P, 1.0, parity).ok());
  EXPECT_EQ(parity[0], -1);
  EXPECT_FALSE(checkerboard(P, 0.0, parity).ok());
  EXPECT_FALSE(checkerboard(P, -1.0, parity).ok());
}

}  // namespace
}  // namespace shellmaps
