#include "distributed/vertex_numbering.h"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>
#include <mpi.h>

#include "mpi_ranks.h"

namespace shellmaps {
namespace {

using test::comm_rank;
using test::comm_size;

// Rank r holds the global ids [10 r, 10 r + 15) in descending order (its last 5 shared with
// rank r + 1), and every third id of a gap-free range otherwise: ownership goes to the lowest
// rank, the owned ids are consecutive per rank, and every rank sees the owner's id.
TEST(VertexNumbering, LowestRankOwnsAndIdsAgreeAcrossRanks) {
  const int rank = comm_rank(), size = comm_size();
  std::vector<long long> gid;
  for (int j = 14; j >= 0; --j) gid.push_back(10LL * rank + j);
  VertexNumbering num;
  ASSERT_TRUE(number_partitioned_vertices(MPI_COMM_WORLD, gid, num).ok());
  EXPECT_EQ(num.global_count, 10 * size + 5);
  int expected_owned = rank == 0 ? 15 : 10;
  EXPECT_EQ(num.owned_count, expected_owned);
  EXPECT_EQ(num.first, rank == 0 ? 0 : 15 + 10 * (rank - 1));
  for (size_t v = 0; v < gid.size(); ++v) {
    const bool shared_below = rank > 0 && gid[v] < 10LL * rank + 5;
    EXPECT_EQ(num.owned[v] != 0, !shared_below) << "global id " << gid[v];
    // Owned ids follow global-id order; a global id g of this construction has solve id g.
    EXPECT_EQ(num.index[v], gid[v]) << "global id " << gid[v];
  }
}

TEST(VertexNumbering, RepeatedIdFailsOnEveryRank) {
  const int rank = comm_rank();
  std::vector<long long> gid = {1LL + 100 * rank, 2LL + 100 * rank, 3LL + 100 * rank};
  if (rank == 0) gid.push_back(2);  // local vertex 3 repeats local vertex 1's id
  VertexNumbering num;
  const Status st = number_partitioned_vertices(MPI_COMM_WORLD, gid, num);
  EXPECT_FALSE(st.ok());
  if (rank == 0) {
    EXPECT_EQ(st.vertex, 3);
    EXPECT_NE(st.message.find("share global id 2"), std::string::npos) << st.message;
  }
}

}  // namespace
}  // namespace shellmaps
