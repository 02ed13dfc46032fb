#pragma once
// Axis-aligned boxes covering a tetrahedron closely even when it is long and thin (spec §8
// point location): the tet cut into slabs across its longest axis, one box per slab.
#include <vector>

namespace shellmaps {

struct SlabBox {
  double lo[3], hi[3];
};

// Boxes covering the tet with corners c: one box per slab of the tet cut across the axis of its
// largest extent into s = ceil(extent / (2 * smallest height)) slabs (at most 16), each the box
// of the tet's part in the slab (corners inside it and edge crossings of its two planes), all
// padded so that a point with coordinates >= -eps is never missed.
std::vector<SlabBox> slab_boxes(const double* c, double eps);

}  // namespace shellmaps
