// Sampling a volume texture over a regular world-space grid through the inverse shell map (spec §10).
#include "core/mapping/volume_sampling.h"

#include <Eigen/LU>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "core/base/parallel_for.h"

namespace shellmaps {

VolumeSamples sample_volume_texture(const Shell& shell, const RegularGrid& g, const VolumeTexture& texture,
                                    const TileFrame& frame, const Progress& progress, double eps, int threads) {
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
  // Per tet: its inverse frame and box of grid points (flat tets left out, as the locator does).
  struct TetBox {
    Eigen::Matrix3d inv;
    Eigen::Vector3d q0;
    int lo[3], hi[3];
  };
  std::vector<TetBox> boxes(static_cast<size_t>(nt));
  std::vector<char> used(static_cast<size_t>(nt), 0);
  for (int t = 0; t < nt; ++t) {
    Eigen::Vector3d q[4];
    for (int c = 0; c < 4; ++c) {
      const int p = shell.T(t, c);
      if (p < 0 || p >= shell.num_points()) {
        r = VolumeSamples();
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
    TetBox& b = boxes[static_cast<size_t>(t)];
    b.inv = M.inverse();
    b.q0 = q[0];
    bool empty = false;  // the grid points of the tet's box, widened by eps relative to its size
    for (int a = 0; a < 3; ++a) {
      const double mn = std::min({q[0][a], q[1][a], q[2][a], q[3][a]}) - eps * longest;
      const double mx = std::max({q[0][a], q[1][a], q[2][a], q[3][a]}) + eps * longest;
      b.lo[a] = std::max(0, static_cast<int>(std::ceil((mn - g.origin[a]) / g.spacing[a])));
      b.hi[a] = std::min(g.dims[a] - 1, static_cast<int>(std::floor((mx - g.origin[a]) / g.spacing[a])));
      empty = empty || b.lo[a] > b.hi[a];
    }
    used[static_cast<size_t>(t)] = !empty;
  }
  // Slabs of grid layers, each owned by one thread (so voxels are written without races); each
  // slab scans its tets in id order, so the result does not depend on the thread count.
  constexpr int kSlab = 4;
  const int slabs = (g.dims[2] + kSlab - 1) / kSlab;
  std::vector<std::vector<int>> slab_tets(static_cast<size_t>(slabs));
  for (int t = 0; t < nt; ++t)
    if (used[static_cast<size_t>(t)])
      for (int sl = boxes[t].lo[2] / kSlab; sl <= boxes[t].hi[2] / kSlab; ++sl) slab_tets[sl].push_back(t);
  std::atomic<bool> abort{false};
  std::atomic<long long> done{0};
  const std::thread::id caller = std::this_thread::get_id();
  parallel_for_blocks(slabs, 1, threads, [&](long long sl, long long, long long) {
    if (abort.load(std::memory_order_relaxed)) return;
    if (std::this_thread::get_id() == caller) {  // progress and abort from one thread only
      if (progress.should_abort()) abort = true;
      progress(static_cast<double>(done.load()) / slabs, "volume texture");
    }
    const int k0 = static_cast<int>(sl) * kSlab, k1 = std::min(g.dims[2] - 1, k0 + kSlab - 1);
    for (const int t : slab_tets[static_cast<size_t>(sl)]) {
      const TetBox& b = boxes[static_cast<size_t>(t)];
      // Along a grid row the coordinates are affine in i: only the i where all four can be
      // >= -eps are visited (widened by one voxel; the test per voxel decides).
      const Eigen::Vector3d di = b.inv.col(0) * g.spacing[0];
      const double d[4] = {-di.sum(), di[0], di[1], di[2]};
      for (int k = std::max(k0, b.lo[2]); k <= std::min(k1, b.hi[2]); ++k)
        for (int j = b.lo[1]; j <= b.hi[1]; ++j) {
          const Eigen::Vector3d x0(g.origin[0], g.origin[1] + j * g.spacing[1], g.origin[2] + k * g.spacing[2]);
          const Eigen::Vector3d l = b.inv * (x0 - b.q0);
          const double a[4] = {1.0 - l.sum(), l[0], l[1], l[2]};
          double ilo = b.lo[0], ihi = b.hi[0];
          for (int c = 0; c < 4; ++c) {
            if (d[c] > 0) ilo = std::max(ilo, std::floor((-eps - a[c]) / d[c]) - 1);
            else if (d[c] < 0) ihi = std::min(ihi, std::ceil((-eps - a[c]) / d[c]) + 1);
            else if (a[c] < -eps) ihi = -1;
          }
          if (ilo > ihi) continue;  // (both within the box then: safe to convert)
          for (int i = static_cast<int>(ilo); i <= static_cast<int>(ihi); ++i) {
            const Eigen::Vector3d x(g.origin[0] + i * g.spacing[0], x0[1], x0[2]);
            const Eigen::Vector3d lx = b.inv * (x - b.q0);
            const double l0 = 1.0 - lx.sum();
            const double m = std::min({l0, lx[0], lx[1], lx[2]});
            const size_t id = (static_cast<size_t>(k) * g.dims[1] + j) * g.dims[0] + i;
            if (m < -eps || !(m > best[id])) continue;  // not inside, or a better tet (or a lower id) holds it
            best[id] = static_cast<float>(m);
            const double lambda[4] = {l0, lx[0], lx[1], lx[2]};
            Eigen::Vector3d uvw = Eigen::Vector3d::Zero();
            for (int c = 0; c < 4; ++c) uvw += lambda[c] * shell.texture_corners.block<1, 3>(t, 3 * c).transpose();
            r.values[id] = static_cast<float>(texture.value(frame.tile_coordinates(uvw)));
            r.inside[id] = 1;
          }
        }
    }
    ++done;
  });
  if (abort) {
    r = VolumeSamples();
    r.aborted = true;
    return r;
  }
  for (unsigned char in : r.inside) r.inside_count += in;
  progress(1.0, "volume texture");
  return r;
}

}  // namespace shellmaps
