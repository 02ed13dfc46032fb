#include "distributed/vertex_numbering.h"

#include <algorithm>
#include <climits>
#include <numeric>
#include <string>

#include <petscsf.h>

#include "distributed/collective_status.h"
#include "distributed/petsc_session.h"

namespace shellmaps {

namespace {

// The star forest from this rank's vertices (leaves) to a directory of all global ids (roots,
// spread evenly over the ranks by PetscLayout).
struct Directory {
  PetscSF sf = nullptr;
  PetscLayout layout = nullptr;
  ~Directory() {
    if (sf) PetscSFDestroy(&sf);
    if (layout) PetscLayoutDestroy(&layout);
  }
};

}  // namespace

Status number_partitioned_vertices(MPI_Comm comm, const std::vector<long long>& global_ids, VertexNumbering& out) {
  out = VertexNumbering{};
  Status st = ensure_petsc();
  if (!st.ok()) return st;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const int n = static_cast<int>(global_ids.size());

  // Local checks, agreed on by all ranks before anything collective can diverge.
  long long local_max = -1;
  for (int v = 0; v < n; ++v) {
    if (global_ids[v] < 0 && st.ok())
      st = Status::Error(StatusCode::InvalidMesh, "vertex " + std::to_string(v) + " of rank " + std::to_string(rank) +
                                                      " has a negative global id").at_vertex(v);
    local_max = std::max(local_max, global_ids[v]);
  }
  if (st.ok()) {
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return global_ids[a] < global_ids[b]; });
    for (int j = 1; j < n && st.ok(); ++j)
      if (global_ids[order[j]] == global_ids[order[j - 1]])
        st = Status::Error(StatusCode::InvalidMesh, "vertices " + std::to_string(order[j - 1]) + " and " +
                                                        std::to_string(order[j]) + " of rank " + std::to_string(rank) +
                                                        " share global id " + std::to_string(global_ids[order[j]]))
                 .at_vertex(order[j]);
  }
  long long global_max = -1;
  MPI_Allreduce(&local_max, &global_max, 1, MPI_LONG_LONG, MPI_MAX, comm);
  st = agree_across_ranks(comm, st);
  if (!st.ok()) return st;
  if (global_max >= INT_MAX)
    return Status::Error(StatusCode::InvalidArgument, "global ids up to " + std::to_string(global_max) +
                                                          " exceed this PETSc build's 32-bit indices");
  const PetscInt N = static_cast<PetscInt>(global_max + 1);

  Directory dir;
  std::vector<PetscInt> remote(global_ids.begin(), global_ids.end());
  PetscErrorCode e = PetscLayoutCreate(comm, &dir.layout);
  if (!e) e = PetscLayoutSetSize(dir.layout, N);
  if (!e) e = PetscLayoutSetUp(dir.layout);
  if (!e) e = PetscSFCreate(comm, &dir.sf);
  if (!e) e = PetscSFSetGraphLayout(dir.sf, dir.layout, n, nullptr, PETSC_OWN_POINTER, remote.data());
  if (!e) e = PetscSFSetUp(dir.sf);
  if (e) return petsc_error(e, "PetscSFSetGraphLayout");
  PetscInt nroots = 0;
  PetscLayoutGetLocalSize(dir.layout, &nroots);

  // Owner: the lowest rank holding the vertex (a min-reduction on the directory, sent back).
  std::vector<PetscInt> root(static_cast<size_t>(nroots), PETSC_MAX_INT), leaf(static_cast<size_t>(n), rank);
  e = PetscSFReduceBegin(dir.sf, MPIU_INT, leaf.data(), root.data(), MPI_MIN);
  if (!e) e = PetscSFReduceEnd(dir.sf, MPIU_INT, leaf.data(), root.data(), MPI_MIN);
  if (!e) e = PetscSFBcastBegin(dir.sf, MPIU_INT, root.data(), leaf.data(), MPI_REPLACE);
  if (!e) e = PetscSFBcastEnd(dir.sf, MPIU_INT, root.data(), leaf.data(), MPI_REPLACE);
  if (e) return petsc_error(e, "PetscSFReduce (owners)");
  out.owned.assign(static_cast<size_t>(n), 0);
  std::vector<int> mine;
  for (int v = 0; v < n; ++v)
    if (leaf[v] == rank) {
      out.owned[v] = 1;
      mine.push_back(v);
    }
  std::sort(mine.begin(), mine.end(), [&](int a, int b) { return global_ids[a] < global_ids[b]; });
  out.owned_count = static_cast<int>(mine.size());
  int first = 0;
  MPI_Exscan(&out.owned_count, &first, 1, MPI_INT, MPI_SUM, comm);
  out.first = rank == 0 ? 0 : first;
  MPI_Allreduce(&out.owned_count, &out.global_count, 1, MPI_INT, MPI_SUM, comm);

  // Solve ids: set by the owners, sent to every rank holding the vertex.
  std::fill(leaf.begin(), leaf.end(), -1);
  for (int j = 0; j < out.owned_count; ++j) leaf[mine[j]] = out.first + j;
  std::fill(root.begin(), root.end(), -1);
  e = PetscSFReduceBegin(dir.sf, MPIU_INT, leaf.data(), root.data(), MPI_MAX);
  if (!e) e = PetscSFReduceEnd(dir.sf, MPIU_INT, leaf.data(), root.data(), MPI_MAX);
  if (!e) e = PetscSFBcastBegin(dir.sf, MPIU_INT, root.data(), leaf.data(), MPI_REPLACE);
  if (!e) e = PetscSFBcastEnd(dir.sf, MPIU_INT, root.data(), leaf.data(), MPI_REPLACE);
  if (e) return petsc_error(e, "PetscSFReduce (ids)");
  out.index.assign(leaf.begin(), leaf.end());
  return Status::Success();
}

}  // namespace shellmaps
