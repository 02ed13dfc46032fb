// Tests of core/mesh/mesh_cleanup.h.
#include "core/mesh/mesh_cleanup.h"

#include <gtest/gtest.h>

#include "core/mesh/mesh_checks.h"
#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

TEST(MeshCleanup, RemovesUnreferencedVerticesAndKeepsGeometry) {
  TriMesh m = make_planar_patch(3, 2);
  const int n = m.num_vertices();
  // Interleave unused vertices: old vertex v moves to 2v + 1, even slots are unused.
  TriMesh spread = m;
  spread.V.resize(2 * n + 1, 3);
  spread.V.setConstant(-7.0);
  for (int v = 0; v < n; ++v) spread.V.row(2 * v + 1) = m.V.row(v);
  spread.F = (2 * m.F.array() + 1).matrix();
  EXPECT_EQ(check_mesh(spread).unreferenced_vertices.size(), static_cast<size_t>(n + 1));

  const Eigen::VectorXi map = remove_unreferenced_vertices(spread);
  ASSERT_EQ(map.size(), 2 * n + 1);
  for (int v = 0; v <= 2 * n; ++v) EXPECT_EQ(map[v], v % 2 ? v / 2 : -1) << v;
  EXPECT_EQ(spread.V, m.V);
  EXPECT_EQ(spread.F, m.F);
  EXPECT_EQ(spread.UV, m.UV);
  EXPECT_TRUE(check_mesh(spread).unreferenced_vertices.empty());
}

TEST(MeshCleanup, IdempotentOnCleanMeshes) {
  TriMesh m = make_torus(1.0, 0.3, 8, 6);
  const TriMesh before = m;
  const Eigen::VectorXi map = remove_unreferenced_vertices(m);
  for (int v = 0; v < map.size(); ++v) EXPECT_EQ(map[v], v);
  EXPECT_EQ(m.V, before.V);
  EXPECT_EQ(m.F, before.F);
}

TEST(MeshCleanup, OutOfRangeIndicesStayOutOfRange) {
  TriMesh m = make_planar_patch(1, 1);  // 4 vertices, 2 faces
  m.V.conservativeResize(6, 3);
  m.V.bottomRows(2).setZero();
  m.F(1, 2) = 9;
  m.F(0, 1) = -4;
  remove_unreferenced_vertices(m);
  EXPECT_EQ(m.F(1, 2), -1);
  EXPECT_EQ(m.F(0, 1), -1);
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.out_of_range_faces, (std::vector<int>{0, 1}));
  EXPECT_TRUE(r.unreferenced_vertices.empty());
  EXPECT_LE(m.num_vertices(), 4);
}

TEST(MeshCleanup, EmptyMesh) {
  TriMesh m;
  m.V = MatrixX3d::Ones(3, 3);
  const Eigen::VectorXi map = remove_unreferenced_vertices(m);
  EXPECT_EQ(map, Eigen::VectorXi::Constant(3, -1));
  EXPECT_EQ(m.num_vertices(), 0);
}

}  // namespace
}  // namespace shellmaps
