#pragma once
// Small repairs applied before generation, each reported to the caller.
// Spec §1 (objects: what a base surface must be).
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Drops vertices no face uses and renumbers faces; UVs (per corner) are unchanged.
// Returns old -> new ids (-1: dropped). Face indices outside [0, n) become -1, so they
// stay out of range (check_mesh still reports them) instead of aliasing a kept vertex.
Eigen::VectorXi remove_unreferenced_vertices(TriMesh& mesh);

}  // namespace shellmaps
