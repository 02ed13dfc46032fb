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
  int united_parts = 0;        // closed components crossing each other, replaced by their union (closed_union.h)
  // Where CGAL's remeshing leaves crossings (core/mesh/crossing_cut.h):
  int cut_faces = 0;   // faces of the input not in the result (crossing ones, rings, bow-tie fans, splinters)
  int fill_faces = 0;  // faces of the result not in the input (fills of the cut holes)
  int open_holes = 0;  // boundary loops of the result the cuts made or widened (left open: joined to a boundary, or every fill crossed)
  int rounds = 0;      // cut-and-fill rounds until no face crossed
};

// Finds the faces of `mesh` that cross another (CGAL::Polygon_mesh_processing::self_intersections,
// exact predicates; faces sharing a vertex or an edge count only where they overlap beyond it;
// distinct vertices at one point touch). Closed components that cross each other are replaced
// by the surface of their union (core/mesh/closed_union.h); what still crosses is removed by CGAL's experimental
// remove_self_intersections (the crossing patches are cut out and refilled, genus kept). Where
// that leaves crossings, starts again from before it and cuts the crossing faces out with a ring,
// fills the holes the cut made and re-detects exactly, in at most 6 rounds (round k cuts k rings more)
// (a fill that crosses again is left open: holes that reach a boundary of the input stay open).
// Assumes a manifold, oriented mesh (after repair's splits); the result is one too, unused
// vertices dropped. On failure the status names a face still crossing and `mesh` is unchanged.
SelfIntersectionRepair remove_self_intersections(TriMesh& mesh);

}  // namespace shellmaps
