// Uniform-grid broad phase: cells keyed in 32 bits, (key, box) entries radix-sorted, each
// cell's boxes compared on two threads.
#include "core/geometry/box_grid_pairs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/base/parallel_for.h"
#include "core/base/radix_sort.h"

namespace shellmaps {
namespace {

struct Grid {
  double origin[3] = {0, 0, 0};
  double cell = 1;
  long long dims[3] = {1, 1, 1};
  // The cell coordinate of x along axis d: the same expression for the boxes' corners and the
  // overlaps' corners, so a corner inside both boxes lands in a cell both boxes were put in.
  long long at(double x, int d) const { return static_cast<long long>(std::floor((x - origin[d]) / cell)); }
};

// The grid over the boxes, cells about 1.5 times the boxes' mean largest extent; false when a
// value is not finite.
bool make_grid(const std::vector<double>& b, Grid& g) {
  const size_t n = b.size() / 6;
  double lo[3], hi[3], ext = 0;
  for (int d = 0; d < 3; ++d) lo[d] = std::numeric_limits<double>::infinity(), hi[d] = -lo[d];
  for (size_t i = 0; i < n; ++i) {
    double e = 0;
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(b[6 * i + d]) || !std::isfinite(b[6 * i + 3 + d])) return false;
      lo[d] = std::min(lo[d], b[6 * i + d]);
      hi[d] = std::max(hi[d], b[6 * i + 3 + d]);
      e = std::max(e, b[6 * i + 3 + d] - b[6 * i + d]);
    }
    ext += e;
  }
  double span = 0;
  for (int d = 0; d < 3; ++d) span = std::max(span, hi[d] - lo[d]);
  g.cell = 1.5 * ext / static_cast<double>(std::max<size_t>(n, 1));
  if (!(g.cell > span * 1e-9)) g.cell = std::max(span / std::cbrt(static_cast<double>(n) + 1), 1e-300);
  for (int d = 0; d < 3; ++d) g.origin[d] = lo[d];
  for (;;) {  // at most 2^31 cells, so that a cell key fits in 32 bits
    double cells = 1;
    for (int d = 0; d < 3; ++d) {
      g.dims[d] = g.at(hi[d], d) + 1;
      cells *= static_cast<double>(g.dims[d]);
    }
    if (cells < 2147483648.0) return true;
    g.cell *= 1.26;
  }
}

}  // namespace

bool box_grid_pairs(const std::vector<double>& b, size_t first_b, int threads, std::vector<std::pair<int, int>>& pairs) {
  const size_t n = b.size() / 6;
  const bool bipartite = first_b < n;
  if (n < 2) return true;
  Grid g;
  if (!make_grid(b, g)) return false;
  // Entries (cell key << 32 | box), at most 16 per box on average.
  size_t total = 0;
  for (size_t i = 0; i < n; ++i) {
    size_t c = 1;
    for (int d = 0; d < 3; ++d) c *= static_cast<size_t>(g.at(b[6 * i + 3 + d], d) - g.at(b[6 * i + d], d) + 1);
    total += c;
    if (total > 16 * n + 1024) return false;
  }
  std::vector<std::uint64_t> entries;
  entries.reserve(total);
  // Each box's lower cell: at() is monotone, so the cell of an overlap's lower corner,
  // at(max(lo_i, lo_j)), is max(at(lo_i), at(lo_j)), compared below without a division.
  std::vector<long long> lower(3 * n);
  for (size_t i = 0; i < n; ++i) {
    long long* a = &lower[3 * i];
    long long z[3];
    for (int d = 0; d < 3; ++d) a[d] = g.at(b[6 * i + d], d), z[d] = g.at(b[6 * i + 3 + d], d);
    for (long long x = a[0]; x <= z[0]; ++x)
      for (long long y = a[1]; y <= z[1]; ++y)
        for (long long w = a[2]; w <= z[2]; ++w) {
          const std::uint64_t key = static_cast<std::uint64_t>((x * g.dims[1] + y) * g.dims[2] + w);
          entries.push_back(key << 32 | static_cast<std::uint64_t>(i));
        }
  }
  radix_sort_by_high32(entries, threads);
  // Runs of one cell; the pairs they compare, bounded (crowded cells: the sweep does better).
  std::vector<size_t> runs;
  double work = 0;
  for (size_t s = 0; s < entries.size();) {
    size_t e = s + 1;
    while (e < entries.size() && (entries[e] >> 32) == (entries[s] >> 32)) ++e;
    runs.push_back(s);
    work += 0.5 * static_cast<double>(e - s) * static_cast<double>(e - s - 1);
    s = e;
  }
  runs.push_back(entries.size());
  if (work > 64.0 * static_cast<double>(n) + 1e6) return false;
  const long long num_runs = static_cast<long long>(runs.size()) - 1;
  constexpr long long kBlock = 4096;
  std::vector<std::vector<std::pair<int, int>>> found(static_cast<size_t>((num_runs + kBlock - 1) / kBlock));
  parallel_for_blocks(num_runs, kBlock, threads, [&](long long block, long long begin, long long end) {
    auto& out = found[static_cast<size_t>(block)];
    for (long long r = begin; r < end; ++r) {
      const size_t s = runs[static_cast<size_t>(r)], e = runs[static_cast<size_t>(r) + 1];
      const long long key = static_cast<long long>(entries[s] >> 32);
      const long long cell[3] = {key / (g.dims[1] * g.dims[2]), (key / g.dims[2]) % g.dims[1], key % g.dims[2]};
      for (size_t p = s; p < e; ++p) {
        const size_t i = static_cast<size_t>(entries[p] & 0xffffffffu);
        const double* bi = &b[6 * i];
        const long long* li = &lower[3 * i];
        for (size_t q = p + 1; q < e; ++q) {
          const size_t j = static_cast<size_t>(entries[q] & 0xffffffffu);
          if (bipartite && (i < first_b) == (j < first_b)) continue;
          const double* bj = &b[6 * j];
          const long long* lj = &lower[3 * j];
          bool hit = true;
          for (int d = 0; d < 3 && hit; ++d)
            hit = bi[d] <= bj[3 + d] && bj[d] <= bi[3 + d] && std::max(li[d], lj[d]) == cell[d];
          if (!hit) continue;
          if (!bipartite)
            out.emplace_back(static_cast<int>(std::min(i, j)), static_cast<int>(std::max(i, j)));
          else if (i < first_b)
            out.emplace_back(static_cast<int>(i), static_cast<int>(j - first_b));
          else
            out.emplace_back(static_cast<int>(j), static_cast<int>(i - first_b));
        }
      }
    }
  });
  std::vector<std::uint64_t>().swap(entries);  // before the pairs grow: a lower peak
  std::vector<long long>().swap(lower);
  size_t count = pairs.size();
  for (const auto& f : found) count += f.size();
  pairs.reserve(count);
  for (auto& f : found) {
    pairs.insert(pairs.end(), f.begin(), f.end());
    std::vector<std::pair<int, int>>().swap(f);
  }
  return true;
}

}  // namespace shellmaps
