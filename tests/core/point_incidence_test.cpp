// The triangles at each point: every (row, corner) in range listed once under its point, rows
// ascending; ids out of range left out.
#include "core/base/point_incidence.h"

#include <gtest/gtest.h>

#include "core/mesh/procedural_meshes.h"

using namespace shellmaps;

TEST(PointIncidence, ListsEachCornerOnceUnderItsPointInRowOrder) {
  const TriMesh m = make_icosphere(2);
  const PointIncidence at = triangles_at_points(m.F, m.num_vertices());
  ASSERT_EQ(static_cast<int>(at.start.size()), m.num_vertices() + 1);
  EXPECT_EQ(static_cast<Eigen::Index>(at.rows.size()), 3 * m.F.rows());
  for (int p = 0; p < m.num_vertices(); ++p) {
    EXPECT_EQ(at.count(p), p < 12 ? 5 : 6) << "point " << p;  // the icosahedron's corners have 5
    for (int q = 0; q < at.count(p); ++q) {
      const int t = at.begin(p)[q];
      EXPECT_TRUE(m.F(t, 0) == p || m.F(t, 1) == p || m.F(t, 2) == p);
      if (q > 0) {
        EXPECT_LT(at.begin(p)[q - 1], t);
      }
    }
  }
}

TEST(PointIncidence, IdsOutOfRangeAreLeftOut) {
  MatrixX3i T(2, 3);
  T << 0, 1, 5, 1, 2, -1;
  const PointIncidence at = triangles_at_points(T, 3);
  EXPECT_EQ(at.count(0), 1);
  EXPECT_EQ(at.count(1), 2);
  EXPECT_EQ(at.count(2), 1);
  EXPECT_EQ(at.rows.size(), 4u);
  EXPECT_EQ(triangles_at_points(T, 0).start.size(), 1u);
}
