#pragma once
// Loop subdivision (C. Loop, "Smooth Subdivision Surfaces Based on Triangles", 1987),
// for scaling runs: each level splits every triangle into four.
// Spec §9 (figures: scaling runs).
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// `levels` rounds of Loop subdivision. Each round gives V + E vertices (old vertices
// first, in order, then one per edge) and 4F faces, keeping the orientation. Interior
// vertices use Loop's weights beta(n) = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n, boundary
// edges and vertices the cubic B-spline rules (1/2, 1/2 and 1/8, 3/4, 1/8), so open
// meshes keep their boundary curves. Per-corner UVs are interpolated linearly (the new
// corners get the midpoints of the face's UV corners). Needs in-range indices, no
// repeated vertex in a face and no edge with more than 2 faces: otherwise returns the
// input unchanged and sets *status (when given) naming the face or edge.
TriMesh loop_subdivide(const TriMesh& mesh, int levels, Status* status = nullptr);

}  // namespace shellmaps
