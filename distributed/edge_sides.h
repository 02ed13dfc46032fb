#pragma once
// The edges of a mesh spread over MPI ranks, matched across the pieces (spec §1 across ranks):
// each side of a face (the directed edge from corner j to corner j + 1) learns how many faces of
// the whole mesh use its edge and, when exactly two do, the other face, where it lives and
// whether it runs the edge in the same direction. Edges are keyed by the global ids of their
// vertices and met at a directory rank, so a piece boundary is invisible to the result.
#include <vector>

#include <mpi.h>

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct EdgeSide {
  int faces = 0;              // faces of the whole mesh using this edge (0 on an unusable face)
  long long other_face = -1;  // faces == 2: the other face's global id
  int other_rank = -1;        // ... the rank that holds it
  int other_local = -1;       // ... and its row there
  bool same_direction = false;  // faces == 2: the other face runs the edge the same way
};

// A face takes part when its three corners are distinct and in range (as in check_mesh).
bool usable_face(const TriMesh& piece, int f);

// Collective over comm. gid: per piece vertex its id in the whole mesh (distinct within the
// piece); face_gid: per piece face its id in the whole mesh. Returns per side 3 f + j the match
// of edge (F(f, j), F(f, (j + 1) % 3)).
std::vector<EdgeSide> match_edge_sides(MPI_Comm comm, const TriMesh& piece, const std::vector<long long>& gid,
                                       const std::vector<long long>& face_gid);

}  // namespace shellmaps
