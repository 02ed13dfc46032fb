#include "distributed/collective_status.h"

#include <climits>
#include <string>

namespace shellmaps {

Status agree_across_ranks(MPI_Comm comm, const Status& st) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int mine = st.ok() ? INT_MAX : rank, first = INT_MAX;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == INT_MAX) return Status::Success();
  if (!st.ok()) return st;
  return Status::Error(StatusCode::InvalidArgument, "rank " + std::to_string(first) + " refused its piece");
}

}  // namespace shellmaps
