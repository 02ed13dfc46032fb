// Tests of core/geometry/closest_point.h against brute force (every face, an independent
// point-triangle distance) on random points, plus threading and edge cases.
#include "core/geometry/closest_point.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <limits>
#include <random>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

double segment_sq(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).squaredNorm();
}

// Brute force: the plane projection when it falls inside the triangle, else the nearest edge.
double triangle_sq(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const Eigen::Vector3d q = p - n * ((p - a).dot(n) / n.squaredNorm());
  const double wa = (b - q).cross(c - q).dot(n), wb = (c - q).cross(a - q).dot(n), wc = (a - q).cross(b - q).dot(n);
  if (wa >= 0 && wb >= 0 && wc >= 0) return (p - q).squaredNorm();
  return std::min({segment_sq(p, a, b), segment_sq(p, b, c), segment_sq(p, c, a)});
}

double brute_sq(const TriMesh& m, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int f = 0; f < m.num_faces(); ++f)
    best = std::min(best, triangle_sq(p, m.V.row(m.F(f, 0)), m.V.row(m.F(f, 1)), m.V.row(m.F(f, 2))));
  return best;
}

void check_against_brute_force(const TriMesh& m, double spread, unsigned seed) {
  const ClosestPointQuery q(m.V, m.F);
  ASSERT_EQ(q.num_faces(), m.num_faces());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-spread, spread);
  for (int s = 0; s < 300; ++s) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const ClosestPointQuery::Hit hit = q.closest(p);
    const double expect = brute_sq(m, p);
    ASSERT_GE(hit.face, 0);
    EXPECT_NEAR(hit.squared_distance, expect, 1e-12 * (1.0 + expect)) << "sample " << s;
    // The returned point lies on the returned face.
    const Eigen::Vector3d a = m.V.row(m.F(hit.face, 0)), b = m.V.row(m.F(hit.face, 1)), c = m.V.row(m.F(hit.face, 2));
    EXPECT_LT(triangle_sq(hit.point, a, b, c), 1e-20) << "sample " << s;
    EXPECT_NEAR((p - hit.point).squaredNorm(), hit.squared_distance, 1e-14);
  }
}

TEST(ClosestPoint, MatchesBruteForceOnAnIcosphere) { check_against_brute_force(make_icosphere(2), 1.6, 1u); }

TEST(ClosestPoint, MatchesBruteForceOnATorus) { check_against_brute_force(make_torus(1.0, 0.35, 20, 12), 1.6, 2u); }

TEST(ClosestPoint, MatchesBruteForceOnAnOpenPatch) {
  // Off the patch the closest point is on its boundary edges or corners.
  TriMesh m = make_planar_patch(7, 5, 1.0, 0.6);
  check_against_brute_force(m, 1.5, 3u);
}

TEST(ClosestPoint, PointsOnTheSurfaceAreTheirOwnClosestPoint) {
  const TriMesh m = make_icosphere(2);
  const ClosestPointQuery q(m.V, m.F);
  for (int i = 0; i < m.num_vertices(); ++i) {
    const ClosestPointQuery::Hit hit = q.closest(m.V.row(i).transpose());
    EXPECT_LT(hit.squared_distance, 1e-28) << i;
  }
}

TEST(ClosestPoint, ThreadedBatchEqualsSequentialQueries) {
  const TriMesh m = make_torus(1.0, 0.4, 24, 16);
  const ClosestPointQuery q(m.V, m.F);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  MatrixX3d P(2000, 3);
  for (int r = 0; r < P.rows(); ++r) P.row(r) << u(rng), u(rng), u(rng);
  const auto hits = q.closest_all(P, 4);
  ASSERT_EQ(hits.size(), 2000u);
  for (int r = 0; r < P.rows(); ++r) {
    const auto h = q.closest(P.row(r).transpose());
    EXPECT_EQ(hits[r].face, h.face);
    EXPECT_EQ(hits[r].squared_distance, h.squared_distance);
  }
}

TEST(ClosestPoint, EmptyAndDegenerateFacesAreLeftOut) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2,  // collinear: zero area
      0, 1, 3;
  const ClosestPointQuery q(m.V, m.F);
  EXPECT_EQ(q.num_faces(), 1);
  const auto hit = q.closest(Eigen::Vector3d(0.25, 0.25, 2.0));
  EXPECT_EQ(hit.face, 1);
  EXPECT_NEAR(hit.squared_distance, 4.0, 1e-14);
  const ClosestPointQuery none(m.V, MatrixX3i(0, 3));
  EXPECT_EQ(none.closest(Eigen::Vector3d::Zero()).face, -1);
  EXPECT_TRUE(std::isinf(none.closest(Eigen::Vector3d::Zero()).squared_distance));
}

}  // namespace
}  // namespace shellmaps
