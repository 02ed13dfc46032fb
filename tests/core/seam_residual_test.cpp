// Tests of core/texture/seam_residual.h (spec §10): a cylinder cut once (its seam the translation
// by its UV period 1) is seamless for tiles that divide the period and off by the closed-form
// remainder otherwise; two charts related by a quarter turn and whole tiles are seamless, by
// another angle they are not; edges inside a chart are no seams.
#include "core/texture/seam_residual.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/cut_cylinder.h"
#include "support/two_chart_patch.h"

namespace shellmaps {
namespace {

TEST(SeamResidual, CutCylinderIsSeamlessForTilesDividingItsPeriod) {
  const TriMesh m = test::cut_cylinder(12, 3);
  const SeamResidual whole = seam_residual(m.F, m.UV, 0.25);
  EXPECT_EQ(whole.seam_edges, 3);
  EXPECT_LT(whole.max, 1e-12);
  // Period 1 over tiles of 0.3: 3.333 tiles, the nearest whole number 3, a third of a tile off.
  const SeamResidual off = seam_residual(m.F, m.UV, 0.3);
  EXPECT_EQ(off.seam_edges, 3);
  EXPECT_NEAR(off.max, 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(off.mean, 1.0 / 3.0, 1e-9);
}

TEST(SeamResidual, QuarterTurnsAndWholeTilesAreSymmetriesOtherAnglesNot) {
  const double tile = 0.125;
  const TriMesh quarter = test::two_chart_patch(4, M_PI / 2, {3 * tile, -5 * tile}, false);
  const SeamResidual a = seam_residual(quarter.F, quarter.UV, tile);
  EXPECT_EQ(a.seam_edges, 4);  // the 4 edges on x = 0.5
  EXPECT_LT(a.max, 1e-9);
  int k = -1;
  seam_edge_residual(seam_edges_of(quarter.F, quarter.UV)[0], tile, &k);
  EXPECT_TRUE(k == 1 || k == 3);  // a quarter turn one way or the other, by the side
  // Half a tile off: residual 0.5 exactly.
  const TriMesh half = test::two_chart_patch(4, M_PI / 2, {3.5 * tile, -5 * tile}, false);
  EXPECT_NEAR(seam_residual(half.F, half.UV, tile).max, 0.5, 1e-9);
  // Turned by 0.3 rad: the edge's far end misses by about 0.3 of its length (0.25 = 2 tiles).
  const TriMesh turned = test::two_chart_patch(4, 0.3, {3 * tile, 0}, false);
  EXPECT_GT(seam_residual(turned.F, turned.UV, tile).max, 0.2);
}

}  // namespace
}  // namespace shellmaps
