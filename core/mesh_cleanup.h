#pragma once
// Small repairs applied before generation, each reported to the caller.
#include "core/tri_mesh.h"

namespace shellmaps {

// Drops vertices no face uses and renumbers faces. Returns old -> new ids (-1: dropped).
Eigen::VectorXi remove_unreferenced_vertices(TriMesh& mesh);

}  // namespace shellmaps
