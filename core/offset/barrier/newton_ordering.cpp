#include "core/offset/barrier/newton_ordering.h"

#include <Eigen/SparseCore>

namespace shellmaps {
namespace barrier_detail {

Status newton_ordering(const SparseMatrixL& H, int n, int layers, std::vector<std::int64_t>& perm) {
  std::vector<Eigen::Triplet<double, std::int64_t>> edges;
  for (Eigen::Index col = 0; col < H.cols(); col += 3)
    for (SparseMatrixL::InnerIterator it(H, col); it; ++it)
      if (it.row() % 3 == 0) {
        const std::int64_t i = (it.row() / 3) % n, j = (col / 3) % n;
        edges.emplace_back(i, j, 1.0);
        edges.emplace_back(j, i, 1.0);
      }
  SparseMatrixL base(n, n);
  base.setFromTriplets(edges.begin(), edges.end());
  std::vector<std::int64_t> order;
  const Status st = SparseCholesky::metis_ordering(base, SparseCholesky::Triangle::Upper, order);
  if (!st.ok()) return st;
  perm.clear();
  perm.reserve(static_cast<size_t>(H.rows()));
  for (std::int64_t i : order)
    for (int l = 0; l < layers; ++l)
      for (int c = 0; c < 3; ++c) perm.push_back(3 * (static_cast<std::int64_t>(l) * n + i) + c);
  return Status::Success();
}

}  // namespace barrier_detail
}  // namespace shellmaps
