// Tests of core/texture/seamless_atlas.h (spec §10): a cylinder and a torus cut open (one chart
// meeting itself, its periods 1 in UV) laid out turned by an arbitrary angle and shifted come
// out seamless for a tile that does not divide the period: residual ~0, the scale the closed
// form (3 tiles of 0.3 per period), every face congruent to its input times that scale, and
// the tile pattern continuing across the seam (the two copies of each seam vertex at the same
// place within their tile); so do two charts related by any rigid motion. On an LSCM atlas of a
// bumpy sphere (seams not isometric) the rigid moves alone keep the charts apart and undistorted.
#include "core/texture/seamless_atlas.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/uv_overlaps.h"
#include "core/texture/texture_atlas.h"
#include "support/cut_cylinder.h"
#include "support/two_chart_patch.h"

namespace shellmaps {
namespace {

// All UVs turned by `angle` about the origin and shifted: the same layout, no longer on the axes.
void turn_uvs(TriMesh& m, double angle, const Eigen::Vector2d& shift) {
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const double u = m.UV(f, 2 * c), v = m.UV(f, 2 * c + 1);
      m.UV(f, 2 * c) = std::cos(angle) * u - std::sin(angle) * v + shift.x();
      m.UV(f, 2 * c + 1) = std::sin(angle) * u + std::cos(angle) * v + shift.y();
    }
}

double uv_edge(const MatrixX6d& uv, int f, int c) {
  const int d = (c + 1) % 3;
  return std::hypot(uv(f, 2 * d) - uv(f, 2 * c), uv(f, 2 * d + 1) - uv(f, 2 * c + 1));
}

void expect_seamless(const TriMesh& input, double tile, const std::string& what) {
  TriMesh m = input;
  turn_uvs(m, 0.4, {0.17, -0.05});
  SeamlessOptions rigid_turns;  // the re-solve keeps the rigid layout's turns (already seamless)
  rigid_turns.cross_field = false;
  const SeamlessAtlas s = seamless_atlas(m, tile, rigid_turns);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_EQ(s.charts, 1) << what;
  EXPECT_GT(s.before.max, 0.1) << what;
  EXPECT_LT(s.after.max, 1e-9) << what;
  EXPECT_NEAR(s.scale, 0.9, 1e-12) << what;  // period 1 -> 3 tiles of 0.3
  for (int f = 0; f < m.num_faces(); ++f)  // a rigid motion and the one scale
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(uv_edge(s.uv, f, c), s.scale * uv_edge(m.UV, f, c), 1e-12) << what;
  // The tile pattern continues: both UVs of a seam vertex sit at one place in their tiles.
  double worst = 0;
  for (const SeamEdgeUV& e : seam_edges_of(m.F, s.uv))
    for (const auto& [p, q] : {std::make_pair(e.a0, e.b0), std::make_pair(e.a1, e.b1)}) {
      const Eigen::Vector2d d = (p - q) / tile;
      worst = std::max(worst, (d - d.array().round().matrix()).norm());
    }
  EXPECT_LT(worst, 1e-9) << what;
}

TEST(SeamlessAtlas, CutCylinderAndTorusBecomeSeamless) {
  expect_seamless(test::cut_cylinder(12, 3), 0.3, "cylinder");
  expect_seamless(test::cut_torus(16, 8), 0.3, "torus");
}

TEST(SeamlessAtlas, TwoChartsTurnedByAnyAngleBecomeSeamless) {
  // Chart 1 is chart 0's continuation turned by 0.7 rad and shifted (an isometric seam).
  const TriMesh two = test::two_chart_patch(6, 0.7, {2.5, 1.5}, false);
  SeamlessOptions rigid_turns;
  rigid_turns.cross_field = false;
  const SeamlessAtlas s = seamless_atlas(two, 0.1, rigid_turns);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_EQ(s.charts, 2);
  EXPECT_GT(s.before.max, 0.1);
  EXPECT_LT(s.after.max, 1e-9);
  EXPECT_DOUBLE_EQ(s.scale, 1.0);  // no chart meets itself: no period to fit
  TriMesh out = two;
  out.UV = s.uv;
  EXPECT_TRUE(find_uv_overlaps(out).pairs.empty());
}

TEST(SeamlessAtlas, AnAtlasKeepsItsChartsApartAndUndistorted) {
  // An LSCM atlas: each chart flattened on its own, so the two copies of a seam differ in
  // length and no rigid move makes it seamless; the residual is measured on the same seams.
  TriMesh m = make_bumpy_sphere(2);
  ASSERT_TRUE(apply_texture_atlas(m).ok());
  const double tile = 0.05;
  SeamlessOptions rigid;  // rigid moves only (the re-solve: seamless_solve_test.cpp)
  rigid.solve = false;
  const SeamlessAtlas s = seamless_atlas(m, tile, rigid);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_FALSE(s.solved);
  EXPECT_GT(s.charts, 1);
  EXPECT_GT(s.before.seam_edges, 0);
  EXPECT_EQ(s.after.seam_edges, s.before.seam_edges);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(uv_edge(s.uv, f, c), s.scale * uv_edge(m.UV, f, c), 1e-12);
  TriMesh out = m;
  out.UV = s.uv;
  EXPECT_TRUE(find_uv_overlaps(out).pairs.empty());
  // Without UVs, or with no tile, it refuses.
  EXPECT_FALSE(seamless_atlas(make_icosphere(1), tile).status.ok());
  EXPECT_FALSE(seamless_atlas(m, 0).status.ok());
}

}  // namespace
}  // namespace shellmaps
