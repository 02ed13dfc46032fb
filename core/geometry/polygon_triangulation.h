#pragma once
// Triangulation of one polygon face of a mesh file (OBJ, OFF, PLY polygons) into
// triangles that cover it exactly once: convex polygons as a fan from corner 0 (the
// order readers always used), non-convex ones by ear clipping in the plane of the
// polygon's Newell normal, which keeps the polygon's orientation.
// Spec §1 (objects: the base surface is a triangle mesh).
#include <vector>

#include "core/base/status.h"

namespace shellmaps {

// Appends the triangles of polygon `ids[0..n)` (indices into `positions`, 3 doubles per
// vertex) to `corners` as triples of corner numbers 0..n-1, each listed in the
// polygon's orientation. Fails (InvalidMesh) when the polygon crosses itself or no ear
// can be cut; `corners` is then unchanged. A polygon without area is fanned.
Status triangulate_polygon(const double* positions, const int* ids, int n, std::vector<int>& corners);

}  // namespace shellmaps
