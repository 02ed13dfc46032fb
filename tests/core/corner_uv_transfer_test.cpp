// Tests of core/mapping/corner_uv_transfer.h: a tile whose UVs are a different affine function of the
// position on every face (so every edge is a UV seam) keeps, after layout and long-edge
// subdivision, at every output corner the UV that its own face's function gives at the corner's
// position (recomputed from the output points, not from the origins); point sources re-point
// corners at copies; a corner off its face is refused.
#include "core/mapping/corner_uv_transfer.h"

#include <gtest/gtest.h>

#include "core/mapping/geometric_texture.h"
#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

struct AffineUV {
  Eigen::Matrix2d A;
  Eigen::Vector2d b;
  Eigen::Vector2d at(double x, double y) const { return A * Eigen::Vector2d(x, y) + b; }
};

std::vector<AffineUV> face_maps(int faces) {
  std::vector<AffineUV> maps(static_cast<size_t>(faces));
  for (int f = 0; f < faces; ++f) {
    maps[f].A << 0.5 + 0.1 * f, 0.2 - 0.03 * f, -0.1 * f, 1.0 + 0.05 * f;
    maps[f].b << 0.01 * f, -0.02 * f;
  }
  return maps;
}

TEST(CornerUVTransfer, SubdividedTileCornersKeepTheirFacesAffineUVs) {
  const TriMesh patch = make_planar_patch(2, 2);  // over [0,1]^2, z = 0
  const std::vector<AffineUV> maps = face_maps(patch.num_faces());
  MatrixX6d tile_uv(patch.num_faces(), 6);
  for (int f = 0; f < patch.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      tile_uv.block<1, 2>(f, 2 * c) = maps[f].at(patch.V(patch.F(f, c), 0), patch.V(patch.F(f, c), 1)).transpose();
  TilingOptions o;  // the unit domain, one copy: texture (u, v) = tile (x, y)
  o.edge_tolerance = 0.1;
  const GeometricTexture g = tile_geometric_texture(patch.V, patch.F, o);
  ASSERT_TRUE(g.status.ok()) << g.status.message;
  ASSERT_GT(g.F.rows(), 4 * patch.num_faces());  // really subdivided
  MatrixX6d uv;
  ASSERT_TRUE(transfer_corner_uvs(patch.F, tile_uv, g.F, g.face_origin, g.origin, {}, uv).ok());
  ASSERT_EQ(uv.rows(), g.F.rows());
  for (Eigen::Index f = 0; f < g.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector2d want = maps[g.face_origin[f]].at(g.V(g.F(f, c), 0), g.V(g.F(f, c), 1));
      EXPECT_NEAR(uv(f, 2 * c), want[0], 1e-12) << "triangle " << f;
      EXPECT_NEAR(uv(f, 2 * c + 1), want[1], 1e-12) << "triangle " << f;
    }

  // Corners re-pointed at added copies of points (as seam mapping makes them) keep their UVs.
  const Eigen::Index n = g.V.rows();
  Eigen::VectorXi source(n + 1);
  for (Eigen::Index i = 0; i < n; ++i) source[i] = static_cast<int>(i);
  source[n] = g.F(0, 1);
  MatrixX3i F2 = g.F;
  F2(0, 1) = static_cast<int>(n);
  MatrixX6d uv2;
  ASSERT_TRUE(transfer_corner_uvs(patch.F, tile_uv, F2, g.face_origin, g.origin, source, uv2).ok());
  EXPECT_EQ((uv2 - uv).cwiseAbs().maxCoeff(), 0.0);
}

TEST(CornerUVTransfer, RefusesACornerOffItsFace) {
  const TriMesh patch = make_planar_patch(2, 2);
  MatrixX6d tile_uv = MatrixX6d::Zero(patch.num_faces(), 6);
  TilingOptions o;
  const GeometricTexture g = tile_geometric_texture(patch.V, patch.F, o);
  ASSERT_TRUE(g.status.ok());
  Eigen::VectorXi wrong = g.face_origin;
  int other = -1;  // a tile face not holding vertex F(0, 0)
  for (int f = 0; f < patch.num_faces() && other < 0; ++f)
    if ((patch.F.row(f).array() != g.F(0, 0)).all()) other = f;
  ASSERT_GE(other, 0);
  wrong[0] = other;
  MatrixX6d uv;
  const Status s = transfer_corner_uvs(patch.F, tile_uv, g.F, wrong, g.origin, {}, uv);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("output triangle 0"), std::string::npos) << s.message;
  EXPECT_EQ(uv.rows(), 0);
}

}  // namespace
}  // namespace shellmaps
