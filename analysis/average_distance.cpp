#include "analysis/average_distance.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/geometry/closest_point.h"

namespace shellmaps {

AverageDistance average_distance(const MatrixX3d& V, const MatrixX3d& V_offset, const MatrixX3i& F,
                                 int threads) {
  AverageDistance d;
  const Eigen::Index n0 = V.rows(), n1 = V_offset.rows();
  if (n0 + n1 == 0 || F.rows() == 0) return d;
  const ClosestPointQuery to_base(V, F), to_offset(V_offset, F);
  const std::vector<ClosestPointQuery::Hit> a = to_base.closest_all(V_offset, threads);
  const std::vector<ClosestPointQuery::Hit> b = to_offset.closest_all(V, threads);
  double sa = 0, sb = 0;  // summed in index order: deterministic
  for (const auto& h : a) {
    const double x = std::sqrt(h.squared_distance);
    sa += x;
    d.max = std::max(d.max, x);
  }
  for (const auto& h : b) {
    const double x = std::sqrt(h.squared_distance);
    sb += x;
    d.max = std::max(d.max, x);
  }
  d.mean_to_base = n1 ? sa / static_cast<double>(n1) : 0.0;
  d.mean_to_offset = n0 ? sb / static_cast<double>(n0) : 0.0;
  d.mean = (sa + sb) / static_cast<double>(n0 + n1);  // spec §9: mean of all 2n values
  return d;
}

AverageDistance shell_average_distance(const Shell& shell, const MatrixX3i& F, int threads) {
  const int n = shell.base_vertices;
  if (n <= 0 || shell.X.rows() < static_cast<Eigen::Index>(n) * (shell.layers + 1)) return {};
  const MatrixX3d V = shell.X.topRows(n);
  const MatrixX3d Vk = shell.X.middleRows(static_cast<Eigen::Index>(shell.layers) * n, n);
  return average_distance(V, Vk, F, threads);
}

}  // namespace shellmaps
