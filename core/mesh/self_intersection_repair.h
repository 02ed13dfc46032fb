#pragma once
// Removing self-intersections of a base surface (a surface that crosses itself, e.g. a face
// folded through its neighbours, admits no valid shell at any height; spec §5, §10).
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct SelfIntersectionRepair {
  Status status;               // InvalidMesh naming a face still crossing another after the repair
  int intersecting_faces = 0;  // faces that crossed another before (CGAL PMP self_intersections)
  bool changed = false;        // the mesh was remeshed around them (UVs dropped)
};

// Finds the faces of `mesh` that cross another (CGAL::Polygon_mesh_processing::self_intersections,
// exact predicates; faces sharing a vertex or an edge count only where they overlap beyond it) and
// removes the crossings by CGAL's experimental remove_self_intersections (the crossing patches are
// cut out and refilled, genus kept). Assumes a manifold, oriented mesh (after repair's splits).
// On failure the status names a face still crossing and `mesh` is left as it was given.
SelfIntersectionRepair remove_self_intersections(TriMesh& mesh);

}  // namespace shellmaps
