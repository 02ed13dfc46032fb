// Tests of core/texture/seamless_untangle.h (spec §10): on a generated bumpy sphere at a large
// tile, where every cross field's integer re-solve flips UV triangles, and on a blob with the
// rigid layout's turns, the untangling leaves no flipped UV triangle (recounted by the exact
// orientation test), every seam transition recomputed from the UVs alone a quarter turn and a
// whole-tile translation to round-off, and the rounded translations exactly as they were; a
// seamless layout without flips stays so.
#include "core/texture/seamless_untangle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/mesh/procedural_meshes.h"
#include "core/texture/seam_constraints.h"
#include "core/texture/seam_residual.h"
#include "core/texture/seamless_atlas.h"
#include "core/texture/seamless_solve.h"
#include "core/texture/texture_atlas.h"
#include "support/cut_cylinder.h"

namespace shellmaps {
namespace {

using C = std::complex<double>;

// The largest distance of a seam transition from a tiling symmetry, recomputed per seam edge:
// the similarity taking one copy of the edge to the other, its turn against the nearest quarter
// turn and its translation (in tiles) against the nearest integers.
double symmetry_defect(const TriMesh& m, const MatrixX6d& uv, double tile) {
  double worst = 0;
  for (const SeamEdgeUV& e : seam_edges_of(m.F, uv)) {
    const C a0(e.a0.x(), e.a0.y()), a1(e.a1.x(), e.a1.y()), b0(e.b0.x(), e.b0.y()), b1(e.b1.x(), e.b1.y());
    const C turn = (b1 - b0) / (a1 - a0);
    double off_quarter = 4;
    for (C q : {C(1, 0), C(0, 1), C(-1, 0), C(0, -1)}) off_quarter = std::min(off_quarter, std::abs(turn - q));
    const C t = (b0 - turn * a0) / tile;
    worst = std::max({worst, off_quarter, std::abs(t.real() - std::round(t.real())), std::abs(t.imag() - std::round(t.imag()))});
  }
  return worst;
}

TEST(SeamlessUntangle, UntanglesTheIntegerSolveOfABumpySphereAtALargeTile) {
  TriMesh m = make_bumpy_sphere(3);
  ASSERT_TRUE(apply_texture_atlas(m).ok());
  const double tile = 0.3;
  const SeamlessAtlas s = seamless_atlas(m, tile);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  ASSERT_TRUE(s.solved) << s.warning;
  EXPECT_TRUE(s.field_turns);
  EXPECT_GT(s.solve.flipped_before_untangling, 0);  // the integer solve flipped,
  EXPECT_GT(s.solve.untangling_steps, 0);
  EXPECT_EQ(flipped_uv_faces(s.uv), 0);             // the untangled one does not
  EXPECT_EQ(s.solve.flipped_faces, 0);
  EXPECT_LT(symmetry_defect(m, s.uv, tile), 1e-9);
  EXPECT_LT(seam_residual(m.F, s.uv, tile).max, 1e-9);
  EXPECT_GE(s.solve.cones, 8);  // at least the Euler minimum, each at its lattice point
  EXPECT_LT(s.l2_stretch_after, 1.5);
}

TEST(SeamlessUntangle, HoldsTheTranslationsAndUnflipsTheLayout) {
  // A blob with the rigid layout's own turns at a large tile: the integer solve flips;
  // untangled, the free UVs move and the translations do not.
  TriMesh m = make_implicit_blob(12);
  ASSERT_TRUE(apply_texture_atlas(m).ok());
  const double tile = 0.25;
  SeamlessOptions rigid;
  rigid.solve = false;
  const MatrixX6d reference = seamless_atlas(m, tile, rigid).uv / tile;
  SeamlessSolveOptions so;
  so.stiffening_rounds = 0;
  so.untangle = false;
  const SeamlessSolve plain = seamless_solve(m, reference, so);
  ASSERT_TRUE(plain.status.ok()) << plain.status.message;
  ASSERT_GT(plain.flipped_faces, 0);
  const SeamConstraints c = seam_constraints(m, reference);
  Eigen::VectorXd values = plain.values;
  const SeamlessUntangle u = seamless_untangle(m, c, values);
  ASSERT_TRUE(u.status.ok()) << u.status.message;
  EXPECT_EQ(u.flipped_faces, 0);
  const MatrixX6d uv = corner_uvs(c, values);
  EXPECT_EQ(flipped_uv_faces(uv), 0);
  EXPECT_LT(symmetry_defect(m, uv, 1.0), 1e-9);
  EXPECT_GT(u.min_det, 0);
  for (int x = 0; x < c.unknowns; ++x)
    if (c.translation[static_cast<size_t>(x)]) {
      EXPECT_EQ(values[x], plain.values[x]) << x;
      EXPECT_EQ(values[x], std::round(values[x])) << x;
    }
  EXPECT_GT((values - plain.values).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(SeamlessUntangle, LeavesAFlipFreeLayoutFlipFree) {
  const TriMesh m = test::cut_torus(16, 8);
  const MatrixX6d reference = 3 * m.UV;  // periods of 3 tiles, already seamless
  const SeamConstraints c = seam_constraints(m, reference);
  Eigen::VectorXd values = Eigen::Map<const Eigen::VectorXd>(c.reference.data(), c.unknowns);
  const SeamlessUntangle u = seamless_untangle(m, c, values);
  ASSERT_TRUE(u.status.ok()) << u.status.message;
  EXPECT_EQ(u.flipped_faces, 0);
  EXPECT_LT(symmetry_defect(m, corner_uvs(c, values), 1.0), 1e-9);
}

}  // namespace
}  // namespace shellmaps
