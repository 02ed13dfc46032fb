#pragma once
// One all-to-all exchange of variable-length messages: per destination rank a vector of plain
// values in, per source rank the vector it sent out; and the gather of every rank's values on
// every rank. Collective over comm.
#include <vector>

#include <mpi.h>

namespace shellmaps {

template <class T>
MPI_Datatype mpi_type_of();
template <>
inline MPI_Datatype mpi_type_of<double>() { return MPI_DOUBLE; }
template <>
inline MPI_Datatype mpi_type_of<long long>() { return MPI_LONG_LONG; }
template <>
inline MPI_Datatype mpi_type_of<int>() { return MPI_INT; }

// send[q]: what goes to rank q (send.size() == ranks); returns recv[q]: what rank q sent here.
template <class T>
std::vector<std::vector<T>> exchange_with_ranks(MPI_Comm comm, const std::vector<std::vector<T>>& send) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  std::vector<int> scount(ranks), rcount(ranks), sdispl(ranks, 0), rdispl(ranks, 0);
  std::vector<T> sbuf;
  for (int q = 0; q < ranks; ++q) {
    scount[q] = static_cast<int>(send[q].size());
    sdispl[q] = static_cast<int>(sbuf.size());
    sbuf.insert(sbuf.end(), send[q].begin(), send[q].end());
  }
  MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int q = 0; q < ranks; ++q) {
    rdispl[q] = total;
    total += rcount[q];
  }
  std::vector<T> rbuf(static_cast<size_t>(total));
  MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), mpi_type_of<T>(), rbuf.data(), rcount.data(), rdispl.data(),
                mpi_type_of<T>(), comm);
  std::vector<std::vector<T>> recv(static_cast<size_t>(ranks));
  for (int q = 0; q < ranks; ++q) recv[q].assign(rbuf.begin() + rdispl[q], rbuf.begin() + rdispl[q] + rcount[q]);
  return recv;
}

// Every rank's values, concatenated in rank order, on every rank; first[q] is where rank q's
// values start (first[ranks] is the total). Collective over comm.
template <class T>
std::vector<T> gather_on_every_rank(MPI_Comm comm, const std::vector<T>& mine, std::vector<int>* first = nullptr) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<size_t>(ranks)), displ(static_cast<size_t>(ranks) + 1, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int q = 0; q < ranks; ++q) displ[q + 1] = displ[q] + counts[q];
  std::vector<T> all(static_cast<size_t>(displ[ranks]));
  MPI_Allgatherv(mine.data(), count, mpi_type_of<T>(), all.data(), counts.data(), displ.data(), mpi_type_of<T>(), comm);
  if (first) *first = displ;
  return all;
}

}  // namespace shellmaps
