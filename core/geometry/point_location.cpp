// Point location in tetrahedra (spec §8): a uniform grid whose cells list every tet whose
// eps-widened region meets the (slightly widened) cell; the cells of a tet are enumerated
// through the boxes of slabs of it, padded so that a point accepted with a coordinate >= -eps
// is never missed, and kept when the maximum of each barycentric coordinate over the cell is
// >= -eps (with a rounding margin); each entry also records which octants (half cells) of the
// cell the tet meets. Every tet listed in the point's cell for the point's octant is tested.
// The cells of the tets are computed in parallel blocks merged in order (thread-independent).
#include "core/geometry/point_location.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <utility>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/base/morton_code.h"
#include "core/base/parallel_for.h"
#include "core/base/radix_sort.h"
#include "core/geometry/tet_barycentric.h"
#include "core/geometry/tet_slab_boxes.h"

namespace shellmaps {
namespace {

constexpr double kCellScale = 0.5;      // cell size / median largest extent of a slab box
constexpr double kCellsPerEntry = 16.0;  // cap on the cells: this many per slab box (and 2^26)
constexpr long long kBlock = 4096;

// The acceptance rule shared by the index and the brute force: candidate (m, id) beats the
// current best (best_m, best_id) when it has a larger minimum coordinate, ties to the lower id.
inline bool better(double m, int id, double best_m, int best_id) {
  return m > best_m || (m == best_m && (best_id < 0 || id < best_id));
}

// A hint to load the cache line of p (where the compiler has one).
inline void prefetch(const void* p) {
#if defined(__GNUC__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}


}  // namespace

int locate_brute_force(const MatrixX12d& corners, const double p[3], double eps, double lambda[4]) {
  int best = -1;
  double best_m = -std::numeric_limits<double>::infinity(), l[4];
  for (Eigen::Index t = 0; t < corners.rows(); ++t) {
    TetInverse d;
    if (!tet_inverse(&corners(t, 0), d)) continue;
    const double m = barycentric_min(d.inv, d.origin, p, l);
    if (m >= -eps && better(m, static_cast<int>(t), best_m, best)) {
      best = static_cast<int>(t);
      best_m = m;
      std::copy(l, l + 4, lambda);
    }
  }
  if (best < 0) std::fill(lambda, lambda + 4, 0.0);
  return best;
}

Status TetLocator::build(const MatrixX3d& X, const MatrixX4i& T, double eps) {
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int j = 0; j < 4; ++j)
      if (T(t, j) < 0 || T(t, j) >= X.rows()) {
        *this = TetLocator();
        return Status::Error(StatusCode::InvalidArgument,
                             "tet " + std::to_string(t) + " has point index " + std::to_string(T(t, j)) +
                                 " out of range [0, " + std::to_string(X.rows()) + ")")
            .at_face(static_cast<int>(t));
      }
  return build(tet_corners(X, T), eps);
}

Status TetLocator::build(const MatrixX12d& corners, double eps) {
  *this = TetLocator();
  eps_ = eps;
  const int t = static_cast<int>(corners.rows());
  num_tets_ = t;
  std::vector<int> listed;             // non-flat tets
  std::vector<TetInverse> inverse;        // per listed tet
  std::vector<SlabBox> boxes;          // per listed tet: boxes [box_first[k], box_first[k + 1])
  std::vector<int> box_first{0};
  for (int i = 0; i < t; ++i) {
    const double* c = &corners(i, 0);
    for (int k = 0; k < 12; ++k)
      if (!std::isfinite(c[k])) {
        *this = TetLocator();
        return Status::Error(StatusCode::InvalidArgument,
                             "tet " + std::to_string(i) + " has a non-finite corner coordinate")
            .at_face(i);
      }
    TetInverse inv;
    if (!tet_inverse(c, inv)) {
      ++flat_tets_;
      continue;
    }
    listed.push_back(i);
    inverse.push_back(inv);
    for (const SlabBox& b : slab_boxes(c, eps)) boxes.push_back(b);
    box_first.push_back(static_cast<int>(boxes.size()));
  }
  const int nl = static_cast<int>(listed.size());
  if (nl == 0) return Status::Success();
  double ulo[3], uhi[3];
  for (int k = 0; k < 3; ++k) {
    ulo[k] = std::numeric_limits<double>::infinity();
    uhi[k] = -std::numeric_limits<double>::infinity();
  }
  std::vector<double> size(boxes.size());
  for (size_t b = 0; b < boxes.size(); ++b) {
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      ulo[k] = std::min(ulo[k], boxes[b].lo[k]);
      uhi[k] = std::max(uhi[k], boxes[b].hi[k]);
      s = std::max(s, boxes[b].hi[k] - boxes[b].lo[k]);
    }
    size[b] = s;
  }
  // Cell size: about the median box, coarsened while there would be too many cells.
  std::nth_element(size.begin(), size.begin() + size.size() / 2, size.end());
  const double emax = std::max(std::max(uhi[0] - ulo[0], uhi[1] - ulo[1]), uhi[2] - ulo[2]);
  double h = kCellScale * size[size.size() / 2];
  if (!(h > 1e-9 * emax)) h = std::max(1e-9 * emax, 1e-300);
  const double cap = std::min(kCellsPerEntry * static_cast<double>(boxes.size()) + 64.0, 67108864.0);
  for (;;) {
    double cells = 1;
    for (int k = 0; k < 3; ++k) cells *= std::floor((uhi[k] - ulo[k]) / h + 1.0) + 1.0;
    if (cells <= cap) break;
    h *= 1.1;
  }
  inv_h_ = 1.0 / h;
  for (int k = 0; k < 3; ++k) {
    lo_[k] = ulo[k] - 0.5 * h;
    n_[k] = static_cast<int>(std::floor((uhi[k] - ulo[k]) / h + 1.0)) + 1;
  }
  // Listed tets in Morton order of their centroids: the tets of nearby cells are near in memory.
  std::vector<std::pair<std::uint64_t, int>> order(nl);
  for (int k = 0; k < nl; ++k) {
    const double* c = &corners(listed[k], 0);
    std::uint64_t q[3];
    for (int a = 0; a < 3; ++a) {
      const double f = ((c[a] + c[3 + a] + c[6 + a] + c[9 + a]) * 0.25 - lo_[a]) * inv_h_ / n_[a];
      q[a] = static_cast<std::uint64_t>(std::min(std::max(f, 0.0), 1.0) * 2097151.0);
    }
    order[k] = {morton3(q[0], q[1], q[2]), k};
  }
  std::sort(order.begin(), order.end());
  data_.resize(nl);
  id_.resize(nl);

  // (cell, listed tet) pairs, then bucketed by cell.
  // Per block of listed tets (in parallel; the result does not depend on the thread count):
  // (cell << 8 | octant mask, listed tet) entries in the order of the tets.
  struct Entries {
    std::vector<std::uint64_t> cell_mask;
    std::vector<int> tet;
  };
  constexpr long long kTetBlock = 1024;
  std::vector<Entries> blocks((nl + kTetBlock - 1) / kTetBlock);
  const long long nx = n_[0], nxy = static_cast<long long>(n_[0]) * n_[1];
  const long long nc = nxy * n_[2];
  // Per running block: the last tet that met each cell (tets are numbered once, so no reset).
  std::mutex pool_mutex;
  std::vector<std::vector<int>> pool;
  auto take = [&]() {
    std::lock_guard<std::mutex> lock(pool_mutex);
    if (pool.empty()) return std::vector<int>(nc, -1);
    std::vector<int> s = std::move(pool.back());
    pool.pop_back();
    return s;
  };
  auto give = [&](std::vector<int>&& s) {
    std::lock_guard<std::mutex> lock(pool_mutex);
    pool.push_back(std::move(s));
  };
  parallel_for_blocks(nl, kTetBlock, 0, [&](long long block, long long begin, long long end) {
    Entries& out = blocks[block];
    std::vector<int> seen = take();
    for (int j = static_cast<int>(begin); j < end; ++j) {
      const int k = order[j].second;
      TetData& d = data_[j];
      std::copy(inverse[k].inv, inverse[k].inv + 9, d.inv);
      std::copy(inverse[k].origin, inverse[k].origin + 3, d.origin);
      id_[j] = listed[k];
      // Gradients of the coordinates: rows of inv for 1..3, minus their sum for 0.
      double g[4][3];
      for (int a = 0; a < 3; ++a) {
        g[1][a] = d.inv[a];
        g[2][a] = d.inv[3 + a];
        g[3][a] = d.inv[6 + a];
        g[0][a] = -(g[1][a] + g[2][a] + g[3][a]);
      }
      double s[4], omax = 0;
      for (int a = 0; a < 3; ++a) omax = std::max(omax, std::abs(d.origin[a]));
      for (int i = 0; i < 4; ++i) s[i] = std::abs(g[i][0]) + std::abs(g[i][1]) + std::abs(g[i][2]);
      // The cells of the slab boxes that meet the tet widened to coordinates >= -eps: the largest
      // of each coordinate over the cell (widened by 4%) against -eps, less a rounding margin; the
      // same for the octants of the cell (widened by 8%), from the centre's coordinates by linearity.
      const double r = 0.52 * h, ro = 0.27 * h, q = 0.25 * h;
      for (int b = box_first[k]; b < box_first[k + 1]; ++b) {
        int i0[3], i1[3];
        for (int a = 0; a < 3; ++a) {
          i0[a] = std::max(0, static_cast<int>(std::floor((boxes[b].lo[a] - lo_[a]) * inv_h_ - 0.05)));
          i1[a] = std::min(n_[a] - 1, static_cast<int>(std::floor((boxes[b].hi[a] - lo_[a]) * inv_h_ + 0.05)));
        }
        for (long long z = i0[2]; z <= i1[2]; ++z)
          for (long long y = i0[1]; y <= i1[1]; ++y)
            for (long long x = i0[0]; x <= i1[0]; ++x) {
              const long long cell = x + nx * y + nxy * z;
              if (seen[cell] == j) continue;  // already met through another slab box
              seen[cell] = j;
              const double ctr[3] = {lo_[0] + (x + 0.5) * h, lo_[1] + (y + 0.5) * h, lo_[2] + (z + 0.5) * h};
              double l[4], bound[4];
              barycentric_min(d.inv, d.origin, ctr, l);
              const double xmax = std::max(
                  std::max(std::abs(ctr[0] - d.origin[0]), std::abs(ctr[1] - d.origin[1])), std::abs(ctr[2] - d.origin[2]));
              bool meets = true;
              for (int i = 0; i < 4; ++i) {
                bound[i] = -eps - (1e-6 + 1e-10 * s[i] * (xmax + r + omax));
                meets = meets && l[i] + r * s[i] >= bound[i];
              }
              if (!meets) continue;
              unsigned mask = 0;
              for (int o = 0; o < 8; ++o) {
                bool in = true;
                for (int i = 0; i < 4 && in; ++i) {
                  const double lo = l[i] + q * ((o & 1 ? g[i][0] : -g[i][0]) + (o & 2 ? g[i][1] : -g[i][1]) +
                                                (o & 4 ? g[i][2] : -g[i][2]));
                  in = lo + ro * s[i] >= bound[i];
                }
                mask |= static_cast<unsigned>(in) << o;
              }
              if (mask == 0) continue;
              out.cell_mask.push_back(static_cast<std::uint64_t>(cell) << 8 | mask);
              out.tet.push_back(j);
            }
      }
    }
    give(std::move(seen));
  });
  pool.clear();
  cell_start_.assign(nc + 1, 0);
  size_t total = 0;
  for (const Entries& b : blocks) {
    total += b.tet.size();
    for (std::uint64_t cm : b.cell_mask) ++cell_start_[(cm >> 8) + 1];
  }
  if (total > static_cast<size_t>(std::numeric_limits<int>::max())) {  // cell offsets are int
    const std::string n = std::to_string(total);
    *this = TetLocator();
    return Status::Error(StatusCode::Unsupported,
                         "point location: the tets meet " + n +
                             " grid cells in all, beyond this index's 2^31 (tets of very different sizes?)");
  }
  for (long long c = 0; c < nc; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_tets_.resize(total);
  cell_mask_.resize(total);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (const Entries& b : blocks)
    for (size_t e = 0; e < b.tet.size(); ++e) {
      const int at = fill[b.cell_mask[e] >> 8]++;
      cell_tets_[at] = b.tet[e];
      cell_mask_[at] = static_cast<std::uint8_t>(b.cell_mask[e] & 0xff);
    }
  return Status::Success();
}

long long TetLocator::cell_of(const double p[3]) const {
  if (cell_start_.empty()) return -1;
  int i[3], octant = 0;
  for (int a = 0; a < 3; ++a) {
    const double f = (p[a] - lo_[a]) * inv_h_;
    if (!(f >= 0.0 && f < static_cast<double>(n_[a]))) return -1;  // also NaN
    i[a] = std::min(static_cast<int>(f), n_[a] - 1);
    octant |= (f - i[a] >= 0.5) << a;
  }
  return (i[0] + static_cast<long long>(n_[0]) * (i[1] + static_cast<long long>(n_[1]) * i[2])) << 3 | octant;
}

int TetLocator::locate_in_cell(long long code, const double p[3], double lambda[4]) const {
  int best_id = -1;  // the tet id (id_ of the listed tet)
  double best_m = -std::numeric_limits<double>::infinity();
  if (code >= 0) {
    const long long cell = code >> 3;
    const unsigned bit = 1u << (code & 7);
    double l[4];
    for (int e = cell_start_[cell], end = cell_start_[cell + 1]; e < end; ++e) {
      if (!(cell_mask_[e] & bit)) continue;
      const int j = cell_tets_[e];
      const TetData& d = data_[j];
      const double m = barycentric_min(d.inv, d.origin, p, l);
      if (m >= -eps_ && better(m, id_[j], best_m, best_id)) {
        best_id = id_[j];
        best_m = m;
        std::copy(l, l + 4, lambda);
      }
    }
  }
  if (best_id < 0) std::fill(lambda, lambda + 4, 0.0);
  return best_id;
}

int TetLocator::locate(const double p[3], double lambda[4]) const {
  return locate_in_cell(cell_of(p), p, lambda);
}

PointLocations TetLocator::locate(const MatrixX3d& P, const Progress& progress, int threads) const {
  return locate(P, nullptr, progress, threads);
}

PointLocations TetLocator::locate(const MatrixX3d& P, const LocatedChunk& sink, const Progress& progress,
                                  int threads) const {
  PointLocations r;
  const long long np = P.rows();
  r.tet.resize(np);
  if (!sink) r.lambda.resize(np, 4);
  std::atomic<bool> stop{false};
  std::atomic<long long> done{0};
  const std::thread::id caller = std::this_thread::get_id();
  progress(0.0, "point location");
  // Queries in Morton order of their position in the grid, so that consecutive queries read
  // nearby cells and tets (cache-friendly); each answer is independent of the order.
  // 30-bit codes (10 bits per axis of the grid) above 32-bit indices; points outside the grid last.
  const bool sorted = np <= 0xffffffffLL;
  std::vector<std::uint64_t> order(sorted ? np : 0);
  if (sorted) {
    parallel_for_blocks(np, kBlock, threads, [&](long long, long long begin, long long end) {
      for (long long i = begin; i < end; ++i) {
        std::uint64_t code = 0xffffffffULL;
        if (cell_of(&P(i, 0)) >= 0) {
          std::uint64_t q[3];
          for (int k = 0; k < 3; ++k) {
            const double f = (P(i, k) - lo_[k]) * inv_h_ / n_[k];
            q[k] = static_cast<std::uint64_t>(std::min(std::max(f, 0.0), 1.0) * 1023.0);
          }
          code = morton3(q[0], q[1], q[2]);
        }
        order[i] = code << 32 | static_cast<std::uint64_t>(i);
      }
    });
  }
  radix_sort_by_high32(order, threads);
  parallel_for_blocks(np, kBlock, threads, [&](long long, long long begin, long long end) {
    if (stop.load(std::memory_order_relaxed)) return;
    // In chunks: gather the points (independent loads) and their cells, locate, then scatter.
    constexpr int kChunk = 256;
    double p[kChunk][3], l[kChunk][4];
    long long cell[kChunk], index[kChunk];
    int tet[kChunk];
    for (long long c0 = begin; c0 < end; c0 += kChunk) {
      const int nc = static_cast<int>(std::min<long long>(kChunk, end - c0));
      for (int k = 0; k < nc; ++k) {
        const long long i = sorted ? static_cast<long long>(order[c0 + k] & 0xffffffffULL) : c0 + k;
        index[k] = i;
        for (int a = 0; a < 3; ++a) p[k][a] = P(i, a);
      }
      for (int k = 0; k < nc; ++k) {
        cell[k] = cell_of(p[k]);
        if (cell[k] >= 0) prefetch(&cell_start_[cell[k] >> 3]);
      }
      for (int k = 0; k < nc; ++k)
        if (cell[k] >= 0) {
          const int e = cell_start_[cell[k] >> 3];
          prefetch(&cell_tets_[e]);
          prefetch(&cell_mask_[e]);
        }
      for (int k = 0; k < nc; ++k) {
        tet[k] = locate_in_cell(cell[k], p[k], l[k]);
      }
      for (int k = 0; k < nc; ++k) r.tet[index[k]] = tet[k];
      if (sink) {
        sink(nc, index, tet, l);
      } else {
        for (int k = 0; k < nc; ++k)
          for (int a = 0; a < 4; ++a) r.lambda(index[k], a) = l[k][a];
      }
    }
    const long long d = done.fetch_add(end - begin, std::memory_order_relaxed) + (end - begin);
    if (std::this_thread::get_id() == caller) {  // progress and abort from one thread only
      if (progress.should_abort()) stop.store(true);
      progress(static_cast<double>(d) / static_cast<double>(np), "point location");
    }
  });
  r.aborted = stop.load();
  for (long long i = 0; i < np; ++i) r.outside += r.tet[i] < 0;
  if (!r.aborted) progress(1.0, "point location");
  return r;
}

}  // namespace shellmaps
