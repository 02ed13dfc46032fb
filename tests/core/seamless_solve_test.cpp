// Tests of core/texture/seamless_solve.h (spec §10): the exact orientation count on triangles
// of known sign; on LSCM atlases of a torus and a bumpy sphere (seams not isometric; the cones a
// cross field places, none on the torus and the Euler minimum of 8 on the sphere) the
// re-solve leaves every seam transition a symmetry of the tiling to round-off (recomputed by
// core/texture/seam_residual.h from the UVs alone), no flipped UV triangle (recounted), whole
// tiles for every rounded translation, and a distortion that rises but stays bounded; a layout
// that is already seamless comes back unchanged.
#include "core/texture/seamless_solve.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/uv_charts.h"
#include "core/stretch/chart_stretch.h"
#include "core/texture/seam_residual.h"
#include "core/texture/seamless_atlas.h"
#include "core/texture/texture_atlas.h"
#include "support/cut_cylinder.h"

namespace shellmaps {
namespace {

TEST(SeamlessSolve, FlippedFacesAreCountedExactly) {
  MatrixX6d uv(4, 6);
  uv.row(0) << 0, 0, 1, 0, 0, 1;              // counterclockwise
  uv.row(1) << 0, 0, 0, 1, 1, 0;              // clockwise
  uv.row(2) << 0, 0, 1, 1, 2, 2;              // collinear
  uv.row(3) << 0, 0, 1, 1e-300, 2, 3e-300;    // positive, though rounding would call it zero
  EXPECT_FALSE(uv_face_flipped(uv, 0));
  EXPECT_TRUE(uv_face_flipped(uv, 1));
  EXPECT_TRUE(uv_face_flipped(uv, 2));
  EXPECT_FALSE(uv_face_flipped(uv, 3));
  EXPECT_EQ(flipped_uv_faces(uv), 2);
}

void expect_seamless_atlas(TriMesh m, double tile, int cones, const char* what) {
  ASSERT_TRUE(apply_texture_atlas(m).ok()) << what;
  const SeamlessAtlas s = seamless_atlas(m, tile);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_TRUE(s.solved) << what << ": " << s.warning;
  EXPECT_GT(s.before.max, 0.1) << what;
  const SeamResidual after = seam_residual(m.F, s.uv, tile);
  EXPECT_GE(after.seam_edges, s.before.seam_edges) << what;  // cuts through cones inside charts add seams
  EXPECT_LT(after.max, 1e-9) << what;
  EXPECT_EQ(flipped_uv_faces(s.uv), 0) << what;
  EXPECT_TRUE(s.field_turns) << what;  // the cones where a cross field places them
  EXPECT_EQ(s.solve.cones, cones) << what;
  EXPECT_EQ(s.field_singularities, cones) << what;
  TriMesh out = m;
  out.UV = s.uv;
  EXPECT_EQ(compute_uv_charts(out).count, s.charts) << what;
  const double l2 = compute_chart_stretch(out).l2;
  EXPECT_DOUBLE_EQ(l2, s.l2_stretch_after) << what;
  EXPECT_GE(l2, s.l2_stretch_before) << what;  // the rigid layout was each chart's LSCM map
  EXPECT_LT(l2, 1.5) << what;
}

TEST(SeamlessSolve, AtlasesOfATorusAndABumpySphereBecomeSeamless) {
  expect_seamless_atlas(make_torus(1.0, 0.4, 32, 16), 0.1, 0, "torus");  // a torus needs no cone
  expect_seamless_atlas(make_bumpy_sphere(2), 0.1, 8, "bumpy sphere");     // the fewest for genus 0 (8 quarters)
}

TEST(SeamlessSolve, ASeamlessLayoutComesBackUnchanged) {
  const TriMesh m = test::cut_torus(16, 8);
  const MatrixX6d reference = 3 * m.UV;  // periods of 3 tiles
  const SeamlessSolve s = seamless_solve(m, reference);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_EQ(s.cones, 0);
  EXPECT_EQ(s.flipped_faces, 0);
  EXPECT_LT(s.rounding_max, 1e-9);
  // Unchanged up to a global translation (the one motion the energy does not see).
  MatrixX6d d = s.uv - reference;
  const double du = d(0, 0), dv = d(0, 1);
  for (int c = 0; c < 3; ++c) {
    d.col(2 * c).array() -= du;
    d.col(2 * c + 1).array() -= dv;
  }
  EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(std::hypot(du, dv), 1e-6);
}

}  // namespace
}  // namespace shellmaps
