#pragma once
// Packing the charts of a seamless atlas (spec §10) by whole-tile shifts only: a shift of a
// chart by whole tiles keeps every seam transition a symmetry of the tiling, so the charts are
// moved into their own cells of a shelf layout (cells of whole tiles, tallest first, rows of
// about 1.2 sqrt(total cells) tiles) and no longer overlap.
#include "core/base/eigen_types.h"

namespace shellmaps {

// Shifts the per-corner UVs (m x 6) of every chart (face_chart: per face 0..charts-1) by whole
// tiles of side tile > 0 into its cell; charts keep their shape and their position within a tile.
void pack_by_whole_tiles(const Eigen::VectorXi& face_chart, int charts, double tile, MatrixX6d& uv);

}  // namespace shellmaps
