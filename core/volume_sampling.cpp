// Sampling a volume texture over a regular world-space grid through the inverse shell map (spec §10).
#include "core/volume_sampling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/parallel_for.h"

namespace shellmaps {

VolumeSamples sample_volume_texture(const ShellMap& map, const RegularGrid& g, const VolumeTexture& texture,
                                    const TileFrame& frame, const Progress& progress, int threads) {
  VolumeSamples r;
  for (int a = 0; a < 3; ++a)
    if (g.dims[a] < 1 || !(g.spacing[a] > 0) || !std::isfinite(g.spacing[a]) || !std::isfinite(g.origin[a])) {
      r.status = Status::Error(StatusCode::InvalidArgument,
                               "the sampling grid needs dimensions >= 1 and finite spacings > 0 (axis " +
                                   std::to_string(a) + ")");
      return r;
    }
  const long long n = g.size();
  r.values.assign(static_cast<size_t>(n), 0.0f);
  r.inside.assign(static_cast<size_t>(n), 0);
  const long long slice = static_cast<long long>(g.dims[0]) * g.dims[1];
  const int slab = static_cast<int>(std::max<long long>(1, (1 << 20) / slice));  // about 1 M points at once
  for (int k0 = 0; k0 < g.dims[2]; k0 += slab) {
    const int k1 = std::min(g.dims[2], k0 + slab);
    const long long first = k0 * slice, count = (k1 - k0) * slice;
    MatrixX3d P(count, 3);
    for (long long q = 0; q < count; ++q) {
      const long long id = first + q;
      const long long i = id % g.dims[0], j = (id / g.dims[0]) % g.dims[1], k = id / slice;
      P.row(q) << g.origin[0] + i * g.spacing[0], g.origin[1] + j * g.spacing[1], g.origin[2] + k * g.spacing[2];
    }
    const MappedPoints m =
        map.to_texture(P, progress.sub(static_cast<double>(k0) / g.dims[2], static_cast<double>(k1) / g.dims[2]),
                       threads);
    if (m.aborted) {
      r = VolumeSamples();
      r.aborted = true;
      return r;
    }
    if (!m.status.ok()) {
      r.status = m.status;
      return r;
    }
    parallel_for_blocks(count, 1 << 14, threads, [&](long long, long long b, long long e) {
      for (long long q = b; q < e; ++q) {
        if (m.tet[q] < 0) continue;
        const size_t id = static_cast<size_t>(first + q);
        r.inside[id] = 1;
        r.values[id] = static_cast<float>(texture.value(frame.tile_coordinates(m.points.row(q).transpose())));
      }
    });
    r.inside_count += count - m.outside;
  }
  progress(1.0, "volume texture");
  return r;
}

}  // namespace shellmaps
