// Stars certified embedded: every star of a convex polyhedron, none that winds twice, is open or
// is folded over itself; and no certified star has two triangles that meet improperly (the exact
// test, core/geometry/exact_predicates.h, on every pair of its triangles).
#include "core/geometry/embedded_stars.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/geometry/exact_predicates.h"
#include "core/mesh/procedural_meshes.h"

using namespace shellmaps;

namespace {

std::array<Eigen::Vector3d, 3> corners(const MatrixX3d& X, const MatrixX3i& T, Eigen::Index t) {
  return {X.row(T(t, 0)).transpose(), X.row(T(t, 1)).transpose(), X.row(T(t, 2)).transpose()};
}
std::array<int, 3> ids(const MatrixX3i& T, Eigen::Index t) { return {T(t, 0), T(t, 1), T(t, 2)}; }

// Pairs of triangles holding v that meet improperly (exact test).
int improper_pairs_in_star(const MatrixX3d& X, const MatrixX3i& T, int v) {
  std::vector<Eigen::Index> star;
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    if (T(t, 0) == v || T(t, 1) == v || T(t, 2) == v) star.push_back(t);
  int count = 0;
  for (size_t a = 0; a < star.size(); ++a)
    for (size_t b = a + 1; b < star.size(); ++b)
      count += triangles_intersect_improperly(corners(X, T, star[a]), ids(T, star[a]), corners(X, T, star[b]),
                                              ids(T, star[b]));
  return count;
}

// A fan around point 0 over link points 1..m at the given angles and heights, closed or open.
void fan(const std::vector<double>& angles, const std::vector<double>& z, bool closed, MatrixX3d& X, MatrixX3i& T) {
  const int m = static_cast<int>(angles.size());
  X.resize(m + 1, 3);
  X.row(0) << 0, 0, 0;
  for (int i = 0; i < m; ++i) X.row(i + 1) << std::cos(angles[i]), std::sin(angles[i]), z[i];
  const int count = closed ? m : m - 1;
  T.resize(count, 3);
  for (int i = 0; i < count; ++i) T.row(i) << 0, 1 + i, 1 + (i + 1) % m;
}

}  // namespace

TEST(EmbeddedStars, EveryStarOfAConvexPolyhedronIsCertified) {
  const TriMesh m = make_icosphere(2);
  const std::vector<char> e = embedded_stars(m.V, m.F, m.num_vertices(), 2);
  ASSERT_EQ(static_cast<int>(e.size()), m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) EXPECT_TRUE(e[v]) << "vertex " << v;
  // Ids without triangles are not certified.
  const std::vector<char> more = embedded_stars(m.V, m.F, m.num_vertices() + 3, 1);
  EXPECT_FALSE(more[m.num_vertices() + 1]);
}

TEST(EmbeddedStars, AStarThatWindsTwiceIsNotCertified) {
  // Ten sectors of 72 degrees: two turns, each triangle of one orientation seen from above.
  std::vector<double> a, z;
  for (int i = 0; i < 10; ++i) {
    a.push_back(4 * M_PI * i / 10);
    z.push_back(0.05 * i);
  }
  MatrixX3d X;
  MatrixX3i T;
  fan(a, z, true, X, T);
  EXPECT_FALSE(embedded_stars(X, T, static_cast<int>(X.rows()))[0]);
  // One turn of the same kind is certified.
  a.resize(5);
  z.resize(5);
  for (int i = 0; i < 5; ++i) a[i] = 2 * M_PI * i / 5;
  fan(a, z, true, X, T);
  EXPECT_TRUE(embedded_stars(X, T, static_cast<int>(X.rows()))[0]);
  // Open (a boundary point): not certified.
  fan(a, z, false, X, T);
  EXPECT_FALSE(embedded_stars(X, T, static_cast<int>(X.rows()))[0]);
}

TEST(EmbeddedStars, TwoConesMeetingAtAPointAreNotCertified) {
  // A pinched vertex: two cones of four triangles share only their apex 0, so its link is two
  // cycles (point 0's star is not one disc), though every triangle faces up.
  MatrixX3d X(9, 3);
  X.row(0) << 0, 0, 0;
  for (int i = 0; i < 4; ++i) {
    const double a = M_PI / 2 * i;
    X.row(1 + i) << std::cos(a), std::sin(a), 0.2;
    X.row(5 + i) << 2 * std::cos(a + 0.3), 2 * std::sin(a + 0.3), 0.5;
  }
  MatrixX3i T(8, 3);
  for (int i = 0; i < 4; ++i) {
    T.row(i) << 0, 1 + i, 1 + (i + 1) % 4;
    T.row(4 + i) << 0, 5 + i, 5 + (i + 1) % 4;
  }
  EXPECT_FALSE(embedded_stars(X, T, 9)[0]);
  EXPECT_TRUE(embedded_stars(X, T.topRows(4), 9)[0]);  // one cone alone is certified
}

TEST(EmbeddedStars, AFoldedStarIsNotCertified) {
  // The middle vertex of a planar patch moved in its plane past its link: its star folds over
  // itself, and two of its triangles do meet improperly (they overlap in the plane).
  const TriMesh m = make_planar_patch(6, 6);
  int v = 0;
  for (int i = 0; i < m.num_vertices(); ++i)
    if ((m.V.row(i) - Eigen::RowVector3d(0.5, 0.5, 0)).norm() < (m.V.row(v) - Eigen::RowVector3d(0.5, 0.5, 0)).norm())
      v = i;
  MatrixX3d X = m.V;
  EXPECT_TRUE(embedded_stars(X, m.F, m.num_vertices())[v]);
  X(v, 0) += 0.4;  // cells are 1/6 wide
  ASSERT_GT(improper_pairs_in_star(X, m.F, v), 0);
  EXPECT_FALSE(embedded_stars(X, m.F, m.num_vertices())[v]);
}

TEST(EmbeddedStars, NoCertifiedStarHasAnImproperPair) {
  const TriMesh m = make_icosphere(2);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  int certified = 0, refused = 0, improper = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const double sigma = 0.03 * trial;
    MatrixX3d X = m.V;
    for (int i = 0; i < X.rows(); ++i)
      for (int d = 0; d < 3; ++d) X(i, d) += sigma * noise(rng);
    const std::vector<char> e = embedded_stars(X, m.F, m.num_vertices(), 1 + trial % 2);
    for (int v = 0; v < m.num_vertices(); ++v) {
      const int bad = improper_pairs_in_star(X, m.F, v);
      improper += bad > 0;
      if (e[v]) {
        ++certified;
        EXPECT_EQ(bad, 0) << "trial " << trial << " vertex " << v;
      } else {
        ++refused;
      }
    }
  }
  // The noisy trials must fold some stars, and most stars must still be certified.
  EXPECT_GT(improper, 10);
  EXPECT_GT(refused, improper);
  EXPECT_GT(certified, refused);
}
