#pragma once
// Closed parts of a base surface that cross one another (two shapes pushed into each other),
// replaced by the surface of the union of their volumes (spec §5: the base must not cross
// itself; a union keeps the outside the user sees, where cutting the crossings out would
// leave open shells with caps inside them).
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Replaces the closed components of `mesh` that cross another closed component (and none of
// which crosses itself) by the boundary of the union of the volumes they bound (CGAL PMP
// corefine_and_compute_union, exact predicates). The other components keep their faces and
// vertex ids; the union's vertices are appended (UVs dropped). Returns how many components were
// united, 0 (mesh unchanged) when none qualifies or CGAL refuses. Assumes manifold, oriented
// (closed components outward) input, as repair leaves it.
int unite_crossing_closed_parts(TriMesh& mesh);

}  // namespace shellmaps
