#pragma once
// The regularized squared distance of the distance-gradient baseline (spec §4, Peng,
// Kristjansson and Zorin 2004): phi = G_sigma * d^2, the squared unsigned distance to the
// base surface S convolved with a Gaussian of width sigma, sampled on a regular grid.
// Where S is flat over a few sigma, phi = d^2 + sigma^2 and grad phi = 2 d grad d exactly,
// so its flow lines are the distance's own; across the medial sheet, where grad d jumps,
// grad phi turns smoothly, so its flow lines never meet (they are the integral curves of a
// Lipschitz field) and an offset along them does not pile vertices up on the sheet.
#include "core/geometry/closest_point.h"
#include "core/base/eigen_types.h"

#include <vector>

namespace shellmaps {

class RegularizedDistance {
 public:
  // Samples d^2 (closest-point query `query` on S) on a grid over the box [lo, hi]
  // (units of S) grown by `reach` + 3 sigma on every side, with cell size `cell` (> 0;
  // grown so that no axis has more than max_cells cells), then smooths it by separable
  // Gaussian passes of width sigma (>= 1.5 cells after any growth of the cell). `threads`
  // as in parallel_for.h (0: default).
  RegularizedDistance(const ClosestPointQuery& query, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                      double reach, double sigma, double cell, int max_cells = 96, int threads = 0);

  // grad phi at x: the trilinear interpolation of the nodes' central-difference gradients
  // (continuous and Lipschitz in x). Zero outside the grid (the caller falls back to grad d).
  Eigen::Vector3d gradient(const Eigen::Vector3d& x) const;

  double sigma() const { return sigma_; }
  double cell() const { return cell_; }
  Eigen::Vector3i dims() const { return dims_; }

 private:
  Eigen::Vector3d origin_;
  Eigen::Vector3i dims_;  // nodes per axis
  double cell_ = 0.0, sigma_ = 0.0;
  std::vector<Eigen::Vector3d> grad_;  // node gradients, x fastest
  long long index(int i, int j, int k) const {
    return (static_cast<long long>(k) * dims_.y() + j) * dims_.x() + i;
  }
};

}  // namespace shellmaps
