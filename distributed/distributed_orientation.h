#pragma once
// The orientation fix of the direct path (core/mesh/mesh_orientation.h, spec §1: oriented
// triangles) on a mesh spread over MPI ranks: the same faces are flipped as orient_faces flips
// on the whole mesh. Each rank orients the components of its own faces locally (through edges
// whose two faces it holds); the links across piece boundaries (distributed/edge_sides.h) join
// these local components, and the small graph of local components, gathered on every rank,
// decides per component of the whole mesh the majority winding (a tie keeps that of its lowest
// face) and, when it is closed, the outward turn by its signed volume.
#include <vector>

#include <mpi.h>

#include "core/mesh/mesh_orientation.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Collective over comm. piece, gid, face_gid: as match_edge_sides takes them. Flips the piece's
// faces (corners 1 and 2 swapped, with their UVs) as orient_faces flips them in the whole mesh;
// the counts are over all ranks (the same on every rank). On a non-orientable mesh every rank
// leaves its piece unchanged and returns InvalidMesh naming, by global ids, an edge where the
// windings contradict each other.
OrientationRepair distributed_orient_faces(MPI_Comm comm, TriMesh& piece, const std::vector<long long>& gid,
                                           const std::vector<long long>& face_gid);

}  // namespace shellmaps
