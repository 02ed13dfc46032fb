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

// One ring of that growth, in place: every vertex of a face of `mesh` with a flagged vertex is
// flagged (a mesh spread over ranks grows piece by piece, then agrees on shared vertices).
void grow_by_face_ring(const TriMesh& mesh, std::vector<char>& mark);

}  // namespace shellmaps
