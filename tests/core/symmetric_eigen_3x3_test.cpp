// The symmetric 3x3 eigendecomposition (core/geometry/symmetric_eigen_3x3.h): A Q = Q diag(l),
// Q orthogonal, l ascending and as Eigen's SelfAdjointEigenSolver finds them, on random,
// indefinite, repeated, graded and degenerate matrices.
#include "core/geometry/symmetric_eigen_3x3.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace shellmaps;

namespace {

void expect_eigen(const Eigen::Matrix3d& A, double tol) {
  Eigen::Vector3d l;
  Eigen::Matrix3d Q;
  symmetric_eigen_3x3(A, l, Q);
  const double scale = std::max(A.norm(), 1e-300);
  EXPECT_LE((A * Q - Q * l.asDiagonal()).norm(), tol * scale) << A;
  EXPECT_LE((Q.transpose() * Q - Eigen::Matrix3d::Identity()).norm(), tol) << A;
  EXPECT_LE(l[0], l[1]);
  EXPECT_LE(l[1], l[2]);
  const Eigen::Vector3d ref = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(A).eigenvalues();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(l[i], ref[i], tol * scale) << A;
}

}  // namespace

TEST(SymmetricEigen3x3, RandomSymmetricMatricesMatchSelfAdjointEigenSolver) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Matrix3d B;
    for (int i = 0; i < 9; ++i) B(i / 3, i % 3) = u(rng);
    expect_eigen(B + B.transpose(), 1e-14);  // indefinite
    expect_eigen(B * B.transpose(), 1e-14);  // semidefinite
  }
}

TEST(SymmetricEigen3x3, KnownSpectraUnderRotations) {
  std::mt19937 rng(8);
  std::normal_distribution<double> nd(0, 1);
  const Eigen::Vector3d cases[] = {{-1, 2, 3}, {1, 1, 1}, {1, 1, 1 + 1e-10}, {-2, -2, 5}, {1e-12, 1, 1e6}, {0, 0, 1}};
  for (const Eigen::Vector3d& d : cases)
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Matrix3d R = Eigen::Quaterniond(nd(rng), nd(rng), nd(rng), nd(rng)).normalized().toRotationMatrix();
      const Eigen::Matrix3d A = R * d.asDiagonal() * R.transpose();
      Eigen::Vector3d l;
      Eigen::Matrix3d Q;
      symmetric_eigen_3x3(A, l, Q);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(l[i], d[i], 1e-14 * d.cwiseAbs().maxCoeff()) << d.transpose();
      EXPECT_LE((A * Q - Q * l.asDiagonal()).norm(), 1e-14 * d.cwiseAbs().maxCoeff());
    }
}

TEST(SymmetricEigen3x3, DiagonalZeroAndOnlyUpperTriangleRead) {
  expect_eigen(Eigen::Matrix3d::Zero(), 1e-14);
  expect_eigen(Eigen::Vector3d(3, -1, 2).asDiagonal(), 1e-14);
  Eigen::Matrix3d A;
  A << 0, 1, 0, 1, 0, 0, 0, 0, 0;  // zero diagonal, a 2x2 swap block: eigenvalues -1, 0, 1
  expect_eigen(A, 1e-14);
  Eigen::Matrix3d U = A;
  U(1, 0) = 42;  // the lower triangle is ignored
  Eigen::Vector3d l;
  Eigen::Matrix3d Q;
  symmetric_eigen_3x3(U, l, Q);
  EXPECT_NEAR(l[0], -1, 1e-15);
  EXPECT_NEAR(l[1], 0, 1e-15);
  EXPECT_NEAR(l[2], 1, 1e-15);
}
