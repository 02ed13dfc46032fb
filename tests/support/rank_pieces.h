#pragma once
// Meshes split in two slabs for the distributed tests: the part of each face on a 2-part split
// (so the defects planted across its boundary are the same on any rank count), mapped onto the
// ranks of MPI_COMM_WORLD (on one rank every face is rank 0's), and this rank's piece.
#include <array>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "distributed/mesh_partition.h"
#include "mpi_ranks.h"

namespace shellmaps::test {

// Per face its part of the 2-slab split of `mesh` (slab_partition).
inline std::vector<int> two_slabs(const TriMesh& mesh) { return slab_partition(mesh, 2); }

// An edge (a, b) whose two faces lie in different parts, or {-1, -1}.
inline std::array<int, 2> edge_across(const TriMesh& mesh, const std::vector<int>& part) {
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int g = f + 1; g < mesh.num_faces(); ++g) {
      if (part[f] == part[g]) continue;
      int shared[3], count = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          if (mesh.F(f, i) == mesh.F(g, j)) shared[count++] = mesh.F(f, i);
      if (count == 2) return {shared[0], shared[1]};
    }
  return {-1, -1};
}

// This rank's piece of `mesh` with `part` (parts mapped onto the ranks) and its face ids.
struct RankPiece {
  MeshPiece piece;
  std::vector<long long> face_gid;
};
inline RankPiece rank_piece(const TriMesh& mesh, std::vector<int> part) {
  for (int& p : part) p %= comm_size();
  RankPiece r;
  r.piece = extract_piece(mesh, part, comm_rank());
  r.face_gid.assign(r.piece.faces.begin(), r.piece.faces.end());
  return r;
}

}  // namespace shellmaps::test
