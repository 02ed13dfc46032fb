// Self-intersection removal (CGAL PMP): a patch with a vertex pushed through its neighbours
// crosses itself (checked by the shell detection's own exact predicates); after the repair no
// two faces cross, the mesh passes validate_for_shell, and a clean mesh is left untouched.
#include "core/mesh/self_intersection_repair.h"

#include <array>

#include <gtest/gtest.h>

#include "core/geometry/exact_predicates.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/mesh_repair.h"
#include "core/mesh/procedural_meshes.h"

using namespace shellmaps;

namespace {

int crossing_pairs(const TriMesh& m) {  // O(F^2), independent of CGAL
  auto points = [&](int f) {
    return std::array<Eigen::Vector3d, 3>{m.V.row(m.F(f, 0)).transpose(), m.V.row(m.F(f, 1)).transpose(),
                                          m.V.row(m.F(f, 2)).transpose()};
  };
  auto ids = [&](int f) { return std::array<int, 3>{m.F(f, 0), m.F(f, 1), m.F(f, 2)}; };
  int count = 0;
  for (int a = 0; a < m.num_faces(); ++a)
    for (int b = a + 1; b < m.num_faces(); ++b) count += triangles_intersect_improperly(points(a), ids(a), points(b), ids(b));
  return count;
}

TriMesh pushed_through_patch() {
  TriMesh m = make_planar_patch(8, 8);
  m.UV.resize(0, 6);
  m.V.row(4 * 9 + 4) += Eigen::RowVector3d(0.2, 0.05, 0.0);  // past its right neighbour, folding faces over
  return m;
}

}  // namespace

TEST(SelfIntersectionRepair, RemovesAFoldThrough) {
  TriMesh m = pushed_through_patch();
  ASSERT_GT(crossing_pairs(m), 0);
  const SelfIntersectionRepair r = remove_self_intersections(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.changed);
  EXPECT_GT(r.intersecting_faces, 0);
  EXPECT_EQ(crossing_pairs(m), 0);
  EXPECT_TRUE(validate_for_shell(m).ok());
}

TEST(SelfIntersectionRepair, LeavesACleanMeshAlone) {
  TriMesh m = make_icosphere(2);
  const TriMesh before = m;
  const SelfIntersectionRepair r = remove_self_intersections(m);
  ASSERT_TRUE(r.status.ok());
  EXPECT_FALSE(r.changed);
  EXPECT_EQ(r.intersecting_faces, 0);
  EXPECT_EQ(m.V, before.V);
  EXPECT_EQ(m.F, before.F);
}

TEST(SelfIntersectionRepair, RepairMeshCountsIt) {
  TriMesh m = pushed_through_patch();
  MeshRepairOptions o;
  o.remove_self_intersections = true;
  const MeshRepairReport rep = repair_mesh(m, o);
  ASSERT_TRUE(rep.status.ok()) << rep.status.message;
  EXPECT_GT(rep.self_intersecting_faces, 0);
  EXPECT_NE(describe(rep).find("self-intersecting faces remeshed"), std::string::npos) << describe(rep);
  EXPECT_EQ(crossing_pairs(m), 0);
}
