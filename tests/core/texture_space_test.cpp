// Tests of core/texture/texture_space.h (spec §1).
#include "core/texture/texture_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/shell/detached_prisms.h"
#include "core/shell/prism_split.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {
namespace {

double corner_volume(const MatrixX12d& C, Eigen::Index t) {
  return tet_signed_volume(C.block<1, 3>(t, 0).transpose(), C.block<1, 3>(t, 3).transpose(),
                           C.block<1, 3>(t, 6).transpose(), C.block<1, 3>(t, 9).transpose());
}

TEST(TextureSpace, UVScaleIsTheSquareRootOfTheAreaRatio) {
  const TriMesh patch = make_planar_patch(3, 2, 4.0, 2.0);  // UV area 1, surface area 8
  EXPECT_NEAR(uv_scale(patch), std::sqrt(1.0 / 8.0), 1e-14);
  EXPECT_EQ(uv_scale(make_icosphere(1)), 0.0);
}

TEST(TextureSpace, IntrinsicCornersAreTheDetachedPrisms) {
  const TriMesh mesh = make_icosphere(1);
  const int n = mesh.num_vertices(), k = 2;
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.25);
  Eigen::VectorXi pid;
  const MatrixX4i T = split_prisms(mesh.F, n, k, &pid);
  TextureCorners tc;
  ASSERT_TRUE(texture_corners(mesh, h, 0.25, k, TextureSpaceKind::Intrinsic, T, pid, tc).ok());
  const MatrixX3d N = face_normals(mesh);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    for (int q = 0; q < 4; ++q) {
      const Eigen::Vector3d p = detached_point(mesh, N.row(pid[t]).transpose(), h, k, T(t, q) / n, T(t, q) % n);
      EXPECT_LT((tc.corners.block<1, 3>(t, 3 * q).transpose() - p).norm(), 1e-15);
    }
    EXPECT_GT(corner_volume(tc.corners, t), 0);
    EXPECT_EQ(tc.orientation[t], 1);
  }
}

TEST(TextureSpace, UVCornersFollowTheFaceCornersAndTheScaledHeight) {
  const double sx = 2.0, sy = 1.0;
  TriMesh mesh = make_planar_patch(4, 3, sx, sy);
  const int n = mesh.num_vertices(), k = 3;
  const double height = 0.3;
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, height);
  Eigen::VectorXi pid;
  const MatrixX4i T = split_prisms(mesh.F, n, k, &pid);
  TextureCorners tc;
  ASSERT_TRUE(texture_corners(mesh, h, height, k, TextureSpaceKind::UV, T, pid, tc).ok());
  const double H = height / std::sqrt(sx * sy);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    for (int q = 0; q < 4; ++q) {
      const int l = T(t, q) / n, i = T(t, q) % n;
      EXPECT_NEAR(tc.corners(t, 3 * q + 0), mesh.V(i, 0) / sx, 1e-14);
      EXPECT_NEAR(tc.corners(t, 3 * q + 1), mesh.V(i, 1) / sy, 1e-14);
      EXPECT_NEAR(tc.corners(t, 3 * q + 2), l * H / k, 1e-14);
    }
    EXPECT_EQ(tc.orientation[t], 1);
    EXPECT_GT(corner_volume(tc.corners, t), 0);
  }
  // Mirror the UVs (u -> 1 - u): the texture tets turn negative and the orientation says so.
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) mesh.UV(f, 2 * c) = 1.0 - mesh.UV(f, 2 * c);
  ASSERT_TRUE(texture_corners(mesh, h, height, k, TextureSpaceKind::UV, T, pid, tc).ok());
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    EXPECT_EQ(tc.orientation[t], -1);
    EXPECT_GT(tc.orientation[t] * corner_volume(tc.corners, t), 0);
  }
}

TEST(TextureSpace, UVWithoutCoordinatesIsRefused) {
  const TriMesh mesh = make_icosphere(0);
  Eigen::VectorXi pid;
  const MatrixX4i T = split_prisms(mesh.F, mesh.num_vertices(), 1, &pid);
  TextureCorners tc;
  EXPECT_EQ(texture_corners(mesh, Eigen::VectorXd::Constant(12, 0.1), 0.1, 1, TextureSpaceKind::UV, T, pid, tc).code,
            StatusCode::InvalidArgument);
}

TEST(TextureSpace, DegenerateUVTrianglesAreRefusedByFaceId) {
  TriMesh mesh = make_planar_patch(3, 3);
  const int n = mesh.num_vertices();
  Eigen::VectorXi pid;
  const MatrixX4i T = split_prisms(mesh.F, n, 1, &pid);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.1);
  TextureCorners tc;
  ASSERT_TRUE(texture_corners(mesh, h, 0.1, 1, TextureSpaceKind::UV, T, pid, tc).ok());
  // Collapse the UVs of faces 4 and 11 onto a line (corner 2 onto corner 0).
  for (int f : {4, 11}) {
    mesh.UV(f, 4) = mesh.UV(f, 0);
    mesh.UV(f, 5) = mesh.UV(f, 1);
  }
  const Status s = texture_corners(mesh, h, 0.1, 1, TextureSpaceKind::UV, T, pid, tc);
  EXPECT_EQ(s.code, StatusCode::InvalidArgument);
  EXPECT_EQ(s.face, 4);
  EXPECT_NE(s.message.find("2 degenerate UV"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("face 4, 11"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace shellmaps
