// Tests of core/offset/normal_offset.h: the planar closed form v + (l/k) h n, covariance under
// rigid motion and uniform scaling, the per-vertex height, and the named errors.
#include "core/offset/normal_offset.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {
namespace {

TEST(NormalOffset, PlanarPatchIsExactlyVPlusHN) {
  const TriMesh m = make_planar_patch(6, 3, 2.0, 1.0);
  const int n = m.num_vertices(), k = 4;
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.3);
  MatrixX3d P;
  ASSERT_TRUE(normal_offset(m, h, k, P).ok());
  ASSERT_EQ(P.rows(), k * n);
  for (int l = 1; l <= k; ++l)
    for (int i = 0; i < n; ++i) {
      const Eigen::RowVector3d expect = m.V.row(i) + Eigen::RowVector3d(0, 0, 0.3 * l / k);
      EXPECT_NEAR((P.row((l - 1) * n + i) - expect).norm(), 0.0, 1e-15) << l << " " << i;
    }
}

TEST(NormalOffset, VariableHeightOnASphereIsRadialByH) {
  const TriMesh m = make_icosphere(2);
  const int n = m.num_vertices();
  Eigen::VectorXd h(n);
  for (int i = 0; i < n; ++i) h[i] = 0.05 + 0.1 * (m.V(i, 2) + 1.0);
  MatrixX3d P;
  ASSERT_TRUE(normal_offset(m, h, 1, P).ok());
  const MatrixX3d N = angle_weighted_normals(m);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR((P.row(i) - m.V.row(i)).norm(), h[i], 1e-12);
    EXPECT_NEAR((P.row(i) - m.V.row(i)).dot(N.row(i)), h[i], 1e-12);
    EXPECT_GT(P.row(i).norm(), 1.0);
  }
}

TEST(NormalOffset, CommutesWithRigidMotionAndUniformScaling) {
  const TriMesh m = make_torus(1.5, 0.5, 16, 10);
  const int n = m.num_vertices(), k = 3;
  const double s = 3.7;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.3, -1, 2).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(10, 20, -5);
  TriMesh mt = m;
  for (int i = 0; i < n; ++i) mt.V.row(i) = (s * R * m.V.row(i).transpose() + t).transpose();
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.2);
  MatrixX3d P, Pt;
  ASSERT_TRUE(normal_offset(m, h, k, P).ok());
  ASSERT_TRUE(normal_offset(mt, s * h, k, Pt).ok());
  const double scale = s * (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
  for (int r = 0; r < P.rows(); ++r)
    EXPECT_LT((s * R * P.row(r).transpose() + t - Pt.row(r).transpose()).norm(), 1e-9 * scale) << r;
}

TEST(NormalOffset, RejectsBadHeightsAndLayersNamingTheVertex) {
  const TriMesh m = make_planar_patch(2, 2);
  const int n = m.num_vertices();
  MatrixX3d P;
  Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.1);
  EXPECT_EQ(normal_offset(m, h, 0, P).code, StatusCode::InvalidArgument);
  EXPECT_EQ(normal_offset(m, Eigen::VectorXd::Constant(n - 1, 0.1), 1, P).code, StatusCode::InvalidArgument);
  h[4] = 0.0;
  Status st = normal_offset(m, h, 1, P);
  EXPECT_EQ(st.code, StatusCode::InvalidArgument);
  EXPECT_EQ(st.vertex, 4);
  EXPECT_NE(st.message.find("vertex 4"), std::string::npos) << st.message;
  h[4] = -1.0;
  EXPECT_EQ(normal_offset(m, h, 1, P).vertex, 4);
  h[4] = std::nan("");
  EXPECT_EQ(normal_offset(m, h, 1, P).vertex, 4);
}

TEST(NormalOffset, UnusedVertexIsNamed) {
  TriMesh m = make_planar_patch(1, 1);
  m.V.conservativeResize(m.num_vertices() + 1, 3);
  m.V.row(m.num_vertices() - 1) << 5, 5, 5;
  MatrixX3d P;
  const Status st = normal_offset(m, Eigen::VectorXd::Constant(m.num_vertices(), 0.1), 1, P);
  EXPECT_EQ(st.code, StatusCode::InvalidMesh);
  EXPECT_EQ(st.vertex, m.num_vertices() - 1);
}

TEST(NormalOffset, OffsetNormalsAreTheAngleWeightedNormalsOrNameTheVertexWithout) {
  TriMesh m = make_icosphere(1);
  MatrixX3d N;
  ASSERT_TRUE(offset_normals(m, N).ok());
  EXPECT_EQ(N, angle_weighted_normals(m));
  m.V.conservativeResize(m.V.rows() + 1, 3);  // a vertex no face uses
  m.V.row(m.V.rows() - 1) << 5, 5, 5;
  const Status st = offset_normals(m, N);
  EXPECT_EQ(st.code, StatusCode::InvalidMesh);
  EXPECT_EQ(st.vertex, m.num_vertices() - 1);
}

}  // namespace
}  // namespace shellmaps
