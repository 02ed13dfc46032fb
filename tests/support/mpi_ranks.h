#pragma once
// This process's rank and the rank count in MPI_COMM_WORLD, for the tests run under mpiexec.
#include <mpi.h>

namespace shellmaps::test {

inline int comm_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

inline int comm_size() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

}  // namespace shellmaps::test
