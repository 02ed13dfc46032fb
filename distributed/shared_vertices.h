#pragma once
// The vertices a rank's piece shares with other ranks' pieces (a piece boundary), found by
// global id through a directory (global id g lives on rank g mod ranks), and what goes with
// them: per-vertex flags made to agree on every rank that holds the vertex (the union over
// the incident faces, whichever rank owns them), and the halo of other ranks' faces around
// the piece, so that a rank sees the whole one-ring of each of its vertices.
#include <vector>

#include <mpi.h>

#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct SharedVertices {
  // with[q]: this rank's local vertices that rank q's piece holds too, ascending global id
  // (rank q lists the same vertices in the same order); empty for q == this rank.
  std::vector<std::vector<int>> with;
};

// Collective. global_ids: per local vertex, >= 0 and distinct within the piece.
SharedVertices find_shared_vertices(MPI_Comm comm, const std::vector<long long>& global_ids);

// Collective: flags[v] becomes the largest value any rank holding local vertex v has for it.
void agree_on_shared_flags(MPI_Comm comm, const SharedVertices& shared, std::vector<char>& flags);

// Collective: the piece followed by every face of other ranks that uses one of its vertices
// (vertices 0..n-1 are the piece's, in order; halo vertices follow), so that per-vertex
// quantities over the incident faces are exact for the piece's vertices.
TriMesh piece_with_halo(MPI_Comm comm, const TriMesh& piece, const std::vector<long long>& global_ids,
                        const SharedVertices& shared);

}  // namespace shellmaps
