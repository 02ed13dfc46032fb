// Tests of core/mesh/cotan_stiffness.h: for a linear function x(p) = a . p on a triangle, x^T K x
// is the triangle's area times the squared length of a's part in the triangle's plane (the
// integral of |grad x|^2), for any triangle; constants are in K's null space.
#include "core/mesh/cotan_stiffness.h"

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

namespace shellmaps {
namespace {

TEST(CotanStiffness, IntegratesTheGradientOfLinearFunctions) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> any(-1, 1);
  TriMesh m;
  m.V = MatrixX3d::Zero(3, 3);
  m.F = MatrixX3i(1, 3);
  m.F << 0, 1, 2;
  for (int trial = 0; trial < 20; ++trial) {
    for (int i = 0; i < 9; ++i) m.V(i / 3, i % 3) = any(rng);
    const Eigen::Vector3d a(any(rng), any(rng), any(rng));
    const Eigen::Vector3d n = (m.V.row(1) - m.V.row(0)).cross(m.V.row(2) - m.V.row(0)).transpose();
    const Eigen::Vector3d tangential = a - a.dot(n.normalized()) * n.normalized();
    const Eigen::Matrix3d K = cotan_face_stiffness(m)[0];
    const Eigen::Vector3d x = m.V * a;
    EXPECT_NEAR(x.dot(K * x), 0.5 * n.norm() * tangential.squaredNorm(), 1e-9 * (1 + x.squaredNorm()));
    EXPECT_LT((K * Eigen::Vector3d::Ones()).norm(), 1e-9);
  }
  m.V.row(2) = m.V.row(1);  // no area: zero
  EXPECT_EQ(cotan_face_stiffness(m)[0], Eigen::Matrix3d::Zero());
}

}  // namespace
}  // namespace shellmaps
