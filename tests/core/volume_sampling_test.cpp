// Tests of core/mapping/volume_sampling.h (spec §10): on the shell of a planar unit patch (normal
// offset, UVs = x, y, so the inverse map is (x, y, z) -> (x, y, z H / h) with H = h) a texture
// linear in the tile coordinates is reproduced at every inside voxel, the voxels outside the
// slab [0,1]^2 x [0, h] are blank, and the count of inside voxels is the closed form.
#include "core/mapping/volume_sampling.h"

#include <gtest/gtest.h>

#include "core/mapping/geometric_texture.h"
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

}  // namespace
}  // namespace shellmaps
