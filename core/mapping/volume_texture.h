#pragma once
// Volume textures (spec §10): a scalar texture over the unit tile [0,1]^3, either an image
// (trilinear between its samples, sample (i, j, k) at (i/(nx-1), j/(ny-1), k/(nz-1))) or one
// of the built-in procedural textures, and the frame that repeats it over texture space like a
// geometric tile (copies of side S in UV, w scaled from [0, H]).
#include <string>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/mapping/geometric_texture.h"

namespace shellmaps {

enum class VolumeTextureKind { Checker, Noise, Rings, Image };

// "checker" | "noise" | "rings"; false on anything else (images come from files).
bool parse_procedural_texture(const std::string& s, VolumeTextureKind& kind);
const char* to_string(VolumeTextureKind kind);

struct VolumeTexture {
  VolumeTextureKind kind = VolumeTextureKind::Checker;
  // Image: nx x ny x nz samples (each >= 2), x fastest; unused by the procedural kinds.
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> samples;

  // The texture at tile coordinates t in [0,1]^3 (clamped there). Checker: 0/1 cells, 4 x 4 in
  // (u, v) and 2 in w. Rings: 0.5 + 0.5 cos(2 pi (4 r + w)), r the distance to the tile's
  // axis (0.5, 0.5). Noise: trilinear value noise on an 8 x 8 x 4 lattice, periodic in u, v,
  // values in [0, 1]. Image: trilinear in the samples.
  double value(const Eigen::Vector3d& t) const;
};

// Maps texture coordinates (u, v, w) to tile coordinates in [0,1]^3: u, v modulo the tile
// size S (S = 0: the domain's UV box once), w from [domain.lo.w, domain.hi.w].
struct TileFrame {
  TextureDomain domain;
  double tile_size = 0;
  Eigen::Vector3d tile_coordinates(const Eigen::Vector3d& uvw) const;
};

}  // namespace shellmaps
