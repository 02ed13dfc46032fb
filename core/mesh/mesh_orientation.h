#pragma once
// Consistent, outward orientation of a triangle mesh (spec §1: oriented triangles), applied in
// the mesh checks before shell generation; the readers keep the file as it is.
#include <array>

#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct OrientationRepair {
  Status status;               // InvalidMesh naming an edge of a Moebius cycle (not orientable), or Ok
  int flipped_faces = 0;       // faces whose final winding differs from the input's
  int minority_faces = 0;      // of those: turned to agree with the majority of their component
  int inverted_components = 0; // closed components turned outward (their signed volume was negative)
};

// Flips faces (swapping corners 1 and 2, with their per-corner UVs) so that every edge with
// exactly two faces is used once in each direction: within each component (faces joined by such
// edges) the orientation shared by most faces is kept (on a tie, that of its lowest face), and a
// closed component (every edge of its faces has two faces) whose signed volume is negative is
// turned over. Edges with more than two faces, and faces with an index out of range or repeated,
// are ignored (validate_for_shell refuses them). On a non-orientable component the mesh is left
// unchanged and the status names an edge where the propagated windings contradict each other.
OrientationRepair orient_faces(TriMesh& mesh);

// Turns face f over: swaps its corners 1 and 2, with their per-corner UVs.
void flip_face(TriMesh& mesh, int f);

}  // namespace shellmaps
