// Tests of core/mapping/covered_share.h on a closed form: a planar 4 x 4 patch with UVs (x, y), and flat
// tiles placed once over its unit UV square. A tile over u in [0, 0.49] covers the two left
// columns of squares (every base triangle there holds tile points, none to the right): share
// 1/2; a tile over [0, 0.49]^2 one quarter; the whole square 1; nothing mapped 0. Shares weigh
// faces by area: on a patch with unequal columns the left half of u covers its area share.
#include "core/mapping/covered_share.h"

#include <gtest/gtest.h>

#include "core/mapping/geometric_texture.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mapping/shell_map.h"
#include "support/planar_uv_shell.h"

namespace shellmaps {
namespace {

Shell patch_shell(const TriMesh& patch) {
  const ShellResult r = test::uv_shell(patch, 0.05);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

double share_of_plate(const Shell& s, double su, double sv) {
  const TriMesh plate = make_planar_patch(20, 20, su, sv);  // tile units: [0, su] x [0, sv], z = 0
  MatrixX3d V = plate.V;
  V.col(2).setConstant(0.5);
  TilingOptions o;
  o.domain = texture_domain(s.texture_corners);
  const GeometricTexture g = tile_geometric_texture(V, plate.F, o);
  EXPECT_TRUE(g.status.ok()) << g.status.message;
  ShellMap map;
  EXPECT_TRUE(map.build(s, true, false).ok());
  return covered_share(s, map.to_shell(g.V).tet);
}

TEST(CoveredShare, FlatTilesOnAPlanarPatchCoverTheirShareOfTheUnitSquare) {
  const Shell s = patch_shell(make_planar_patch(4, 4));
  EXPECT_NEAR(share_of_plate(s, 0.49, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(share_of_plate(s, 0.49, 0.49), 0.25, 1e-12);
  EXPECT_NEAR(share_of_plate(s, 1.0, 1.0), 1.0, 1e-12);
  EXPECT_EQ(covered_share(s, Eigen::VectorXi::Constant(10, -1)), 0.0);
  EXPECT_EQ(covered_share(Shell(), Eigen::VectorXi::Zero(3)), 0.0);
}

TEST(CoveredShare, WeighsFacesByArea) {
  // Squeeze x: the columns of squares get widths 0.1, 0.1, 0.4, 0.4 (UVs stay x/1, so the
  // left half of u still holds the two left columns): they are 0.2 of the area.
  TriMesh patch = make_planar_patch(4, 4);
  for (int v = 0; v < patch.num_vertices(); ++v) {
    const double x = patch.V(v, 0);
    patch.V(v, 0) = x <= 0.5 ? 0.4 * x : 0.2 + 1.6 * (x - 0.5);
  }
  const Shell s = patch_shell(patch);
  EXPECT_NEAR(share_of_plate(s, 0.49, 1.0), 0.2, 1e-12);
}

}  // namespace
}  // namespace shellmaps
