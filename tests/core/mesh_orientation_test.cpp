// Orientation repair: k flipped faces give back the corrected mesh exactly (closed and open,
// with per-corner UVs following their corners), an inside-out closed mesh is turned outward,
// each closed component on its own, and a Moebius strip is refused by an edge, unchanged.
#include "core/mesh/mesh_orientation.h"

#include <random>
#include <set>

#include <gtest/gtest.h>

#include "core/mesh/mesh_checks.h"
#include "core/mesh/procedural_meshes.h"
#include "moebius_strip.h"

using namespace shellmaps;

namespace {

// Face f turned over, written out here (independent of core's flip_face).
void turn_over(TriMesh& m, int f) {
  std::swap(m.F(f, 1), m.F(f, 2));
  if (m.has_uv()) {
    std::swap(m.UV(f, 2), m.UV(f, 4));
    std::swap(m.UV(f, 3), m.UV(f, 5));
  }
}

std::set<int> random_faces(int m, int k, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, m - 1);
  std::set<int> s;
  while (static_cast<int>(s.size()) < k) s.insert(u(rng));
  return s;
}

}  // namespace

TEST(MeshOrientation, FlippedFacesOfAClosedMeshAreTurnedBack) {
  const TriMesh good = make_icosphere(2);
  for (int k : {1, 2, 17, 100}) {
    TriMesh m = good;
    for (int f : random_faces(m.num_faces(), k, 40 + k)) turn_over(m, f);
    ASSERT_FALSE(check_mesh(m).oriented);
    const OrientationRepair r = orient_faces(m);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.flipped_faces, k);
    EXPECT_EQ(r.minority_faces, k);
    EXPECT_EQ(r.inverted_components, 0);
    EXPECT_EQ(m.F, good.F);
  }
}

TEST(MeshOrientation, AnInsideOutClosedMeshIsTurnedOutward) {
  const TriMesh good = make_torus(2.0, 0.6, 24, 12);
  ASSERT_GT(check_mesh(good).signed_volume, 0);
  TriMesh m = good;
  for (int f = 0; f < m.num_faces(); ++f) turn_over(m, f);
  turn_over(m, 5);  // and one face against the (inside-out) rest
  ASSERT_LT(check_mesh(m).signed_volume + 1e-9, check_mesh(good).signed_volume);
  const OrientationRepair r = orient_faces(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.inverted_components, 1);
  EXPECT_EQ(r.minority_faces, 1);
  EXPECT_EQ(r.flipped_faces, m.num_faces() - 1);
  EXPECT_EQ(m.F, good.F);
  EXPECT_NEAR(check_mesh(m).signed_volume, check_mesh(good).signed_volume, 1e-12);
}

TEST(MeshOrientation, EachClosedComponentIsTurnedOnItsOwn) {
  // Two spheres side by side, the second inside-out.
  const TriMesh a = make_icosphere(1);
  TriMesh two;
  const int n = a.num_vertices(), m = a.num_faces();
  two.V.resize(2 * n, 3);
  two.F.resize(2 * m, 3);
  two.V << a.V, a.V.rowwise() + Eigen::RowVector3d(3, 0, 0);
  two.F << a.F, a.F.array() + n;
  TriMesh bad = two;
  for (int f = m; f < 2 * m; ++f) turn_over(bad, f);
  const OrientationRepair r = orient_faces(bad);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.inverted_components, 1);
  EXPECT_EQ(r.flipped_faces, m);
  EXPECT_EQ(bad.F, two.F);
}

TEST(MeshOrientation, AnOpenMeshKeepsItsMajorityAndItsCornerUVs) {
  TriMesh good = make_planar_patch(9, 7);
  good.UV.resize(good.num_faces(), 6);
  for (int f = 0; f < good.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) {
      good.UV(f, 2 * j) = good.V(good.F(f, j), 0) * 0.5;
      good.UV(f, 2 * j + 1) = good.V(good.F(f, j), 1) * 0.5;
    }
  const std::set<int> flipped = random_faces(good.num_faces(), 11, 3);
  TriMesh m = good;
  for (int f : flipped) turn_over(m, f);
  const OrientationRepair r = orient_faces(m);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.flipped_faces, 11);
  EXPECT_EQ(r.inverted_components, 0);  // open: no volume to judge by
  EXPECT_EQ(m.F, good.F);
  EXPECT_EQ(m.UV, good.UV);
  // The majority wins even when it is the "wrong" side: flip all but 11, get all flipped.
  TriMesh most = good;
  for (int f = 0; f < most.num_faces(); ++f)
    if (!flipped.count(f)) turn_over(most, f);
  TriMesh all = good;
  for (int f = 0; f < all.num_faces(); ++f) turn_over(all, f);
  ASSERT_TRUE(orient_faces(most).status.ok());
  EXPECT_EQ(most.F, all.F);
}

TEST(MeshOrientation, AMoebiusStripIsRefusedByAnEdgeAndLeftAsItIs) {
  const TriMesh strip = test::moebius_strip(9);
  TriMesh m = strip;
  const OrientationRepair r = orient_faces(m);
  EXPECT_EQ(r.status.code, StatusCode::InvalidMesh);
  EXPECT_NE(r.status.message.find("not orientable"), std::string::npos) << r.status.message;
  ASSERT_GE(r.status.edge[0], 0);
  // The named edge is an edge of two faces of the strip.
  int uses = 0;
  for (int f = 0; f < strip.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) {
      const int a = strip.F(f, j), b = strip.F(f, (j + 1) % 3);
      uses += (std::min(a, b) == r.status.edge[0] && std::max(a, b) == r.status.edge[1]);
    }
  EXPECT_EQ(uses, 2);
  EXPECT_EQ(m.F, strip.F);
  EXPECT_EQ(r.flipped_faces, 0);
}
