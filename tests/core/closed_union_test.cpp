// Union of crossing closed parts: two unit spheres whose centres are 1 apart cross along a
// circle; their union is one closed, manifold, outward surface that no face crosses, whose
// points all lie on one sphere or the other and outside the other's interior (up to the
// chords of the polyhedra), with the volume of the two balls less the lens they share.
#include "core/mesh/closed_union.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/mesh/crossing_cut.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/procedural_meshes.h"

using namespace shellmaps;

namespace {

TriMesh two_spheres(double distance) {
  const TriMesh a = make_icosphere(2);
  TriMesh m;
  m.V.resize(2 * a.num_vertices(), 3);
  m.V << a.V, a.V.rowwise() + Eigen::RowVector3d(distance, 0.05, 0.0);
  m.F.resize(2 * a.num_faces(), 3);
  m.F << a.F, (a.F.array() + a.num_vertices()).matrix();
  return m;
}

double volume(const TriMesh& m) {
  double v = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    v += m.V.row(m.F(f, 0)).dot(m.V.row(m.F(f, 1)).cross(m.V.row(m.F(f, 2)))) / 6;
  return v;
}

int crossing(const TriMesh& m) {
  const std::vector<char> hit = crossing_faces(m);
  return hit.empty() ? -1 : static_cast<int>(std::count(hit.begin(), hit.end(), 1));
}

}  // namespace

TEST(ClosedUnion, TwoCrossingSpheresBecomeOneClosedSurface) {
  TriMesh m = two_spheres(1.0);
  const double one = volume(make_icosphere(2));
  ASSERT_GT(crossing(m), 0);
  EXPECT_EQ(unite_crossing_closed_parts(m), 2);
  EXPECT_EQ(crossing(m), 0);
  const MeshReport rep = check_mesh(m);
  EXPECT_TRUE(rep.manifold());
  EXPECT_TRUE(rep.oriented);
  EXPECT_TRUE(rep.closed());
  // Unused vertices of the two parts stay; the faces form one component.
  EXPECT_EQ(rep.components, 1);
  // Lens of two unit balls at distance d: pi (4 + d) (2 - d)^2 / 12; polyhedra: within 5%.
  const double d = std::hypot(1.0, 0.05), lens = M_PI * (4 + d) * (2 - d) * (2 - d) / 12;
  const double expected = 2 * one - lens * one / (4 * M_PI / 3);
  EXPECT_NEAR(volume(m), expected, 0.05 * expected);
}

TEST(ClosedUnion, SeparateAndOpenPartsAreLeftAlone) {
  TriMesh apart = two_spheres(3.0);
  const TriMesh before = apart;
  EXPECT_EQ(unite_crossing_closed_parts(apart), 0);
  EXPECT_EQ(apart.F, before.F);
  // A crossing open patch is not a volume: nothing united.
  TriMesh m = make_icosphere(2);
  TriMesh patch = make_planar_patch(4, 4, 3.0, 3.0);
  const int n = m.num_vertices();
  m.V.conservativeResize(n + patch.num_vertices(), 3);
  m.V.bottomRows(patch.num_vertices()) = patch.V.rowwise() + Eigen::RowVector3d(-1.5, -1.5, 0.1);
  const int nf = m.num_faces();
  m.F.conservativeResize(nf + patch.num_faces(), 3);
  m.F.bottomRows(patch.num_faces()) = (patch.F.array() + n).matrix();
  ASSERT_GT(crossing(m), 0);
  const TriMesh crossed = m;
  EXPECT_EQ(unite_crossing_closed_parts(m), 0);
  EXPECT_EQ(m.F, crossed.F);
}
