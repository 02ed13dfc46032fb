// Tests of core/mapping/volume_sampling.h (spec §10): on the shell of a planar unit patch (normal
// offset, UVs = x, y, so the inverse map is (x, y, z) -> (x, y, z H / h) with H = h) a texture
// linear in the tile coordinates is reproduced at every inside voxel, the voxels outside the
// slab [0,1]^2 x [0, h] are blank, and the count of inside voxels is the closed form; on a
// curved shell the samples agree with the point locator's inverse map on any thread count.
#include "core/mapping/volume_sampling.h"

#include <gtest/gtest.h>

#include "core/mapping/geometric_texture.h"
#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/geometry/point_location.h"
#include "support/planar_uv_shell.h"

namespace shellmaps {
namespace {

TEST(VolumeSampling, LinearTextureIsReproducedInsideAndBlankOutside) {
  const ShellResult r = test::planar_uv_shell(4);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double h = r.height;
  VolumeTexture tex;
  tex.kind = VolumeTextureKind::Image;
  tex.nx = 2, tex.ny = 3, tex.nz = 2;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 2; ++i) tex.samples.push_back(static_cast<float>(i + 2.0 * j / 2 + 3.0 * k));
  TileFrame frame;
  frame.domain = texture_domain(r.shell.texture_corners);
  RegularGrid g;
  g.origin = Eigen::Vector3d(-0.05, -0.05, -0.1 * h);
  g.spacing = Eigen::Vector3d(0.1, 0.1, 0.2 * h);
  g.dims[0] = 12, g.dims[1] = 12, g.dims[2] = 8;
  const VolumeSamples s = sample_volume_texture(r.shell, g, tex, frame);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  ASSERT_EQ(s.values.size(), 12u * 12 * 8);
  long long expected_inside = 0;
  double worst = 0;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) {
        const size_t id = (static_cast<size_t>(k) * 12 + j) * 12 + i;
        const double x = -0.05 + 0.1 * i, y = -0.05 + 0.1 * j, z = (-0.1 + 0.2 * k) * h;
        const bool in = x > 0 && x < 1 && y > 0 && y < 1 && z > 0 && z < h;
        expected_inside += in;
        ASSERT_EQ(s.inside[id] != 0, in) << i << ' ' << j << ' ' << k;
        if (in) worst = std::max(worst, std::abs(s.values[id] - (x + 2 * y + 3 * z / h)));
        else EXPECT_EQ(s.values[id], 0.0f);
      }
  EXPECT_EQ(expected_inside, 10 * 10 * 5);
  EXPECT_EQ(s.inside_count, expected_inside);
  EXPECT_LT(worst, 1e-5);
  // A flat grid spacing fails.
  g.spacing[1] = 0;
  EXPECT_FALSE(sample_volume_texture(r.shell, g, tex, frame).status.ok());
}

TEST(VolumeSampling, AgreesWithThePointLocatorOnACurvedShellOnAnyThreadCount) {
  // A torus shell (atlas texture space): each voxel is inside exactly when the point locator
  // (an independent search over the same tets) finds a tet for it, and its value is the texture
  // at the (u, v, w) the inverse map gives there; 1 and 3 threads give identical samples.
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.texture = TextureSpaceKind::Atlas;
  const ShellResult r = generate_shell(make_torus(1.0, 0.35, 24, 12), o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  VolumeTexture tex;
  tex.kind = VolumeTextureKind::Rings;
  TileFrame frame;
  frame.domain = texture_domain(r.shell.texture_corners);
  frame.tile_size = 0.1;
  const Eigen::RowVector3d lo = r.shell.X.colwise().minCoeff(), hi = r.shell.X.colwise().maxCoeff();
  RegularGrid g;
  g.dims[0] = 29, g.dims[1] = 31, g.dims[2] = 11;
  for (int a = 0; a < 3; ++a) {
    g.origin[a] = lo[a] - 0.013;
    g.spacing[a] = (hi[a] - lo[a] + 0.026) / (g.dims[a] - 1);
  }
  const VolumeSamples one = sample_volume_texture(r.shell, g, tex, frame, {}, 1e-9, 1);
  const VolumeSamples three = sample_volume_texture(r.shell, g, tex, frame, {}, 1e-9, 3);
  ASSERT_TRUE(one.status.ok() && three.status.ok());
  EXPECT_EQ(one.values, three.values);
  EXPECT_EQ(one.inside, three.inside);
  TetLocator locator;
  ASSERT_TRUE(locator.build(r.shell.X, r.shell.T).ok());
  MatrixX3d P(g.size(), 3);
  for (long long id = 0; id < g.size(); ++id) {
    const long long i = id % g.dims[0], j = (id / g.dims[0]) % g.dims[1], k = id / (g.dims[0] * g.dims[1]);
    P.row(id) << g.origin[0] + i * g.spacing[0], g.origin[1] + j * g.spacing[1], g.origin[2] + k * g.spacing[2];
  }
  const PointLocations m = locator.locate(P, {}, 1);
  long long inside = 0, mismatched = 0, compared = 0;
  double worst = 0;
  for (long long id = 0; id < g.size(); ++id) {
    const int t = m.tet[id];
    inside += t >= 0;
    mismatched += (t >= 0) != (one.inside[id] != 0);
    // Where the tet is unambiguous (not on a face shared with another, maybe of another chart),
    // the value is the texture at the (u, v, w) of the locator's barycentric coordinates.
    if (t < 0 || m.lambda.row(id).minCoeff() < 1e-6) continue;
    Eigen::Vector3d uvw = Eigen::Vector3d::Zero();
    for (int c = 0; c < 4; ++c) uvw += m.lambda(id, c) * r.shell.texture_corners.block<1, 3>(t, 3 * c).transpose();
    worst = std::max(worst, std::abs(one.values[id] - tex.value(frame.tile_coordinates(uvw))));
    ++compared;
  }
  EXPECT_GT(compared, inside / 2);
  EXPECT_GT(inside, g.size() / 20);
  EXPECT_EQ(mismatched, 0);
  EXPECT_EQ(one.inside_count, inside);
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace shellmaps
