#pragma once
// Overlapping pairs of small axis-aligned boxes on a uniform grid (spec §5 "spatial
// hierarchy", the broad phase of the exact detection): every box goes into the cells it
// covers, each cell's boxes are compared, and a pair is reported only by the cell holding
// the lower corner of its overlap, so each overlapping pair is found exactly once. About
// linear for boxes of similar size (a triangle mesh's faces); it declines (returns false)
// when the boxes are too unequal or too crowded for the grid to pay, and the caller sweeps.
#include <cstddef>
#include <utility>
#include <vector>

namespace shellmaps {

// boxes: 6 values per box (lo x y z, hi x y z), closed. With first_b = boxes / 6 (no second
// set), the pairs (i, j), i < j, of overlapping boxes; otherwise only pairs across the sets
// [0, first_b) and [first_b, end), as (i, j - first_b). Appends to `pairs` in no set order;
// false (pairs untouched) when the grid declines or a value is not finite. threads: 0 = default.
bool box_grid_pairs(const std::vector<double>& boxes, std::size_t first_b, int threads,
                    std::vector<std::pair<int, int>>& pairs);

}  // namespace shellmaps
