#pragma once
// Candidate pairs for triangle intersection tests (spec §5 "spatial hierarchy"): the
// pairs of triangles whose closed axis-aligned bounding boxes overlap, found on a uniform
// grid (core/geometry/box_grid_pairs.h, about linear for a mesh's faces, two threads) or,
// where the grid declines (boxes of very unequal size, crowded cells), with CGAL's
// box_intersection_d (a segment-tree sweep, O(F log^3 F) worst, near O(F log F) in
// practice; many boxes are swept in two halves at once, the pairs whose overlap starts
// below the median lower x and the others). Boxes are the exact min/max of the double
// corners, so no pair that could intersect is missed; the answer is the same either way.
#include <utility>
#include <vector>

#include "core/base/eigen_types.h"

namespace shellmaps {

// Pairs (i, j), i < j, of rows of `triangles` (ids into the rows of X) whose boxes
// overlap, sorted lexicographically. Ids must be valid rows of X. grow >= 0 widens every
// box by that length on each side (candidates that stay candidates while corners move
// by up to grow, core/validity/detection_cache.h).
std::vector<std::pair<int, int>> overlapping_box_pairs(const MatrixX3d& X, const MatrixX3i& triangles,
                                                       double grow = 0);

// Pairs (i, j), i a row of `a`, j a row of `b` (both index X), whose boxes overlap,
// sorted lexicographically; grow as above.
std::vector<std::pair<int, int>> overlapping_box_pairs(const MatrixX3d& X, const MatrixX3i& a,
                                                       const MatrixX3i& b, double grow = 0);

}  // namespace shellmaps
