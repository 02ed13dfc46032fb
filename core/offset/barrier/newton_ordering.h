#pragma once
// The fill-reducing order of the barrier's Newton systems (core/offset/barrier/barrier_descent.h):
// METIS on the base graph, each base vertex's k layers and 3 coordinates kept together.
#include <cstdint>
#include <vector>

#include "core/base/status.h"
#include "core/solve/sparse_cholesky.h"

namespace shellmaps {
namespace barrier_detail {

// perm (for SparseCholesky::analyze with a given order) of the 3 k n x 3 k n Hessian pattern H
// (row 3 u + c for unknown u = (l - 1) n + i and coordinate c; upper triangle or both): METIS on
// the graph of the n base vertices (two adjacent when any of their unknowns share an entry of
// H), each vertex's 3 k unknowns consecutive. A third to a half of the analysis time of METIS on
// the 3 k n unknowns, at the same fill (bunny 30k: 9.92M against 9.87M nonzeros; AMD 12.8M).
// Fails as SparseCholesky::metis_ordering.
Status newton_ordering(const SparseMatrixL& H, int n, int layers, std::vector<std::int64_t>& perm);

}  // namespace barrier_detail
}  // namespace shellmaps
