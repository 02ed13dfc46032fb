#include "core/geometry/fixed_box_grid.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "core/base/parallel_for.h"

namespace shellmaps {
namespace {

// The cell of x along axis d, clamped to the grid: the same expression for the boxes and for the
// overlaps' lower corners (so the corner inside both boxes lands in a cell both were put in).
long long cell_at(const FixedBoxGrid& g, double x, int d) {
  const double c = std::floor((x - g.origin[d]) / g.cell);
  return c < 0 ? 0 : c >= static_cast<double>(g.dims[d]) ? g.dims[d] - 1 : static_cast<long long>(c);
}

size_t flat(const FixedBoxGrid& g, long long x, long long y, long long z) {
  return static_cast<size_t>((x * g.dims[1] + y) * g.dims[2] + z);
}

}  // namespace

void build_fixed_box_grid(std::vector<double> boxes, FixedBoxGrid& g) {
  g.boxes = std::move(boxes);
  const size_t nb = g.boxes.size() / 6;
  double lo[3], hi[3], ext = 0;
  for (int d = 0; d < 3; ++d) lo[d] = std::numeric_limits<double>::infinity(), hi[d] = -lo[d];
  for (size_t t = 0; t < nb; ++t) {
    double e = 0;
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], g.boxes[6 * t + d]);
      hi[d] = std::max(hi[d], g.boxes[6 * t + 3 + d]);
      e = std::max(e, g.boxes[6 * t + 3 + d] - g.boxes[6 * t + d]);
    }
    ext += e;
  }
  double span = 0;
  for (int d = 0; d < 3; ++d) span = std::max(span, hi[d] - lo[d]);
  g.cell = std::max(1.5 * ext / static_cast<double>(std::max<size_t>(nb, 1)), std::max(span * 1e-9, 1e-300));
  for (;;) {
    double cells = 1;
    for (int d = 0; d < 3; ++d) {
      g.origin[d] = lo[d];
      g.dims[d] = static_cast<long long>(std::floor((hi[d] - lo[d]) / g.cell)) + 1;
      cells *= static_cast<double>(g.dims[d]);
    }
    if (cells <= 8.0 * static_cast<double>(nb) + 1024) break;
    g.cell *= 1.5;
  }
  const size_t cells = static_cast<size_t>(g.dims[0] * g.dims[1] * g.dims[2]);
  g.start.assign(cells + 1, 0);
  auto for_cells = [&](size_t t, const auto& body) {
    long long a[3], z[3];
    for (int d = 0; d < 3; ++d) a[d] = cell_at(g, g.boxes[6 * t + d], d), z[d] = cell_at(g, g.boxes[6 * t + 3 + d], d);
    for (long long x = a[0]; x <= z[0]; ++x)
      for (long long y = a[1]; y <= z[1]; ++y)
        for (long long w = a[2]; w <= z[2]; ++w) body(flat(g, x, y, w));
  };
  g.lower.resize(3 * nb);
  for (size_t t = 0; t < nb; ++t)
    for (int d = 0; d < 3; ++d) g.lower[3 * t + d] = cell_at(g, g.boxes[6 * t + d], d);
  for (size_t t = 0; t < nb; ++t) for_cells(t, [&](size_t c) { ++g.start[c + 1]; });
  for (size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
  g.ids.resize(static_cast<size_t>(g.start[cells]));
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (size_t t = 0; t < nb; ++t) for_cells(t, [&](size_t c) { g.ids[static_cast<size_t>(fill[c]++)] = static_cast<int>(t); });
}

std::vector<std::pair<int, int>> fixed_box_grid_pairs(const FixedBoxGrid& g, const std::vector<double>& query,
                                                      int threads) {
  using Pairs = std::vector<std::pair<int, int>>;
  const long long nq = static_cast<long long>(query.size() / 6), block = 256;
  // One output per block of query boxes, joined in block order: sorted by i whatever the threads.
  std::vector<Pairs> found(static_cast<size_t>((nq + block - 1) / block));
  parallel_for_blocks(nq, block, threads, [&](long long b, long long begin, long long end) {
    Pairs& out = found[static_cast<size_t>(b)];
    for (long long i = begin; i < end; ++i) {
      const double* a = &query[6 * static_cast<size_t>(i)];
      long long c0[3], c1[3];
      for (int d = 0; d < 3; ++d) c0[d] = cell_at(g, a[d], d), c1[d] = cell_at(g, a[3 + d], d);
      const size_t first = out.size();
      for (long long x = c0[0]; x <= c1[0]; ++x)
        for (long long y = c0[1]; y <= c1[1]; ++y)
          for (long long w = c0[2]; w <= c1[2]; ++w) {
            const long long cell[3] = {x, y, w};
            const size_t c = flat(g, x, y, w);
            for (int e = g.start[c]; e < g.start[c + 1]; ++e) {
              const int j = g.ids[static_cast<size_t>(e)];
              const double* bx = &g.boxes[6 * static_cast<size_t>(j)];
              const long long* lx = &g.lower[3 * static_cast<size_t>(j)];
              bool hit = true;
              // cell_at is monotone: the overlap's lower corner is in cell max(c0, lx).
              for (int d = 0; d < 3 && hit; ++d)
                hit = a[d] <= bx[3 + d] && bx[d] <= a[3 + d] && std::max(c0[d], lx[d]) == cell[d];
              if (hit) out.emplace_back(static_cast<int>(i), j);
            }
          }
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
    }
  });
  Pairs pairs;
  for (Pairs& f : found) pairs.insert(pairs.end(), f.begin(), f.end());
  return pairs;
}

}  // namespace shellmaps
