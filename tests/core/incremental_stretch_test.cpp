// The incrementally kept L2n (core/texture/incremental_stretch.h), against an independent
// recomputation by core/stretch/tet_stretch.h: at the start, after a series of accepted moves,
// and after recompute; the flip-free bound is where the first incident texture tet flattens.
#include "core/texture/incremental_stretch.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/generation/shell_generation.h"
#include "core/mesh/procedural_meshes.h"
#include "core/stretch/tet_stretch.h"

using namespace shellmaps;

namespace {

Shell patch_shell() {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.height_is_fraction = false;
  o.texture = TextureSpaceKind::UV;
  ShellResult r = generate_shell(make_planar_patch(6, 6), o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

double l2n_of(const Shell& s, const MatrixX12d& TC) {
  Shell t = s;
  t.texture_corners = TC;
  return global_stretch(t).l2;
}

}  // namespace

TEST(IncrementalStretch, AcceptedMovesKeepTheSumsOfAFreshComputation) {
  const Shell s = patch_shell();
  MatrixX12d TC = s.texture_corners;
  const Eigen::VectorXi orient = Eigen::VectorXi::Ones(s.num_tets());
  const TextureVertices tv = find_texture_vertices(s, TC, false, 0.5);
  ASSERT_TRUE(tv.status.ok());
  IncrementalStretch sums(s, TC, orient);
  EXPECT_NEAR(sums.l2n(), 1.0, 1e-12);  // the undistorted planar shell
  EXPECT_NEAR(sums.l2n(), l2n_of(s, TC), 1e-12);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.02, 0.02);
  int accepted = 0;
  for (size_t g = 0; g < tv.corners.size(); ++g) {
    const double u = tv.uv[g][0] + U(rng), v = tv.uv[g][1] + U(rng);
    const double f = sums.evaluate(tv.corners[g], u, v);
    if (!std::isfinite(f)) continue;
    sums.accept(tv.corners[g], u, v);
    ++accepted;
    for (const TetCorner& c : tv.corners[g]) EXPECT_EQ(TC(c.tet, 3 * c.q), u);
    EXPECT_NEAR(sums.l2n(), f, 1e-15);
  }
  EXPECT_GT(accepted, 10);
  const double incremental = sums.l2n();
  EXPECT_GT(incremental, 1.0);  // moved off the isometry
  EXPECT_NEAR(incremental, l2n_of(s, TC), 1e-12);
  sums.recompute();
  EXPECT_NEAR(sums.l2n(), incremental, 1e-12);
}

TEST(IncrementalStretch, TheFlipFreeBoundIsWhereATextureTetFlattens) {
  const Shell s = patch_shell();
  MatrixX12d TC = s.texture_corners;
  const Eigen::VectorXi orient = Eigen::VectorXi::Ones(s.num_tets());
  const TextureVertices tv = find_texture_vertices(s, TC, false, 0.5);
  IncrementalStretch sums(s, TC, orient);
  const auto& corners = tv.corners[tv.corners.size() / 2];
  const double u0 = tv.uv[tv.corners.size() / 2][0], v0 = tv.uv[tv.corners.size() / 2][1];
  const double t = sums.flip_free_bound(corners, u0, v0, 1.0, 0.0, 10.0);
  ASSERT_LT(t, 10.0);
  ASSERT_GT(t, 0.0);
  EXPECT_TRUE(std::isfinite(sums.evaluate(corners, u0 + 0.999 * t, v0)));
  EXPECT_FALSE(std::isfinite(sums.evaluate(corners, u0 + 1.001 * t, v0)));  // a tet turned over
}
