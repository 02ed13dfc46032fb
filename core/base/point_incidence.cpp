#include "core/base/point_incidence.h"

#include <algorithm>

namespace shellmaps {

PointIncidence triangles_at_points(const MatrixX3i& triangles, int num_points) {
  PointIncidence out;
  num_points = std::max(num_points, 0);
  out.start.assign(static_cast<size_t>(num_points) + 1, 0);
  auto in_range = [num_points](int id) { return id >= 0 && id < num_points; };
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      if (in_range(triangles(t, c))) ++out.start[static_cast<size_t>(triangles(t, c)) + 1];
  for (int p = 0; p < num_points; ++p) out.start[p + 1] += out.start[p];
  out.rows.resize(static_cast<size_t>(out.start.back()));
  std::vector<int> fill(out.start.begin(), out.start.end() - 1);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      if (in_range(triangles(t, c))) out.rows[static_cast<size_t>(fill[triangles(t, c)]++)] = static_cast<int>(t);
  return out;
}

}  // namespace shellmaps
