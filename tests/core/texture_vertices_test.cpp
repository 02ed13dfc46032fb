// Texture vertices of a layered texture space (core/texture/texture_vertices.h) on the UV shell
// of a planar patch: one chart, the patch's border held, one movable vertex per interior base
// vertex and layer, at its base vertex's (u, v); a second chart (a seam) holds its seam too; an
// intrinsic texture space is not layered.
#include "core/texture/texture_vertices.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/generation/shell_generation.h"
#include "core/mesh/procedural_meshes.h"

using namespace shellmaps;

namespace {

Shell shell_of(const TriMesh& mesh, int layers, TextureSpaceKind texture) {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.height_is_fraction = false;
  o.layers = layers;
  o.texture = texture;
  ShellResult r = generate_shell(mesh, o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

Shell patch_shell(int nx, int layers, TextureSpaceKind texture, bool seam) {
  TriMesh mesh = make_planar_patch(nx, nx);
  if (seam)  // faces right of x = 1/2 get UVs shifted by (2, 0): a second chart, cut at the seam
    for (int f = 0; f < mesh.num_faces(); ++f) {
      double cx = 0;
      for (int c = 0; c < 3; ++c) cx += mesh.V(mesh.F(f, c), 0) / 3;
      if (cx > 0.5)
        for (int c = 0; c < 3; ++c) mesh.UV(f, 2 * c) += 2.0;
    }
  return shell_of(mesh, layers, texture);
}

}  // namespace

TEST(TextureVertices, OnePerInteriorVertexAndLayerAtItsUV) {
  const int nx = 6, N = (nx + 1) * (nx + 1), interior = (nx - 1) * (nx - 1);
  for (int k : {1, 2}) {
    const Shell s = patch_shell(nx, k, TextureSpaceKind::UV, false);
    ASSERT_TRUE(check_layered_texture(s).ok());
    for (bool all : {false, true}) {
      const TextureVertices tv = find_texture_vertices(s, s.texture_corners, all, 0.5);
      ASSERT_TRUE(tv.status.ok()) << tv.status.message;
      const int layers = all ? k : 1;
      EXPECT_EQ(tv.charts, 1);
      EXPECT_EQ(static_cast<int>(tv.corners.size()), layers * interior);
      EXPECT_EQ(tv.fixed_boundary, layers * (N - interior));
      for (size_t g = 0; g < tv.corners.size(); ++g) {
        const int p = s.T(tv.corners[g][0].tet, tv.corners[g][0].q), i = p % N;
        EXPECT_EQ(p / N, tv.layer[g]);
        EXPECT_NEAR(tv.uv[g][0], s.X(i, 0), 1e-12);  // the patch's UVs are its (x, y)
        EXPECT_NEAR(tv.uv[g][1], s.X(i, 1), 1e-12);
        EXPECT_GT(tv.radius[g], 0.0);
        EXPECT_LT(tv.radius[g], 0.5 * 1.5 / nx);  // half the mean edge, the longest being the diagonal
        for (const TetCorner& c : tv.corners[g]) EXPECT_EQ(s.T(c.tet, c.q), p);
      }
    }
  }
}

TEST(TextureVertices, ASeamMakesTwoChartsAndIsHeld) {
  const int nx = 6, N = (nx + 1) * (nx + 1);
  const Shell s = patch_shell(nx, 1, TextureSpaceKind::UV, true);
  const TextureVertices tv = find_texture_vertices(s, s.texture_corners, false, 0.5);
  ASSERT_TRUE(tv.status.ok());
  EXPECT_EQ(tv.charts, 2);
  // Interior vertices off the seam x = 1/2: (nx - 1) rows of (nx - 2) columns.
  EXPECT_EQ(static_cast<int>(tv.corners.size()), (nx - 1) * (nx - 2));
  for (const auto& corners : tv.corners) {
    const int i = s.T(corners[0].tet, corners[0].q) % N;
    EXPECT_GT(std::abs(s.X(i, 0) - 0.5), 1e-9);
  }
}

TEST(TextureVertices, AnIntrinsicTextureSpaceIsNotLayered) {
  // Curved: the intrinsic texture space follows each prism, its top corners leave the plane.
  EXPECT_TRUE(check_layered_texture(patch_shell(4, 1, TextureSpaceKind::UV, false)).ok());
  const Status st = check_layered_texture(shell_of(make_icosphere(1), 1, TextureSpaceKind::Intrinsic));
  EXPECT_EQ(st.code, StatusCode::InvalidArgument);
  EXPECT_NE(st.message.find("layered"), std::string::npos) << st.message;
}
