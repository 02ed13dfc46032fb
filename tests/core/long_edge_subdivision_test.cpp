// Tests of core/mesh/long_edge_subdivision.h: no edge longer than the tolerance afterwards, a
// closed mesh stays closed and conforming, area vectors are kept, the vertex origins reproduce
// the new points, and bad input is refused.
#include "core/mesh/long_edge_subdivision.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>

#include <Eigen/Geometry>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

double longest_edge(const MatrixX3d& V, const MatrixX3i& F) {
  double m = 0;
  for (int f = 0; f < F.rows(); ++f)
    for (int e = 0; e < 3; ++e) m = std::max(m, (V.row(F(f, e)) - V.row(F(f, (e + 1) % 3))).norm());
  return m;
}

Eigen::Vector3d area_vector(const MatrixX3d& V, const MatrixX3i& F) {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
    a += 0.5 * (p1 - p0).cross(p2 - p0);
  }
  return a;
}

TEST(LongEdgeSubdivision, NoEdgeIsLongerThanTheTolerance) {
  // A patch with long thin triangles (sx = 3, sy = 0.5 over 3 x 2 squares).
  const TriMesh m = make_planar_patch(3, 2, 3.0, 0.5);
  for (double tol : {0.7, 0.2, 0.05}) {
    const SubdividedMesh s = subdivide_long_edges(m.V, m.F, tol);
    ASSERT_TRUE(s.status.ok()) << s.status.message;
    EXPECT_LE(longest_edge(s.V, s.F), tol * (1 + 1e-12)) << tol;
    EXPECT_GT(s.F.rows(), m.F.rows());
    // Input vertices keep their rows; the area vector (a plane: area times +z) is kept.
    EXPECT_EQ(s.V.topRows(m.V.rows()), m.V);
    EXPECT_LT((area_vector(s.V, s.F) - area_vector(m.V, m.F)).norm(), 1e-12);
    // Every triangle keeps the orientation of the plane (normal +z).
    for (int f = 0; f < s.F.rows(); ++f) {
      const Eigen::Vector3d p0 = s.V.row(s.F(f, 0)), p1 = s.V.row(s.F(f, 1)), p2 = s.V.row(s.F(f, 2));
      ASSERT_GT((p1 - p0).cross(p2 - p0).z(), 0) << "face " << f;
    }
  }
  // Each output face names the input face it is part of: their areas add up per input face.
  const SubdividedMesh s = subdivide_long_edges(m.V, m.F, 0.2);
  ASSERT_EQ(s.face_origin.size(), s.F.rows());
  Eigen::VectorXd area = Eigen::VectorXd::Zero(m.F.rows());
  for (int f = 0; f < s.F.rows(); ++f) {
    const Eigen::Vector3d p0 = s.V.row(s.F(f, 0)), p1 = s.V.row(s.F(f, 1)), p2 = s.V.row(s.F(f, 2));
    area[s.face_origin[f]] += 0.5 * (p1 - p0).cross(p2 - p0).norm();
  }
  for (int f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d p0 = m.V.row(m.F(f, 0)), p1 = m.V.row(m.F(f, 1)), p2 = m.V.row(m.F(f, 2));
    EXPECT_NEAR(area[f], 0.5 * (p1 - p0).cross(p2 - p0).norm(), 1e-12) << "face " << f;
  }
  // A tolerance above every edge changes nothing.
  const SubdividedMesh same = subdivide_long_edges(m.V, m.F, 10.0);
  EXPECT_EQ(same.F, m.F);
  EXPECT_EQ(same.rounds, 0);
}

TEST(LongEdgeSubdivision, ClosedMeshStaysClosedAndConforming) {
  const TriMesh m = make_icosphere(1);
  const SubdividedMesh s = subdivide_long_edges(m.V, m.F, 0.13);
  ASSERT_TRUE(s.status.ok());
  EXPECT_LE(longest_edge(s.V, s.F), 0.13);
  // Each directed edge once, and its reverse once: no T-junction, no crack, one orientation.
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < s.F.rows(); ++f)
    for (int e = 0; e < 3; ++e) ++directed[{s.F(f, e), s.F(f, (e + 1) % 3)}];
  for (const auto& [edge, count] : directed) {
    ASSERT_EQ(count, 1);
    ASSERT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
  // Euler characteristic of a sphere (every vertex is used).
  EXPECT_EQ(s.V.rows() - static_cast<long>(directed.size() / 2) + s.F.rows(), 2);
}

TEST(LongEdgeSubdivision, OriginsReproduceTheNewPoints) {
  const TriMesh m = make_torus(1.0, 0.3, 8, 5);
  const SubdividedMesh s = subdivide_long_edges(m.V, m.F, 0.1);
  ASSERT_TRUE(s.status.ok());
  for (int i = 0; i < s.V.rows(); ++i) {
    Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      if (s.origin.ids(i, k) < 0) {
        EXPECT_EQ(s.origin.weights(i, k), 0.0);
        continue;
      }
      p += s.origin.weights(i, k) * m.V.row(s.origin.ids(i, k));
      sum += s.origin.weights(i, k);
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    EXPECT_LT((p - s.V.row(i)).norm(), 1e-12) << "vertex " << i;
    EXPECT_EQ(s.origin.nearest[i], s.origin.ids(i, 0));
    for (int k = 1; k < 3; ++k) EXPECT_LE(s.origin.weights(i, k), s.origin.weights(i, 0));
  }
}

TEST(LongEdgeSubdivision, BadInputIsRefused) {
  const TriMesh m = make_planar_patch(2, 2);
  EXPECT_FALSE(subdivide_long_edges(m.V, m.F, 0.0).status.ok());
  EXPECT_FALSE(subdivide_long_edges(m.V, m.F, -1.0).status.ok());
  const SubdividedMesh big = subdivide_long_edges(m.V, m.F, 1e-4, 10000);
  EXPECT_EQ(big.status.code, StatusCode::InvalidArgument);
  EXPECT_NE(big.status.message.find("larger tolerance"), std::string::npos);
  MatrixX3i F = m.F;
  F(5, 1) = 99;
  const SubdividedMesh bad = subdivide_long_edges(m.V, F, 0.1);
  EXPECT_EQ(bad.status.face, 5);
}

}  // namespace
}  // namespace shellmaps
