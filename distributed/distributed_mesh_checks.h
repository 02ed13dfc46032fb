#pragma once
// The preconditions of shell generation (core/mesh/mesh_checks.h, validate_for_shell) on a mesh
// spread over MPI ranks, judged on the whole mesh: edges are met by the global ids of their
// vertices at a directory rank (distributed/edge_sides.h), the faces around a vertex at the
// vertex's directory rank, and equal vertex sets at the directory of their lowest vertex, so a
// defect that straddles a piece boundary (an edge with three faces on two ranks, two faces
// oriented oppositely across it, a vertex whose fans lie on different ranks) is found as on the
// whole mesh.
#include <vector>

#include <mpi.h>

#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Collective over comm. piece, gid, face_gid: as match_edge_sides takes them. Returns on every
// rank the refusal validate_for_shell returns on the whole mesh (the same first violation, in its
// order: non-finite vertex, index out of the piece, repeated vertex, zero area, duplicate face, non-manifold edge,
// non-manifold vertex, inconsistent orientation; the same one-line message naming global vertex
// and face ids), or Ok. An inconsistent edge is named without validate_for_shell's note on
// orientability (run distributed_orient_faces first, which refuses a non-orientable mesh).
Status distributed_validate_for_shell(MPI_Comm comm, const TriMesh& piece, const std::vector<long long>& gid,
                                      const std::vector<long long>& face_gid);

}  // namespace shellmaps
