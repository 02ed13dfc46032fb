#pragma once
// A uniform grid over a fixed set of closed axis-aligned boxes, built once and queried many times
// by other boxes (spec §5's broad phase against a surface that does not move, e.g. the shell's
// base while the offset layers change). Cells in compressed rows; each overlapping pair is found
// once, in the cell of its overlap's lower corner (cells clamped to the grid, one expression for
// boxes and corners). box_grid_pairs (core/geometry/box_grid_pairs.h) is the one-shot variant
// for boxes that all change.
#include <utility>
#include <vector>

namespace shellmaps {

struct FixedBoxGrid {
  std::vector<double> boxes;  // 6 per box: lo xyz, hi xyz
  double cell = 0;            // 0: not built
  double origin[3] = {0, 0, 0};
  long long dims[3] = {0, 0, 0};
  std::vector<int> start, ids;  // cell c holds ids[start[c] .. start[c + 1])
  std::vector<long long> lower;  // 3 per box: the cell of its lower corner
  bool built() const { return cell > 0; }
};

// Builds the grid of `boxes` (6 finite values per box): cells about 1.5 times the boxes' mean
// largest extent, at most about 8 per box (larger cells otherwise).
void build_fixed_box_grid(std::vector<double> boxes, FixedBoxGrid& grid);

// The pairs (i, j), query box i (6 values per box, closed) overlapping grid box j, sorted by i
// then j, each once. threads: 0 = default.
std::vector<std::pair<int, int>> fixed_box_grid_pairs(const FixedBoxGrid& grid, const std::vector<double>& query,
                                                      int threads);

}  // namespace shellmaps
