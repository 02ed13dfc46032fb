// Barycentric coordinates in one tet (core/geometry/tet_barycentric.h): both ways of computing
// them reproduce the point and sum to one, agree with each other and with a 4x4 solve done
// here, do not depend on the orientation, and refuse a flat tet.
#include "core/geometry/tet_barycentric.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace shellmaps;

namespace {

Eigen::Vector4d solve_4x4(const double c[12], const double p[3]) {
  Eigen::Matrix4d A;
  for (int j = 0; j < 4; ++j) {
    for (int k = 0; k < 3; ++k) A(k, j) = c[3 * j + k];
    A(3, j) = 1.0;
  }
  return A.partialPivLu().solve(Eigen::Vector4d(p[0], p[1], p[2], 1.0));
}

}  // namespace

TEST(TetBarycentric, BothWaysReproduceThePointAndAgreeWithASolve) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    double c[12], p[3];
    for (double& x : c) x = u(rng);
    for (double& x : p) x = 0.5 * u(rng);
    double a[4], b[4];
    TetInverse d;
    if (!tet_barycentric(c, p, a) || !tet_inverse(c, d)) continue;
    ++tested;
    const double m = barycentric_min(d.inv, d.origin, p, b);
    const Eigen::Vector4d ref = solve_4x4(c, p);
    double sum = 0, mn = b[0];
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(a[j], ref[j], 1e-8 * (1 + std::abs(ref[j])));
      EXPECT_NEAR(b[j], ref[j], 1e-8 * (1 + std::abs(ref[j])));
      sum += a[j];
      mn = std::min(mn, b[j]);
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_EQ(m, mn);
    for (int k = 0; k < 3; ++k) {
      double q = 0;
      for (int j = 0; j < 4; ++j) q += a[j] * c[3 * j + k];
      EXPECT_NEAR(q, p[k], 1e-9);
    }
  }
  EXPECT_GT(tested, 190);
}

TEST(TetBarycentric, MirroringTheTetKeepsTheCoordinates) {
  const double c[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double mirrored[12] = {0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1};  // corners 1 and 2 swapped
  const double p[3] = {0.1, 0.2, 0.3};
  double a[4], b[4];
  ASSERT_TRUE(tet_barycentric(c, p, a));
  ASSERT_TRUE(tet_barycentric(mirrored, p, b));
  EXPECT_NEAR(a[0], 0.4, 1e-15);  // the unit corner tet: lambda = (1 - x - y - z, x, y, z)
  EXPECT_NEAR(a[1], b[2], 1e-15);
  EXPECT_NEAR(a[2], b[1], 1e-15);
  EXPECT_NEAR(a[3], b[3], 1e-15);
}

TEST(TetBarycentric, AFlatTetIsRefused) {
  const double flat[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};  // four corners in z = 0
  const double p[3] = {0.2, 0.2, 0};
  double l[4];
  TetInverse d;
  EXPECT_FALSE(tet_barycentric(flat, p, l));
  EXPECT_FALSE(tet_inverse(flat, d));
}

TEST(TetBarycentric, TetCornersGathersThePoints) {
  MatrixX3d X(5, 3);
  for (int i = 0; i < 5; ++i) X.row(i) << i, 10 * i, 100 * i;
  MatrixX4i T(2, 4);
  T << 0, 1, 2, 3, 4, 3, 2, 1;
  const MatrixX12d C = tet_corners(X, T);
  for (int t = 0; t < 2; ++t)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(C(t, 3 * j + k), X(T(t, j), k));
}
