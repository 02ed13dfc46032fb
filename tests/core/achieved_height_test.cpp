// Tests of core/generation/achieved_height.h: per-face means and summaries, recomputed by hand.
#include "core/generation/achieved_height.h"

#include <gtest/gtest.h>

namespace shellmaps {
namespace {

TEST(AchievedHeight, FaceMeansAndSummariesOfATwoTriangleStrip) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 1, 3, 2;
  Eigen::VectorXd requested(4), fraction(4);
  requested << 2, 4, 6, 8;
  fraction << 1, 0.5, 1, 1;
  const AchievedHeight a = summarize_achieved_height(m, requested, fraction);
  EXPECT_DOUBLE_EQ(a.vertex[1], 2.0);
  EXPECT_DOUBLE_EQ(a.vertex[3], 8.0);
  EXPECT_DOUBLE_EQ(a.face[0], (2.0 + 2.0 + 6.0) / 3);
  EXPECT_DOUBLE_EQ(a.face[1], (2.0 + 8.0 + 6.0) / 3);
  EXPECT_DOUBLE_EQ(a.face_fraction[0], 2.5 / 3);
  EXPECT_DOUBLE_EQ(a.min_fraction, 0.5);
  EXPECT_DOUBLE_EQ(a.mean_fraction, 3.5 / 4);
  EXPECT_DOUBLE_EQ(a.full_height_face_share, 0.0);  // vertex 1 is in both faces
  fraction[1] = 1;
  EXPECT_DOUBLE_EQ(summarize_achieved_height(m, requested, fraction).full_height_face_share, 1.0);
}

}  // namespace
}  // namespace shellmaps
