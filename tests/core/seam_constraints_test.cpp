// Tests of core/texture/seam_constraints.h (spec §10): the eliminated unknowns satisfy every
// seam row by construction, so any values of the free unknowns with whole-tile translations
// give a layout whose every seam transition is a tiling symmetry (recomputed independently by
// core/texture/seam_residual.h), on an LSCM atlas with cones; a layout that is already seamless
// (a cut cylinder, a cut torus) is reproduced exactly from its reference values, with one
// texture vertex per corner group, no cone, and translations that are whole tiles.
#include "core/texture/seam_constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/uv_charts.h"
#include "core/texture/seam_residual.h"
#include "core/texture/seamless_atlas.h"
#include "core/texture/texture_atlas.h"
#include "support/cut_cylinder.h"

namespace shellmaps {
namespace {

TEST(SeamConstraints, AnyValuesWithWholeTileTranslationsAreSeamless) {
  TriMesh m = make_bumpy_sphere(2);
  ASSERT_TRUE(apply_texture_atlas(m).ok());
  SeamlessOptions rigid;
  rigid.solve = false;
  const double tile = 0.1;
  const SeamlessAtlas r = seamless_atlas(m, tile, rigid);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_GT(r.after.max, 0.05);  // the rigid layout is not seamless
  const SeamConstraints s = seam_constraints(m, r.uv / tile);
  EXPECT_EQ(s.seam_edges, r.after.seam_edges);
  EXPECT_GT(s.cones, 0);  // a sphere has no seamless layout without cones (the turns add to 8 quarters)
  EXPECT_EQ(s.non_unit_pivots, 0);
  int translations = 0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-3, 3);
  std::uniform_int_distribution<int> whole(-4, 4);
  Eigen::VectorXd x(s.unknowns);
  for (int i = 0; i < s.unknowns; ++i) {
    translations += s.translation[static_cast<size_t>(i)];
    x[i] = s.translation[static_cast<size_t>(i)] ? whole(rng) : any(rng);
  }
  EXPECT_GT(translations, 0);
  const MatrixX6d uv = corner_uvs(s, x);
  const SeamResidual after = seam_residual(m.F, uv, 1.0);
  EXPECT_EQ(after.seam_edges, s.seam_edges);
  EXPECT_LT(after.max, 1e-9);
  // Half-tile translations break it somewhere: the residual sees what the constraints hold.
  for (int i = 0; i < s.unknowns; ++i)
    if (s.translation[static_cast<size_t>(i)]) x[i] += 0.5;
  EXPECT_GT(seam_residual(m.F, corner_uvs(s, x), 1.0).max, 0.1);
  // The charts stay the charts: corners of one texture vertex share their (u, v).
  TriMesh out = m;
  out.UV = uv;
  EXPECT_EQ(compute_uv_charts(out).count, r.charts);
}

TEST(SeamConstraints, ASeamlessLayoutIsReproducedFromItsReferenceValues) {
  for (const TriMesh& m : {test::cut_cylinder(12, 3), test::cut_torus(16, 8)}) {
    const SeamConstraints s = seam_constraints(m, m.UV);
    EXPECT_EQ(s.cones, 0);
    EXPECT_EQ(s.non_unit_pivots, 0);
    const MatrixX6d uv = corner_uvs(s, Eigen::Map<const Eigen::VectorXd>(s.reference.data(), s.unknowns));
    EXPECT_LT((uv - m.UV).cwiseAbs().maxCoeff(), 1e-12);
    for (int i = 0; i < s.unknowns; ++i)
      if (s.translation[static_cast<size_t>(i)])
        EXPECT_NEAR(s.reference[static_cast<size_t>(i)], std::round(s.reference[static_cast<size_t>(i)]), 1e-12);
  }
  const TriMesh cyl = test::cut_cylinder(12, 3);
  const SeamConstraints s = seam_constraints(cyl, cyl.UV);
  EXPECT_EQ(s.texture_vertices, cyl.num_vertices() + 4);  // the 4 vertices of the seam have two copies
  EXPECT_EQ(s.seam_edges, 3);                             // its 3 edges along the cut
  EXPECT_EQ(s.seam_curves, 1);
}

}  // namespace
}  // namespace shellmaps
