// Exact predicates: orient3d signs (including exactly coplanar points far from the
// origin), triangle-triangle intersection in every contact case, and a randomized
// cross-check against an independent integer separating-axis test.
#include "core/geometry/exact_predicates.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

using namespace shellmaps;
using V3 = Eigen::Vector3d;
using Tri = std::array<V3, 3>;

namespace {

bool tt(const Tri& a, const Tri& b) { return triangles_intersect(a[0], a[1], a[2], b[0], b[1], b[2]); }

// Independent exact test for non-degenerate triangles with small integer coordinates:
// the closed triangles are disjoint iff one of the 17 candidate axes (2 normals, 9 edge
// cross products, 6 in-plane edge normals) strictly separates their projections.
using I3 = std::array<long long, 3>;
I3 sub(const I3& a, const I3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
I3 cross(const I3& a, const I3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
long long dot(const I3& a, const I3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
bool sat_intersect(const std::array<I3, 3>& A, const std::array<I3, 3>& B) {
  std::vector<I3> axes;
  const I3 na = cross(sub(A[1], A[0]), sub(A[2], A[0])), nb = cross(sub(B[1], B[0]), sub(B[2], B[0]));
  axes.push_back(na);
  axes.push_back(nb);
  for (int i = 0; i < 3; ++i) {
    const I3 ea = sub(A[(i + 1) % 3], A[i]), eb = sub(B[(i + 1) % 3], B[i]);
    axes.push_back(cross(na, ea));
    axes.push_back(cross(nb, eb));
    for (int j = 0; j < 3; ++j) axes.push_back(cross(ea, sub(B[(j + 1) % 3], B[j])));
  }
  for (const I3& ax : axes) {
    if (ax[0] == 0 && ax[1] == 0 && ax[2] == 0) continue;
    long long amin = dot(ax, A[0]), amax = amin, bmin = dot(ax, B[0]), bmax = bmin;
    for (int i = 1; i < 3; ++i) {
      amin = std::min(amin, dot(ax, A[i]));
      amax = std::max(amax, dot(ax, A[i]));
      bmin = std::min(bmin, dot(ax, B[i]));
      bmax = std::max(bmax, dot(ax, B[i]));
    }
    if (amax < bmin || bmax < amin) return false;
  }
  return true;
}

}  // namespace

TEST(ExactPredicates, Orient3dSignsOfAUnitTet) {
  const V3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  EXPECT_EQ(orient3d(o, x, y, z), 1);
  EXPECT_EQ(orient3d(x, o, y, z), -1);
  EXPECT_EQ(orient3d(o, x, y, -z), -1);
  EXPECT_EQ(orient3d(o, x, y, V3(0.3, 0.7, 0)), 0);
  // Even permutations keep the sign, odd ones flip it.
  EXPECT_EQ(orient3d(x, y, o, z), 1);
  EXPECT_EQ(orient3d(y, x, o, z), -1);
}

TEST(ExactPredicates, Orient3dIsExactForCoplanarPointsFarFromTheOrigin) {
  // The plane z = x / 2 + y / 4 through exactly representable points, translated by
  // 2^30 (still exact): the fourth point is exactly on it, and one ulp off it is not.
  const double T = std::ldexp(1.0, 30);
  const V3 t(T, T, T);
  const V3 a = V3(0, 0, 0) + t, b = V3(1, 0, 0.5) + t, c = V3(0, 1, 0.25) + t, d = V3(3, 5, 2.75) + t;
  EXPECT_EQ(orient3d(a, b, c, d), 0);
  const V3 up(d.x(), d.y(), std::nextafter(d.z(), 2 * T));
  const V3 down(d.x(), d.y(), std::nextafter(d.z(), 0.0));
  // Normal (b - a) x (c - a) = (-0.5, -0.25, 1) points to +z.
  EXPECT_EQ(orient3d(a, b, c, up), 1);
  EXPECT_EQ(orient3d(a, b, c, down), -1);
}

TEST(ExactPredicates, ZeroVolumeTet) {
  // Four points on the plane x + y + z = 1: zero volume whatever the order.
  const V3 a(1, 0, 0), b(0, 1, 0), c(0, 0, 1), d(0.25, 0.25, 0.5), e(0.25, 0.25, 0.5000001);
  EXPECT_EQ(orient3d(a, b, c, d), 0);
  EXPECT_NE(orient3d(a, b, c, e), 0);
  EXPECT_EQ(orient3d(a, b, c, (a + b) * 0.5), 0);
  EXPECT_EQ(orient3d(a, a, b, c), 0);
  EXPECT_TRUE(collinear(a, b, (a + b) * 0.5));
  EXPECT_FALSE(collinear(a, b, c));
}

TEST(ExactPredicates, CrossingTriangles) {
  const Tri A{V3(0, 0, 0), V3(2, 0, 0), V3(0, 2, 0)};
  const Tri B{V3(0.5, 0.5, -1), V3(0.5, 0.5, 1), V3(3, 3, 0.5)};  // pierces A
  EXPECT_TRUE(tt(A, B));
  EXPECT_TRUE(tt(B, A));
  Tri C = B;
  for (auto& p : C) p.z() += 5;
  EXPECT_FALSE(tt(A, C));
}

TEST(ExactPredicates, TouchingAtAVertexAndAlongAnEdge) {
  const Tri A{V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0)};
  const Tri B{V3(1, 0, 0), V3(2, 0, 1), V3(2, 1, 1)};  // meets A only at (1, 0, 0)
  EXPECT_TRUE(tt(A, B));
  // As faces of one mesh: with distinct ids the touch is a finding, with the id shared it is not.
  EXPECT_TRUE(triangles_intersect_improperly(A, {0, 1, 2}, B, {3, 4, 5}));
  EXPECT_FALSE(triangles_intersect_improperly(A, {0, 1, 2}, B, {1, 4, 5}));
  // A vertex of B on the middle of A's hypotenuse.
  const Tri D{V3(0.5, 0.5, 0), V3(1, 1, 1), V3(1, 1.5, 1)};
  EXPECT_TRUE(tt(A, D));
  // Moved off by one ulp in z: the contact is gone.
  Tri E = D;
  E[0].z() = std::nextafter(0.0, 1.0);
  EXPECT_FALSE(tt(A, E));
}

TEST(ExactPredicates, CoplanarTriangles) {
  const Tri A{V3(0, 0, 0), V3(2, 0, 0), V3(0, 2, 0)};
  const Tri overlap{V3(0.5, 0.5, 0), V3(3, 0.5, 0), V3(0.5, 3, 0)};
  const Tri disjoint{V3(1.5, 1.5, 0), V3(3, 1.5, 0), V3(1.5, 3, 0)};  // beyond the hypotenuse x + y = 2
  const Tri inside{V3(0.1, 0.1, 0), V3(0.5, 0.1, 0), V3(0.1, 0.5, 0)};
  EXPECT_TRUE(tt(A, overlap));
  EXPECT_FALSE(tt(A, disjoint));
  EXPECT_TRUE(tt(A, inside));
  EXPECT_TRUE(tt(inside, A));
}

TEST(ExactPredicates, TrianglesSharingAnEdge) {
  const Tri A{V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0)};  // ids 0 1 2
  const std::array<int, 3> ia{0, 1, 2}, ib{1, 0, 3};
  // Folded along the edge (0, 1): meet in the edge only.
  const Tri bent{V3(1, 0, 0), V3(0, 0, 0), V3(0.5, -1, 0.7)};
  EXPECT_FALSE(triangles_intersect_improperly(A, ia, bent, ib));
  // Flat, on the other side of the edge: a proper neighbour.
  const Tri flat{V3(1, 0, 0), V3(0, 0, 0), V3(0.5, -1, 0)};
  EXPECT_FALSE(triangles_intersect_improperly(A, ia, flat, ib));
  // Flat and folded over onto A (same side): coplanar overlap.
  const Tri folded{V3(1, 0, 0), V3(0, 0, 0), V3(0.5, 0.2, 0)};
  EXPECT_TRUE(triangles_intersect_improperly(A, ia, folded, ib));
  EXPECT_TRUE(triangles_intersect_improperly(folded, ib, A, ia));
  // Folded by a dihedral angle barely off 0 (third corner one ulp above the plane): only the edge.
  const Tri almost{V3(1, 0, 0), V3(0, 0, 0), V3(0.5, 0.2, std::nextafter(0.0, 1.0))};
  EXPECT_FALSE(triangles_intersect_improperly(A, ia, almost, ib));
  // The same three ids: a duplicated face.
  EXPECT_TRUE(triangles_intersect_improperly(A, ia, A, {2, 0, 1}));
}

TEST(ExactPredicates, TrianglesSharingAVertex) {
  const Tri A{V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0)};  // shared corner s = (0, 0, 0), id 0
  const std::array<int, 3> ia{0, 1, 2}, ib{0, 3, 4};
  // A fan neighbour in another direction: only s in common.
  const Tri apart{V3(0, 0, 0), V3(-1, 0, 0.2), V3(-1, -1, 0.5)};
  EXPECT_FALSE(triangles_intersect_improperly(A, ia, apart, ib));
  // Coplanar wedges meeting only at s.
  const Tri wedge{V3(0, 0, 0), V3(-1, 0.5, 0), V3(-1, -1, 0)};
  EXPECT_FALSE(triangles_intersect_improperly(A, ia, wedge, ib));
  // Coplanar and overlapping A.
  const Tri over{V3(0, 0, 0), V3(1, 1, 0), V3(-1, 1, 0)};
  EXPECT_TRUE(triangles_intersect_improperly(A, ia, over, ib));
  // Not coplanar, B's opposite edge pierces A.
  const Tri pierce{V3(0, 0, 0), V3(0.3, 0.3, -1), V3(0.3, 0.3, 1)};
  EXPECT_TRUE(triangles_intersect_improperly(A, ia, pierce, ib));
  EXPECT_TRUE(triangles_intersect_improperly(pierce, ib, A, ia));
  // Not coplanar, an edge from s of B runs through A's interior, the rest of B above A.
  const Tri along{V3(0, 0, 0), V3(0.3, 0.3, 0), V3(0.3, 0.3, 1)};
  EXPECT_TRUE(triangles_intersect_improperly(A, ia, along, ib));
  // Not coplanar, B's edge from s along A's edge (0,0,0)-(1,0,0), B standing up: they share a segment.
  const Tri stand{V3(0, 0, 0), V3(0.5, 0, 0), V3(0.5, 0, 1)};
  EXPECT_TRUE(triangles_intersect_improperly(A, ia, stand, ib));
  // The same geometry with distinct ids is a plain intersection.
  EXPECT_TRUE(triangles_intersect_improperly(A, ia, apart, {5, 3, 4}));
}

TEST(ExactPredicates, ZeroAreaTrianglesAreSegmentsOrPoints) {
  const Tri A{V3(0, 0, 0), V3(2, 0, 0), V3(0, 2, 0)};
  const Tri seg{V3(0.5, 0.5, -1), V3(0.5, 0.5, 1), V3(0.5, 0.5, 0.25)};  // vertical segment through A
  EXPECT_TRUE(tt(A, seg));
  EXPECT_TRUE(tt(seg, A));
  const Tri seg_off{V3(5, 5, -1), V3(5, 5, 1), V3(5, 5, 0)};
  EXPECT_FALSE(tt(A, seg_off));
  const Tri point{V3(0.5, 0.5, 0), V3(0.5, 0.5, 0), V3(0.5, 0.5, 0)};
  EXPECT_TRUE(tt(A, point));
  const Tri point_off{V3(0.5, 0.5, 1e-300), V3(0.5, 0.5, 1e-300), V3(0.5, 0.5, 1e-300)};
  EXPECT_FALSE(tt(A, point_off));
  // Two crossing segments, and a point on a segment.
  const Tri s1{V3(-1, 0, 0), V3(1, 0, 0), V3(0, 0, 0)}, s2{V3(0, -1, 0), V3(0, 1, 0), V3(0, 1, 0)};
  EXPECT_TRUE(tt(s1, s2));
  EXPECT_TRUE(tt(s1, Tri{V3(0.5, 0, 0), V3(0.5, 0, 0), V3(0.5, 0, 0)}));
}

TEST(ExactPredicates, AgreesWithAnIntegerSeparatingAxisTest) {
  // Coordinates in [-3, 3]: many exact touches, shared planes and parallel edges.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-3, 3);
  int tested = 0, hits = 0;
  while (tested < 4000) {
    std::array<I3, 3> A, B;
    for (auto* T : {&A, &B})
      for (auto& p : *T) p = {coord(rng), coord(rng), coord(rng)};
    const I3 na = cross(sub(A[1], A[0]), sub(A[2], A[0])), nb = cross(sub(B[1], B[0]), sub(B[2], B[0]));
    if (dot(na, na) == 0 || dot(nb, nb) == 0) continue;
    Tri a, b;
    for (int i = 0; i < 3; ++i) {
      a[i] = V3(double(A[i][0]), double(A[i][1]), double(A[i][2]));
      b[i] = V3(double(B[i][0]), double(B[i][1]), double(B[i][2]));
    }
    const bool expected = sat_intersect(A, B);
    ASSERT_EQ(tt(a, b), expected) << "case " << tested;
    hits += expected;
    ++tested;
  }
  // Both outcomes occur often enough for the comparison to mean something.
  EXPECT_GT(hits, 400);
  EXPECT_LT(hits, 3600);
}
