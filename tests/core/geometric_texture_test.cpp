// Tests of core/mapping/geometric_texture.h: a flat tile on a planar patch maps onto the closed-form
// offset plane, tiling makes the stated number of copies (points beyond the domain counted
// as outside), placing once stretches the tile over the domain, subdivision bounds edges,
// origins name the tile vertices, bad input is refused.
#include "core/mapping/geometric_texture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/mapping/shell_map.h"

namespace shellmaps {
namespace {

// A flat tile: a 3 x 3 grid of squares over [0,1]^2 at height z (tile units).
void flat_tile(double z, MatrixX3d& V, MatrixX3i& F) {
  const TriMesh p = make_planar_patch(3, 3);
  V = p.V;
  V.col(2).setConstant(z);
  F = p.F;
}

Shell plane_shell(double side, double height_fraction) {
  ShellOptions o;
  o.method = OffsetMethod::Poisson;
  o.height = height_fraction;
  o.texture = TextureSpaceKind::UV;
  const ShellResult r = generate_shell(make_planar_patch(6, 6, side, side), o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

TEST(GeometricTexture, FlatTileOnAPlanarPatchMapsOntoTheOffsetPlane) {
  // Patch [0, 2]^2, UVs (x/2, y/2): sigma = 1/2, H = h/2; a tile at w = 0.3 H lands on z = 0.3 h,
  // and (u, v) lands on (2u, 2v).
  const Shell s = plane_shell(2.0, 0.1);
  const double h = s.height;
  MatrixX3d V;
  MatrixX3i F;
  flat_tile(0.3, V, F);
  TilingOptions o;
  o.domain = texture_domain(s.texture_corners);
  EXPECT_NEAR(o.domain.hi[2] - o.domain.lo[2], 0.5 * h, 1e-12);
  o.tile_size = 0.25;
  o.edge_tolerance = median_texture_edge(s.texture_corners);
  const GeometricTexture g = tile_geometric_texture(V, F, o);
  ASSERT_TRUE(g.status.ok()) << g.status.message;
  EXPECT_EQ(g.copies(), 16);
  ShellMap map;
  ASSERT_TRUE(map.build(s, true, false).ok());
  const MappedPoints m = map.to_shell(g.V);
  EXPECT_EQ(m.outside, 0);
  for (int i = 0; i < g.V.rows(); ++i) {
    EXPECT_NEAR(m.points(i, 2), 0.3 * h, 1e-9) << "vertex " << i;
    EXPECT_NEAR(m.points(i, 0), 2.0 * g.V(i, 0), 1e-9);
    EXPECT_NEAR(m.points(i, 1), 2.0 * g.V(i, 1), 1e-9);
  }
}

TEST(GeometricTexture, LocalTetSizeIsTheMedianShortestEdge) {
  // Unit patch of 6 x 6 squares: every tet has a vertical edge of length H and a grid edge of
  // length 1/6 (no shorter edge), so its shortest edge is min(1/6, H).
  for (double fraction : {0.05, 0.1, 0.2}) {
    const Shell s = plane_shell(1.0, fraction);
    const TextureDomain d = texture_domain(s.texture_corners);
    const double H = d.hi[2] - d.lo[2];
    EXPECT_NEAR(median_texture_edge(s.texture_corners), std::min(1.0 / 6.0, H), 1e-12) << fraction;
  }
  EXPECT_EQ(median_texture_edge(MatrixX12d(0, 12)), 0.0);
}

TEST(GeometricTexture, TilingMakesTheStatedCopiesAndCountsWhatFallsOutside) {
  const Shell s = plane_shell(1.0, 0.1);
  MatrixX3d V;
  MatrixX3i F;
  flat_tile(0.5, V, F);
  TilingOptions o;
  o.domain = texture_domain(s.texture_corners);
  for (double S : {0.5, 0.3, 0.2}) {
    o.tile_size = S;
    const GeometricTexture g = tile_geometric_texture(V, F, o);
    ASSERT_TRUE(g.status.ok());
    const int per_axis = static_cast<int>(std::ceil(1.0 / S - 1e-12));
    EXPECT_EQ(g.copies_u, per_axis) << S;
    EXPECT_EQ(g.copies_v, per_axis) << S;
    ASSERT_EQ(g.V.rows(), g.copies() * V.rows());
    ASSERT_EQ(g.F.rows(), g.copies() * F.rows());
    for (int f = 0; f < g.F.rows(); ++f) ASSERT_EQ(g.face_origin[f], f % F.rows());
    // Copy c of tile vertex i sits at S (i_c + x, j_c + y).
    for (int r = 0; r < g.V.rows(); ++r) {
      const int c = g.copy[r], i = g.origin.nearest[r];
      EXPECT_NEAR(g.V(r, 0), S * (c % g.copies_u + V(i, 0)), 1e-12);
      EXPECT_NEAR(g.V(r, 1), S * (c / g.copies_u + V(i, 1)), 1e-12);
    }
    // Points beyond the unit UV square are outside the shell, and counted as such.
    ShellMap map;
    ASSERT_TRUE(map.build(s, true, false).ok());
    const MappedPoints m = map.to_shell(g.V);
    long long beyond = 0;
    for (int r = 0; r < g.V.rows(); ++r) beyond += g.V(r, 0) > 1 + 1e-9 || g.V(r, 1) > 1 + 1e-9;
    EXPECT_EQ(m.outside, beyond) << S;
    if (std::abs(per_axis * S - 1.0) > 1e-9) {
      EXPECT_GT(beyond, 0);
    }
  }
}

TEST(GeometricTexture, PlacingOnceStretchesTheTileOverTheDomain) {
  MatrixX3d V;
  MatrixX3i F;
  flat_tile(0.25, V, F);
  TilingOptions o;
  o.domain.lo = Eigen::Vector3d(-1.0, 2.0, 0.0);
  o.domain.hi = Eigen::Vector3d(3.0, 2.5, 0.2);
  const GeometricTexture g = tile_geometric_texture(V, F, o);
  ASSERT_TRUE(g.status.ok());
  EXPECT_EQ(g.copies(), 1);
  ASSERT_EQ(g.V.rows(), V.rows());
  for (int i = 0; i < V.rows(); ++i) {
    EXPECT_DOUBLE_EQ(g.V(i, 0), -1.0 + 4.0 * V(i, 0));
    EXPECT_DOUBLE_EQ(g.V(i, 1), 2.0 + 0.5 * V(i, 1));
    EXPECT_DOUBLE_EQ(g.V(i, 2), 0.05);
  }
}

TEST(GeometricTexture, SubdivisionBoundsEdgesAndKeepsOrigins) {
  MatrixX3d V;
  MatrixX3i F;
  flat_tile(0.5, V, F);
  TilingOptions o;
  o.tile_size = 0.5;
  o.edge_tolerance = 0.04;
  const GeometricTexture g = tile_geometric_texture(V, F, o);
  ASSERT_TRUE(g.status.ok());
  EXPECT_GT(g.V.rows(), 4 * V.rows());
  for (int f = 0; f < g.F.rows(); ++f)
    for (int e = 0; e < 3; ++e) ASSERT_LE((g.V.row(g.F(f, e)) - g.V.row(g.F(f, (e + 1) % 3))).norm(), 0.04);
  // Origins are tile vertices of one copy and reproduce the point.
  for (int r = 0; r < g.V.rows(); ++r) {
    const int c = g.copy[r];
    Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int i = g.origin.ids(r, k);
      if (i < 0) continue;
      ASSERT_LT(i, V.rows());
      p += g.origin.weights(r, k) *
           Eigen::RowVector3d(0.5 * (c % g.copies_u + V(i, 0)), 0.5 * (c / g.copies_u + V(i, 1)), V(i, 2));
    }
    EXPECT_LT((p - g.V.row(r)).norm(), 1e-12);
  }
}

TEST(GeometricTexture, BadInputIsRefused) {
  MatrixX3d V;
  MatrixX3i F;
  flat_tile(0.5, V, F);
  TilingOptions o;
  o.tile_size = -1;
  EXPECT_FALSE(tile_geometric_texture(V, F, o).status.ok());
  o.tile_size = 1e-5;
  EXPECT_NE(tile_geometric_texture(V, F, o).status.message.find("copies"), std::string::npos);
  o.tile_size = 0;
  o.edge_tolerance = -0.1;
  EXPECT_FALSE(tile_geometric_texture(V, F, o).status.ok());
  o.edge_tolerance = 0;
  F(2, 0) = -3;
  EXPECT_EQ(tile_geometric_texture(V, F, o).status.face, 2);
  o.domain.hi[0] = o.domain.lo[0];
  F(2, 0) = 0;
  EXPECT_FALSE(tile_geometric_texture(V, F, o).status.ok());
}

}  // namespace
}  // namespace shellmaps
