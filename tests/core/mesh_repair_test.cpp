// Mesh repair on generated dirty meshes: each planted defect (duplicated faces, a fin on an
// edge of 3 faces, two cones touching at a vertex, a triangle soup of coincident vertices, a
// zero-area sliver, flipped faces) is counted exactly and the result passes the shell
// preconditions; a clean mesh is left as it is; a Moebius strip is named as not repairable.
#include "core/mesh/mesh_repair.h"

#include <gtest/gtest.h>

#include "core/mesh/mesh_checks.h"
#include "core/mesh/procedural_meshes.h"
#include "moebius_strip.h"

using namespace shellmaps;

namespace {

void expect_clean(const TriMesh& m) {
  ASSERT_TRUE(validate_for_shell(m).ok()) << validate_for_shell(m).message;
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.oriented);
  EXPECT_TRUE(r.duplicate_faces.empty());
  EXPECT_TRUE(r.degenerate_faces.empty());
  EXPECT_TRUE(r.unreferenced_vertices.empty());
}

TriMesh append(const TriMesh& a, const TriMesh& b) {
  TriMesh m;
  m.V.resize(a.num_vertices() + b.num_vertices(), 3);
  m.F.resize(a.num_faces() + b.num_faces(), 3);
  m.V << a.V, b.V;
  m.F << a.F, b.F.array() + a.num_vertices();
  return m;
}

// A closed cone: apex, a ring of 6 at height -1, a base centre (outward winding).
TriMesh cone(const Eigen::RowVector3d& apex, double dir) {
  TriMesh m;
  m.V.resize(8, 3);
  m.V.row(0) = apex;
  for (int j = 0; j < 6; ++j)
    m.V.row(1 + j) = apex + Eigen::RowVector3d(std::cos(j * M_PI / 3), std::sin(j * M_PI / 3), -dir);
  m.V.row(7) = apex + Eigen::RowVector3d(0, 0, -dir);
  m.F.resize(12, 3);
  for (int j = 0; j < 6; ++j) {
    m.F.row(j) << 0, 1 + j, 1 + (j + 1) % 6;
    m.F.row(6 + j) << 7, 1 + (j + 1) % 6, 1 + j;
  }
  if (dir < 0)
    for (int f = 0; f < 12; ++f) std::swap(m.F(f, 1), m.F(f, 2));
  return m;
}

}  // namespace

TEST(MeshRepair, ACleanMeshIsLeftAsItIs) {
  const TriMesh good = make_torus(2, 0.5, 16, 8);
  TriMesh m = good;
  const MeshRepairReport r = repair_mesh(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.changes(), 0);
  EXPECT_EQ(describe(r), "nothing to repair");
  EXPECT_EQ(m.F, good.F);
  EXPECT_EQ(m.V, good.V);
}

TEST(MeshRepair, DuplicatedAndFlippedFacesAreRemovedAndTurned) {
  const TriMesh good = make_icosphere(1);
  TriMesh m = good;
  const int nf = good.num_faces();
  m.F.conservativeResize(nf + 5, 3);
  for (int k = 0; k < 5; ++k) m.F.row(nf + k) = good.F.row(7 * k + 3).reverse();  // copies, either winding
  for (int f : {2, 40, 41}) std::swap(m.F(f, 1), m.F(f, 2));
  const MeshRepairReport r = repair_mesh(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.duplicate_faces, 5);
  EXPECT_EQ(r.reoriented_faces, 3);
  EXPECT_EQ(r.changes(), 8);
  EXPECT_EQ(m.F, good.F);
  expect_clean(m);
}

TEST(MeshRepair, ATriangleSoupIsWeldedBack) {
  const TriMesh good = make_icosphere(1);
  TriMesh soup;
  soup.V.resize(3 * good.num_faces(), 3);
  soup.F.resize(good.num_faces(), 3);
  for (int f = 0; f < good.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) {
      soup.V.row(3 * f + j) = good.V.row(good.F(f, j)) + Eigen::RowVector3d::Constant(1e-12 * (j - 1));
      soup.F(f, j) = 3 * f + j;
    }
  const MeshRepairReport r = repair_mesh(soup);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.merged_vertices, 3 * good.num_faces() - good.num_vertices());
  EXPECT_EQ(soup.num_vertices(), good.num_vertices());
  EXPECT_EQ(soup.num_faces(), good.num_faces());
  EXPECT_EQ(check_mesh(soup).genus, 0);
  expect_clean(soup);
}

TEST(MeshRepair, AFinOnAnEdgeIsSplitOff) {
  // One extra triangle on edge (F(0,0), F(0,1)) of a sphere: that edge has 3 faces.
  TriMesh m = make_icosphere(1);
  const int a = m.F(0, 0), b = m.F(0, 1), n = m.num_vertices(), nf = m.num_faces();
  m.V.conservativeResize(n + 1, 3);
  m.V.row(n) = 2.0 * (m.V.row(a) + m.V.row(b));
  m.F.conservativeResize(nf + 1, 3);
  m.F.row(nf) << a, b, n;
  ASSERT_EQ(check_mesh(m).non_manifold_edges.size(), 1u);
  const MeshRepairReport r = repair_mesh(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_EQ(r.split_vertices, 2);  // the fin gets its own copy of a and b
  EXPECT_EQ(m.num_faces(), nf + 1);
  EXPECT_EQ(check_mesh(m).components, 2);
  expect_clean(m);
}

TEST(MeshRepair, TwoConesTouchingAtTheirApexAreSeparated) {
  TriMesh m = append(cone({0, 0, 0}, 1), cone({0, 0, 0}, -1));
  // Weld the second apex onto the first: one vertex with two fans.
  for (int f = 12; f < 24; ++f)
    for (int j = 0; j < 3; ++j)
      if (m.F(f, j) == 8) m.F(f, j) = 0;
  const MeshRepairReport r = repair_mesh(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.non_manifold_vertices, 1);
  EXPECT_EQ(r.split_vertices, 1);
  EXPECT_EQ(r.unreferenced_vertices, 1);  // the second apex, unused since the weld
  const MeshReport c = check_mesh(m);
  EXPECT_EQ(c.components, 2);
  EXPECT_GT(c.signed_volume, 0);
  expect_clean(m);
}

TEST(MeshRepair, AZeroAreaSliverIsRemoved) {
  // A tetrahedron whose edge (0, 1) is split at its midpoint 4 on one side only; the slit is
  // closed by the zero-area face (0, 1, 4).
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5, 0, 0;
  m.F.resize(5, 3);
  m.F << 0, 4, 2, 4, 1, 2, 0, 3, 1, 1, 3, 2, 0, 2, 3;
  m.F.conservativeResize(6, 3);
  m.F.row(5) << 0, 1, 4;
  for (int f = 0; f < 6; ++f) std::swap(m.F(f, 1), m.F(f, 2));  // outward (the tet above was inward)
  ASSERT_EQ(check_mesh(m).degenerate_faces.size(), 1u);
  ASSERT_TRUE(check_mesh(m).manifold());
  const MeshRepairReport r = repair_mesh(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.zero_area_faces, 1);
  EXPECT_EQ(r.reoriented_faces, 0);
  EXPECT_NEAR(check_mesh(m).signed_volume, 1.0 / 6, 1e-12);  // the unit corner tet
  expect_clean(m);
}

TEST(MeshRepair, AMoebiusStripCannotBeRepaired) {
  const TriMesh strip = test::moebius_strip(8);
  TriMesh m = strip;
  const MeshRepairReport r = repair_mesh(m);
  EXPECT_EQ(r.status.code, StatusCode::InvalidMesh);
  EXPECT_NE(r.status.message.find("cannot repair the mesh: the mesh is not orientable"), std::string::npos)
      << r.status.message;
  EXPECT_GE(r.status.edge[0], 0);
  EXPECT_EQ(m.F, strip.F);
}
