#pragma once
// The point of smallest norm in the convex hull of a few points (Wolfe 1976, "Finding the
// nearest point in a polytope"). Used for extrusion directions: for unit face normals n_t the
// unit d maximizing min_t d . n_t is p / |p| for the min-norm point p of conv{n_t}, and that
// minimum is |p| (no direction with every d . n_t > 0 exists when p = 0).
// Spec §10 (pinned vertices: extrusion directions).
#include <vector>

#include "core/base/eigen_types.h"

namespace shellmaps {

struct MinNormPoint {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // the min-norm point of the hull
  std::vector<int> support;                     // indices of the points whose combination is x
  Eigen::VectorXd weights;                      // x = sum weights[i] P[support[i]], weights >= 0, sum 1
  bool converged = false;                       // false when the iteration budget ran out
};

// Wolfe's active-set method on points (rows of P, m >= 1 of them); exact up to rounding, with
// the affine sub-problems solved by QR on differences (well conditioned when the points lie
// close together, as nearly parallel normals do). x = 0 (within 1e-14 of the largest |p|)
// when the origin lies in the hull.
MinNormPoint min_norm_point(const std::vector<Eigen::Vector3d>& P);

}  // namespace shellmaps
