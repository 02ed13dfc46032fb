// Tests of core/mapping/volume_texture.h: an image of a linear function is reproduced exactly by the
// trilinear reading; the procedural textures stay in [0, 1] and noise repeats across the tile
// in u and v; the tile frame wraps u, v by the tile size and scales w by H.
#include "core/mapping/volume_texture.h"

#include <gtest/gtest.h>

#include <random>

namespace shellmaps {
namespace {

VolumeTexture linear_image(int nx, int ny, int nz) {
  VolumeTexture t;
  t.kind = VolumeTextureKind::Image;
  t.nx = nx, t.ny = ny, t.nz = nz;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        t.samples.push_back(static_cast<float>(double(i) / (nx - 1) + 2.0 * j / (ny - 1) + 3.0 * k / (nz - 1)));
  return t;
}

TEST(VolumeTexture, ImageOfALinearFunctionIsReproduced) {
  const VolumeTexture t = linear_image(3, 4, 5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < 200; ++s) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    EXPECT_NEAR(t.value(p), p.x() + 2 * p.y() + 3 * p.z(), 1e-6);
  }
  EXPECT_NEAR(t.value({2.0, -1.0, 0.5}), 1.0 + 0.0 + 1.5, 1e-6);  // clamped to the tile
}

TEST(VolumeTexture, ProceduralTexturesStayInRangeNoiseRepeatsInUV) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (VolumeTextureKind k : {VolumeTextureKind::Checker, VolumeTextureKind::Noise, VolumeTextureKind::Rings}) {
    VolumeTexture t;
    t.kind = k;
    VolumeTextureKind back;
    ASSERT_TRUE(parse_procedural_texture(to_string(k), back));
    EXPECT_EQ(back, k);
    double lo = 1, hi = 0;
    for (int s = 0; s < 500; ++s) {
      const double v = t.value({u(rng), u(rng), u(rng)});
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    EXPECT_GE(lo, 0.0);
    EXPECT_LE(hi, 1.0);
    EXPECT_GT(hi - lo, 0.3) << to_string(k);  // not constant
  }
  VolumeTexture noise;
  noise.kind = VolumeTextureKind::Noise;
  for (int s = 0; s < 50; ++s) {
    const double v = u(rng), w = u(rng);
    EXPECT_NEAR(noise.value({0.0, v, w}), noise.value({1.0, v, w}), 1e-12);
    EXPECT_NEAR(noise.value({v, 0.0, w}), noise.value({v, 1.0, w}), 1e-12);
  }
  VolumeTextureKind x;
  EXPECT_FALSE(parse_procedural_texture("marble", x));
}

TEST(VolumeTexture, TileFrameWrapsByTheTileSizeAndScalesW) {
  TileFrame f;
  f.domain.lo = Eigen::Vector3d(-1.0, 2.0, 0.0);
  f.domain.hi = Eigen::Vector3d(3.0, 4.0, 0.5);
  f.tile_size = 0.3;
  const Eigen::Vector3d t = f.tile_coordinates({1.0, -0.4, 0.2});
  EXPECT_NEAR(t.x(), 1.0 / 0.3 - 3, 1e-12);
  EXPECT_NEAR(t.y(), -0.4 / 0.3 + 2, 1e-12);
  EXPECT_NEAR(t.z(), 0.4, 1e-12);
  f.tile_size = 0;  // once over the domain
  const Eigen::Vector3d o = f.tile_coordinates({0.0, 3.5, 0.5});
  EXPECT_NEAR(o.x(), 0.25, 1e-12);
  EXPECT_NEAR(o.y(), 0.75, 1e-12);
  EXPECT_NEAR(o.z(), 1.0, 1e-12);
}

}  // namespace
}  // namespace shellmaps
