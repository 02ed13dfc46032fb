// Sampling a volume texture over a regular world-space grid through the inverse shell map (spec §10).
#include "core/mapping/volume_sampling.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace shellmaps {

VolumeSamples sample_volume_texture(const Shell& shell, const RegularGrid& g, const VolumeTexture& texture,
                                    const TileFrame& frame, const Progress& progress, double eps) {
  VolumeSamples r;
  for (int a = 0; a < 3; ++a)
    if (g.dims[a] < 1 || !(g.spacing[a] > 0) || !std::isfinite(g.spacing[a]) || !std::isfinite(g.origin[a])) {
      r.status = Status::Error(StatusCode::InvalidArgument,
                               "the sampling grid needs dimensions >= 1 and finite spacings > 0 (axis " +
                                   std::to_string(a) + ")");
      return r;
    }
  if (shell.texture_corners.rows() != shell.num_tets()) {
    r.status = Status::Error(StatusCode::InvalidArgument, "the shell has no texture corners for its tets");
    return r;
  }
  const long long n = g.size();
  r.values.assign(static_cast<size_t>(n), 0.0f);
  r.inside.assign(static_cast<size_t>(n), 0);
  std::vector<float> best(static_cast<size_t>(n), -std::numeric_limits<float>::infinity());
  const int nt = shell.num_tets();
  for (int t = 0; t < nt; ++t) {
    if ((t & 4095) == 0) {
      if (progress.should_abort()) {
        r = VolumeSamples();
        r.aborted = true;
        return r;
      }
      progress(static_cast<double>(t) / nt, "volume texture");
    }
    Eigen::Vector3d q[4];
    for (int c = 0; c < 4; ++c) {
      const int p = shell.T(t, c);
      if (p < 0 || p >= shell.num_points()) {
        r.status = Status::Error(StatusCode::InvalidArgument, "tet " + std::to_string(t) + " has a point index out of range")
                       .at_face(t);
        return r;
      }
      q[c] = shell.X.row(p).transpose();
    }
    Eigen::Matrix3d M;
    double longest = 0;
    for (int c = 0; c < 3; ++c) M.col(c) = q[c + 1] - q[0];
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (q[a] - q[b]).norm());
    const double det = M.determinant();
    if (!(std::abs(det) > 1e-14 * longest * longest * longest)) continue;  // flat: left out, as the locator does
    const Eigen::Matrix3d inv = M.inverse();
    // The grid points of the tet's box, widened by eps relative to its size.
    int lo[3], hi[3];
    bool empty = false;
    for (int a = 0; a < 3; ++a) {
      const double mn = std::min({q[0][a], q[1][a], q[2][a], q[3][a]}) - eps * longest;
      const double mx = std::max({q[0][a], q[1][a], q[2][a], q[3][a]}) + eps * longest;
      lo[a] = std::max(0, static_cast<int>(std::ceil((mn - g.origin[a]) / g.spacing[a])));
      hi[a] = std::min(g.dims[a] - 1, static_cast<int>(std::floor((mx - g.origin[a]) / g.spacing[a])));
      empty = empty || lo[a] > hi[a];
    }
    if (empty) continue;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const Eigen::Vector3d x(g.origin[0] + i * g.spacing[0], g.origin[1] + j * g.spacing[1],
                                  g.origin[2] + k * g.spacing[2]);
          const Eigen::Vector3d l = inv * (x - q[0]);
          const double l0 = 1.0 - l.sum();
          const double m = std::min({l0, l[0], l[1], l[2]});
          const size_t id = (static_cast<size_t>(k) * g.dims[1] + j) * g.dims[0] + i;
          if (m < -eps || !(m > best[id])) continue;  // not inside, or a better tet (or a lower id) holds it
          best[id] = static_cast<float>(m);
          const double lambda[4] = {l0, l[0], l[1], l[2]};
          Eigen::Vector3d uvw = Eigen::Vector3d::Zero();
          for (int c = 0; c < 4; ++c) uvw += lambda[c] * shell.texture_corners.block<1, 3>(t, 3 * c).transpose();
          r.values[id] = static_cast<float>(texture.value(frame.tile_coordinates(uvw)));
          r.inside[id] = 1;
        }
  }
  for (unsigned char in : r.inside) r.inside_count += in;
  progress(1.0, "volume texture");
  return r;
}

}  // namespace shellmaps
