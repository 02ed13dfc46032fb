// The 3x3 SVD (core/geometry/svd_3x3.h): reconstruction, orthogonality, order, agreement with
// Eigen's JacobiSVD, relative accuracy of tiny singular values, rank-deficient and extreme inputs.
#include "core/geometry/svd_3x3.h"

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace shellmaps;

namespace {

// Checks A = U diag(s) V^T, U and V orthogonal, s sorted and >= 0, within tol relative to |A|.
void expect_decomposition(const Eigen::Matrix3d& A, double tol) {
  Eigen::Matrix3d U, V;
  Eigen::Vector3d s;
  svd_3x3(A, U, s, V);
  const double scale = std::max(A.norm(), 1e-300);
  EXPECT_LE((U * s.asDiagonal() * V.transpose() - A).norm(), tol * scale) << A;
  EXPECT_LE((U.transpose() * U - Eigen::Matrix3d::Identity()).norm(), tol) << A;
  EXPECT_LE((V.transpose() * V - Eigen::Matrix3d::Identity()).norm(), tol) << A;
  EXPECT_GE(s[0], s[1]);
  EXPECT_GE(s[1], s[2]);
  EXPECT_GE(s[2], 0.0);
  const Eigen::JacobiSVD<Eigen::Matrix3d> ref(A);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[i], ref.singularValues()[i], tol * scale) << A;
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

}  // namespace

TEST(Svd3x3, RandomMatricesAreDecomposedAsJacobiSvdDoes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Matrix3d A;
    for (int i = 0; i < 9; ++i) A(i / 3, i % 3) = u(rng);
    expect_decomposition(A, 1e-14);
  }
}

TEST(Svd3x3, KnownSingularValuesUnderRotationsAndReflections) {
  // A = R1 diag(d) R2 with rotations R1, R2 (and a reflection): s = sorted |d|, also for
  // repeated values (near-rigid tets, the barrier's common case) and graded ones.
  std::mt19937 rng(11);
  const Eigen::Vector3d cases[] = {{1, 1, 1}, {2, 1, 1}, {1 + 1e-9, 1, 1}, {3, 2, 1}, {1, 1e-8, 1e-16}, {5, 5, 1e-3}};
  for (const Eigen::Vector3d& d : cases)
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::Matrix3d R1 = random_rotation(rng), R2 = random_rotation(rng);
      if (trial % 2) R1.col(0) *= -1;
      const Eigen::Matrix3d A = R1 * d.asDiagonal() * R2;
      Eigen::Matrix3d U, V;
      Eigen::Vector3d s;
      svd_3x3(A, U, s, V);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[i], d[i], 1e-14 * d[0]) << d.transpose();
      EXPECT_LE((U * s.asDiagonal() * V.transpose() - A).norm(), 1e-14 * d[0]);
      EXPECT_NEAR(U.determinant() * V.determinant(), trial % 2 ? -1.0 : 1.0, 1e-12);
    }
}

TEST(Svd3x3, TinySingularValuesOfAGradedMatrixKeepTheirRelativeAccuracy) {
  // diag(1, 1e-8, 1e-16) with its columns rotated: one-sided Jacobi finds each value to a few
  // ulps of itself (a method through A^T A would lose the last one entirely).
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d R = random_rotation(rng);
    const Eigen::Matrix3d A = R * Eigen::Vector3d(1, 1e-8, 1e-16).asDiagonal();
    Eigen::Matrix3d U, V;
    Eigen::Vector3d s;
    svd_3x3(A, U, s, V);
    EXPECT_NEAR(s[1] / 1e-8, 1.0, 1e-12);
    EXPECT_NEAR(s[2] / 1e-16, 1.0, 1e-12);
  }
}

TEST(Svd3x3, SingularAndExtremeMatrices) {
  expect_decomposition(Eigen::Matrix3d::Zero(), 1e-14);
  Eigen::Matrix3d r1 = Eigen::Vector3d(1, 2, 3) * Eigen::RowVector3d(-1, 0.5, 2);  // rank 1
  expect_decomposition(r1, 1e-14);
  Eigen::Matrix3d r2;
  r2 << 1, 2, 3, 4, 5, 6, 7, 8, 9;  // rank 2
  expect_decomposition(r2, 1e-14);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix3d A;
  for (int i = 0; i < 9; ++i) A(i / 3, i % 3) = u(rng);
  for (double scale : {1e-250, 1e250}) {
    Eigen::Matrix3d U, V;
    Eigen::Vector3d s, s1;
    svd_3x3(A * scale, U, s, V);
    svd_3x3(A, U, s1, V);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[i] / scale, s1[i], 1e-14);
  }
}

TEST(Svd3x3, PairIsBitIdenticalToTwoCalls) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::Matrix3d A[2];
    for (auto& a : A)
      for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = u(rng);
    if (trial % 3 == 0) A[1] = Eigen::Matrix3d::Identity() + 1e-9 * A[1];  // converges at once
    if (trial % 5 == 0) A[0] *= 1e-60;  // scaled
    Eigen::Matrix3d U[2], V[2], U1, V1;
    Eigen::Vector3d s[2], s1;
    svd_3x3_pair(A, U, s, V);
    for (int k = 0; k < 2; ++k) {
      svd_3x3(A[k], U1, s1, V1);
      EXPECT_EQ(U[k], U1);
      EXPECT_EQ(V[k], V1);
      EXPECT_EQ(s[k], s1);
    }
  }
}
