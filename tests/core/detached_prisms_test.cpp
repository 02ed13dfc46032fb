// Tests of core/shell/detached_prisms.h (spec §3.1).
#include "core/shell/detached_prisms.h"

#include <gtest/gtest.h>

#include "core/shell/prism_split.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {
namespace {

TEST(DetachedPrisms, CornersAreRightPrismsOverTheirOwnFace) {
  const TriMesh mesh = make_icosphere(1);
  const int n = mesh.num_vertices(), k = 3;
  Eigen::VectorXd h(n);
  for (int i = 0; i < n; ++i) h[i] = 0.1 + 0.01 * (i % 4);
  Eigen::VectorXi pid;
  const MatrixX4i T = split_prisms(mesh.F, n, k, &pid);
  const MatrixX3d N = face_normals(mesh);
  const MatrixX12d P = detached_tet_corners(mesh, N, h, k, T, pid);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const Eigen::Vector3d nt = N.row(pid[t]).transpose();
    for (int q = 0; q < 4; ++q) {
      const int l = T(t, q) / n, i = T(t, q) % n;
      const Eigen::Vector3d d = P.block<1, 3>(t, 3 * q).transpose() - mesh.V.row(i).transpose();
      // p_i^t(l) - v_i is along n_t with length (l / k) h_i.
      EXPECT_NEAR(d.norm(), static_cast<double>(l) / k * h[i], 1e-14);
      EXPECT_NEAR(d.cross(nt).norm(), 0.0, 1e-14);
      EXPECT_GE(d.dot(nt), 0.0);
    }
  }
}

TEST(DetachedPrisms, NeighbouringPrismsDetachOnACurvedSurfaceButNotOnAPlane) {
  const TriMesh sphere = make_icosphere(1);
  const MatrixX3d N = face_normals(sphere);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(sphere.num_vertices(), 0.2);
  const int i = sphere.F(0, 0);
  int other = -1;
  for (int f = 1; f < sphere.num_faces() && other < 0; ++f)
    for (int c = 0; c < 3; ++c)
      if (sphere.F(f, c) == i) other = f;
  ASSERT_GE(other, 0);
  const Eigen::Vector3d a = detached_point(sphere, N.row(0).transpose(), h, 1, 1, i);
  const Eigen::Vector3d b = detached_point(sphere, N.row(other).transpose(), h, 1, 1, i);
  EXPECT_GT((a - b).norm(), 1e-3);
  EXPECT_EQ(detached_point(sphere, N.row(0).transpose(), h, 1, 0, i), Eigen::Vector3d(sphere.V.row(i).transpose()));
  const TriMesh plane = make_planar_patch(2, 2);
  const MatrixX3d Np = face_normals(plane);
  for (int f = 0; f < plane.num_faces(); ++f) EXPECT_NEAR((Np.row(f) - Np.row(0)).norm(), 0.0, 1e-15);
}

TEST(DetachedPrisms, SignedVolumeOfTheUnitCornerTet) {
  EXPECT_NEAR(tet_signed_volume({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(tet_signed_volume({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}), -1.0 / 6.0, 1e-15);
}

}  // namespace
}  // namespace shellmaps
