#pragma once
// World-space sampling of a volume texture through the inverse shell map (spec §10): at each
// point x of a regular grid, locate x in a shell tet, take the barycentric combination of the
// tet's texture corners to get (u, v, w), map that to tile coordinates (core/mapping/volume_texture.h)
// and read the texture there. Points in no tet are blank. The grid points are located by
// scanning each tet's box of grid points (rather than searching a tet per point), along each
// grid row only over the stretch where the tet's coordinates, affine in the row, can all be
// >= -eps (a shell tet is thin: most of its box is outside it), with the rule
// of core/geometry/point_location.h: the tet whose smallest barycentric coordinate is largest, >= -eps,
// lower id on ties, flat tets left out.
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/shell/shell.h"
#include "core/base/status.h"
#include "core/mapping/volume_texture.h"

namespace shellmaps {

// Points origin + (i, j, k) * spacing, i < dims[0], j < dims[1], k < dims[2]; x fastest.
struct RegularGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d spacing = Eigen::Vector3d::Ones();
  int dims[3] = {1, 1, 1};
  long long size() const { return static_cast<long long>(dims[0]) * dims[1] * dims[2]; }
};

struct VolumeSamples {
  Status status;
  std::vector<float> values;          // per grid point: the texture, 0 where blank
  std::vector<unsigned char> inside;  // per grid point: 1 inside a shell tet
  long long inside_count = 0;
  bool aborted = false;
};

// Fails on a grid with a non-positive or non-finite spacing or dimension, or a shell whose
// texture corners do not match its tets. Runs on `threads` threads (0: default_thread_count()),
// slabs of grid layers each on one; the result does not depend on their number.
VolumeSamples sample_volume_texture(const Shell& shell, const RegularGrid& grid, const VolumeTexture& texture,
                                    const TileFrame& frame, const Progress& progress = {}, double eps = 1e-9,
                                    int threads = 0);

}  // namespace shellmaps
