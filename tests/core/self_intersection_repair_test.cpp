// Self-intersection removal (CGAL PMP): a patch with a vertex pushed through its neighbours
// crosses itself (checked by the shell detection's own exact predicates); after the repair no
// two faces cross, the mesh passes validate_for_shell, and a clean mesh is left untouched. Two
// sheets that truly cross, and two that touch at a split vertex, are cut out and filled.
#include "core/mesh/self_intersection_repair.h"

#include <array>
#include <cmath>

#include <Eigen/Geometry>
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

// Two sheets that truly cross, as the scans' flaps do: a 10 x 10 patch in z = 0 and a 4 x 4
// patch tilted 30 degrees about x, passing through it along y = 0.51 (inside the big one).
TriMesh crossing_sheets() {
  TriMesh big = make_planar_patch(10, 10);
  TriMesh small = make_planar_patch(4, 4, 0.4, 0.4);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  for (int i = 0; i < small.num_vertices(); ++i) {
    const double y = small.V(i, 1) - 0.2;
    small.V.row(i) << 0.3 + small.V(i, 0), 0.51 + c * y, s * y;  // crossing z = 0 at y = 0.51, off the grid
  }
  TriMesh m;
  m.V.resize(big.num_vertices() + small.num_vertices(), 3);
  m.V << big.V, small.V;
  m.F.resize(big.num_faces() + small.num_faces(), 3);
  m.F << big.F, (small.F.array() + big.num_vertices()).matrix();
  return m;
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

TEST(SelfIntersectionRepair, CutsOutAndFillsWhereCgalsRemeshingFails) {
  TriMesh m = crossing_sheets();
  const TriMesh before = m;
  ASSERT_GT(crossing_pairs(m), 0);
  const SelfIntersectionRepair r = remove_self_intersections(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GT(r.rounds, 0);  // CGAL's remeshing alone left crossings
  EXPECT_GT(r.cut_faces, 0);
  EXPECT_EQ(m.num_faces(), before.num_faces() - r.cut_faces + r.fill_faces);
  EXPECT_EQ(crossing_pairs(m), 0);  // exact, independent of CGAL's detection
  const MeshReport rep = check_mesh(m);
  EXPECT_TRUE(rep.manifold());
  EXPECT_TRUE(rep.oriented);
  EXPECT_TRUE(rep.unreferenced_vertices.empty());
  EXPECT_TRUE(validate_for_shell(m).ok()) << validate_for_shell(m).message;
  // Orientation kept: every face keeps the upward normal of its sheet (both patches face +z).
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), d = m.V.row(m.F(f, 2));
    EXPECT_GT((b - a).cross(d - a).z(), 0) << "face " << f;
  }
}

TEST(SelfIntersectionRepair, RepairMeshSeparatesTouchingCopies) {
  // A vertex shared by two sheets (a bow-tie of two fans, as in the scans): repair splits it
  // into two copies at one point, which touch; the cut takes the faces at the point out and
  // fills the holes, so no two faces meet any more.
  TriMesh m = make_planar_patch(6, 6);
  m.UV.resize(0, 6);
  TriMesh flap = make_planar_patch(2, 2, 0.3, 0.3);
  const int base = m.num_vertices(), centre = 3 * 7 + 3;
  for (int i = 0; i < flap.num_vertices(); ++i)  // a sheet standing on the patch's centre, tilted
    flap.V.row(i) << m.V(centre, 0) + flap.V(i, 0) * 0.5, m.V(centre, 1) - flap.V(i, 0) * 0.5 + 0.1 * flap.V(i, 1),
        flap.V(i, 1);
  TriMesh both = m;
  both.V.conservativeResize(base + flap.num_vertices(), 3);
  both.V.bottomRows(flap.num_vertices()) = flap.V;
  both.F.conservativeResize(m.num_faces() + flap.num_faces(), 3);
  both.F.bottomRows(flap.num_faces()) = (flap.F.array() + base).matrix();
  for (int f = m.num_faces(); f < both.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      if (both.F(f, c) == base) both.F(f, c) = centre;  // the flap's corner is the patch's centre
  MeshRepairOptions o;
  o.remove_self_intersections = true;
  const MeshRepairReport rep = repair_mesh(both, o);
  ASSERT_TRUE(rep.status.ok()) << rep.status.message;
  EXPECT_EQ(rep.non_manifold_vertices, 1);
  EXPECT_GT(rep.crossing.intersecting_faces, 0);
  EXPECT_GT(rep.crossing.rounds, 0);  // CGAL's remeshing alone left the touching faces
  EXPECT_GT(rep.crossing.fill_faces, 0);
  EXPECT_EQ(crossing_pairs(both), 0);
  EXPECT_TRUE(check_mesh(both).manifold());
  EXPECT_TRUE(validate_for_shell(both).ok()) << validate_for_shell(both).message;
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
  EXPECT_GT(rep.crossing.intersecting_faces, 0);
  EXPECT_NE(describe(rep).find("self-intersecting faces remeshed"), std::string::npos) << describe(rep);
  EXPECT_EQ(crossing_pairs(m), 0);
}
