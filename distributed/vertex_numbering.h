#pragma once
// The numbering of a partitioned mesh's vertices for a distributed solve (spec §3 over MPI).
// Each rank holds a piece: its own faces and the vertices they use, known by global ids (the
// ids of the undistributed mesh; a vertex on a piece boundary appears on several ranks). Each
// vertex gets one owner, the lowest rank whose piece holds it, and the owned vertices of
// rank r the consecutive solve ids first_r .. first_r + owned_r - 1 in global-id order, ranks
// in order. Computed with PETSc star forests (PetscSF) over a directory of the global ids.
#include <vector>

#include <mpi.h>

#include "core/base/status.h"

namespace shellmaps {

struct VertexNumbering {
  std::vector<int> index;  // per local vertex: its solve id
  std::vector<char> owned;  // per local vertex: 1 when this rank owns it
  int first = 0;            // this rank's solve ids are first .. first + owned_count - 1
  int owned_count = 0;
  int global_count = 0;     // distinct vertices over all ranks
};

// Collective over comm. global_ids: per local vertex, >= 0 and distinct within the piece.
// Fails (InvalidMesh naming the local vertex) on a negative or repeated id, (InvalidArgument)
// above 2^31 - 1 ids, or as PETSc does. On failure every rank returns an error.
Status number_partitioned_vertices(MPI_Comm comm, const std::vector<long long>& global_ids, VertexNumbering& out);

}  // namespace shellmaps
