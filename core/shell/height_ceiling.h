#pragma once
// The height ceiling (spec §10): for base vertex i and layer l of k, the shell vertex keeps
// |p_(l,i) - p_(0,i)| <= (l / k) R h_i, a ball around the base vertex. The barrier method holds
// it inside its descent as a constraint (projected Newton, Bertsekas 1982): every trial point is
// projected onto the balls, and at a vertex on its ceiling that the descent pushes outward the
// radial direction is removed from the step. The other methods are clamped to it (the same
// projection) before their own validity checks run.
#include <vector>

#include "core/base/eigen_types.h"
#include "core/shell/shell.h"

namespace shellmaps {

// Radii c_u of the ceiling for every offset-layer vertex u = (l - 1) n + i (k n values):
// (l / k) * ratio * h_i. ratio >= 1 (R of spec §10); +inf radii when ratio is +inf.
Eigen::VectorXd ceiling_radii(const Eigen::VectorXd& h, int layers, double ratio);

// Moves every offset-layer point (layer_points: k n x 3, row u = (l - 1) n + i) that lies beyond
// its radius back onto it, along its offset vector (the projection onto the ball). base: the
// n x 3 base vertices. Returns how many points were moved.
int clamp_to_ceiling(const MatrixX3d& base, MatrixX3d& layer_points, const Eigen::VectorXd& radii);

// The active set of the constraint: per offset-layer vertex u, the unit offset direction when u
// lies on its ceiling (within a relative 1e-7) and the gradient G (k n x 3) pushes it outward
// (-G_u . r_u > 0), else zero. Returns the number of active vertices.
int ceiling_active_set(const MatrixX3d& base, const MatrixX3d& layer_points, const Eigen::MatrixXd& G,
                       const Eigen::VectorXd& radii, MatrixX3d& normal);

// Removes from each row u of M (k n x 3) its component along normal.row(u) (zero rows: unchanged).
void remove_normal_components(const MatrixX3d& normal, Eigen::MatrixXd& M);

// The offset per height: max over all shell vertices (l >= 1) of |p_(l,i) - p_(0,i)| / ((l / k) h_i),
// and the mean over base vertices of |p_(k,i) - p_(0,i)| / h_i (the top layer).
struct OffsetPerHeight {
  double max = 0, mean = 0;
};
OffsetPerHeight offset_per_height(const Shell& shell, const Eigen::VectorXd& h);

}  // namespace shellmaps
