// Volume textures over the unit tile and their tiling frame (spec §10).
#include "core/mapping/volume_texture.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace shellmaps {
namespace {

double clamp01(double x) { return std::isfinite(x) ? std::clamp(x, 0.0, 1.0) : 0.0; }

// A lattice value in [0, 1] from a hash of (i, j, k).
double lattice(int i, int j, int k) {
  uint32_t h = static_cast<uint32_t>(i) * 73856093u ^ static_cast<uint32_t>(j) * 19349663u ^
               static_cast<uint32_t>(k) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffffffu) / double(0xffffff);
}

// Trilinear interpolation over a lattice given by `at(i, j, k)` with cells of the unit cube
// split n[0] x n[1] x n[2].
template <class At>
double trilinear(const Eigen::Vector3d& t, const int n[3], At at) {
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double x = t[a] * n[a];
    i0[a] = std::min(static_cast<int>(std::floor(x)), n[a] - 1);
    f[a] = x - i0[a];
  }
  double v = 0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
    if (w != 0) v += w * at(i0[0] + di, i0[1] + dj, i0[2] + dk);
  }
  return v;
}

}  // namespace

bool parse_procedural_texture(const std::string& s, VolumeTextureKind& kind) {
  if (s == "checker") kind = VolumeTextureKind::Checker;
  else if (s == "noise") kind = VolumeTextureKind::Noise;
  else if (s == "rings") kind = VolumeTextureKind::Rings;
  else return false;
  return true;
}

const char* to_string(VolumeTextureKind kind) {
  switch (kind) {
    case VolumeTextureKind::Checker: return "checker";
    case VolumeTextureKind::Noise: return "noise";
    case VolumeTextureKind::Rings: return "rings";
    case VolumeTextureKind::Image: return "image";
  }
  return "image";
}

double VolumeTexture::value(const Eigen::Vector3d& t_in) const {
  const Eigen::Vector3d t(clamp01(t_in.x()), clamp01(t_in.y()), clamp01(t_in.z()));
  switch (kind) {
    case VolumeTextureKind::Checker: {
      const int c = std::min(static_cast<int>(4 * t.x()), 3) + std::min(static_cast<int>(4 * t.y()), 3) +
                    std::min(static_cast<int>(2 * t.z()), 1);
      return c % 2;
    }
    case VolumeTextureKind::Rings: {
      const double r = std::hypot(t.x() - 0.5, t.y() - 0.5);
      return 0.5 + 0.5 * std::cos(2 * M_PI * (4 * r + t.z()));
    }
    case VolumeTextureKind::Noise: {
      const int n[3] = {8, 8, 4};
      return trilinear(t, n, [](int i, int j, int k) { return lattice(i % 8, j % 8, k); });
    }
    case VolumeTextureKind::Image: {
      if (nx < 2 || ny < 2 || nz < 2 || samples.size() != static_cast<size_t>(nx) * ny * nz) return 0;
      const int n[3] = {nx - 1, ny - 1, nz - 1};
      return trilinear(t, n, [this](int i, int j, int k) {
        return static_cast<double>(samples[(static_cast<size_t>(k) * ny + j) * nx + i]);
      });
    }
  }
  return 0;
}

Eigen::Vector3d TileFrame::tile_coordinates(const Eigen::Vector3d& p) const {
  Eigen::Vector3d t;
  for (int a = 0; a < 2; ++a) {
    if (tile_size > 0) {
      const double x = p[a] / tile_size;
      t[a] = x - std::floor(x);
    } else {
      const double ext = domain.hi[a] - domain.lo[a];
      t[a] = ext > 0 ? (p[a] - domain.lo[a]) / ext : 0.0;
    }
  }
  const double H = domain.hi[2] - domain.lo[2];
  t[2] = H > 0 ? (p[2] - domain.lo[2]) / H : 0.0;
  return t;
}

}  // namespace shellmaps
