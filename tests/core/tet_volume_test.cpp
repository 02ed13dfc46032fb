// The signed tet volume (core/geometry/tet_volume.h) against closed forms and Eigen's determinant.
#include "core/geometry/tet_volume.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace shellmaps;

TEST(TetVolume, SixTimesTheVolumeIsTheDeterminantOfTheEdgesAndFlipsWithOrientation) {
  // The unit corner tet: 6 V = 1; a scaled, translated copy: 6 V = sx sy sz; swapping two
  // corners negates it; a random tet agrees with the 3x3 determinant of its edges.
  const double o[3] = {0, 0, 0}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
  EXPECT_EQ(tet_volume6(o, x, y, z), 1.0);
  EXPECT_EQ(tet_volume6(o, y, x, z), -1.0);
  const double a[3] = {5, -3, 2}, b[3] = {7, -3, 2}, c[3] = {5, 1, 2}, d[3] = {5, -3, 2.5};
  EXPECT_EQ(tet_volume6(a, b, c, d), 2.0 * 4.0 * 0.5);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  double q[12];
  for (double& v : q) v = u(rng);
  Eigen::Matrix3d E;
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) E(k, j) = q[3 * (j + 1) + k] - q[k];
  EXPECT_NEAR(tet_volume6(q, q + 3, q + 6, q + 9), E.determinant(), 1e-14);
  EXPECT_NEAR(tet_volume6(q + 3, q, q + 6, q + 9), -E.determinant(), 1e-14);
}

TEST(TetVolume, Det3ExpandsAlongTheFirstRow) {
  const double diag[9] = {2, 0, 0, 0, 3, 0, 0, 0, 4};
  EXPECT_EQ(det3(diag), 24.0);
  const double m[9] = {1, 2, 3, 0, 1, 4, 5, 6, 0};  // det = 1 (a classic integer example)
  EXPECT_EQ(det3(m), 1.0);
  const double swapped[9] = {0, 1, 4, 1, 2, 3, 5, 6, 0};
  EXPECT_EQ(det3(swapped), -1.0);
}
