#pragma once
// The base vertices to lower after a detection (spec §5): the vertices of the base faces
// whose prisms were found offending (in any layer), grown by `ring` rings of faces.
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/validity/shell_intersections.h"

namespace shellmaps {

// One flag per base vertex of `mesh`: 1 for a vertex of an offending face of `found`, or of a
// face within `ring` face rings of one; 0 otherwise.
std::vector<char> offending_vertices(const TriMesh& mesh, const ShellIntersections& found, int ring);

}  // namespace shellmaps
