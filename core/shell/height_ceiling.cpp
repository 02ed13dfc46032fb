// The height ceiling (spec §10): radii, the projection, the active set and the offset figures.
#include "core/shell/height_ceiling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shellmaps {

Eigen::VectorXd ceiling_radii(const Eigen::VectorXd& h, int layers, double ratio) {
  const Eigen::Index n = h.size();
  Eigen::VectorXd c(static_cast<Eigen::Index>(layers) * n);
  for (int l = 1; l <= layers; ++l)
    for (Eigen::Index i = 0; i < n; ++i)
      c[(l - 1) * n + i] = std::isinf(ratio) ? std::numeric_limits<double>::infinity()
                                             : (static_cast<double>(l) / layers) * ratio * h[i];
  return c;
}

int clamp_to_ceiling(const MatrixX3d& base, MatrixX3d& layer_points, const Eigen::VectorXd& radii) {
  const Eigen::Index n = base.rows();
  int moved = 0;
  for (Eigen::Index u = 0; u < radii.size(); ++u) {
    const Eigen::RowVector3d r = layer_points.row(u) - base.row(u % n);
    const double len = r.norm();
    if (len > radii[u]) {
      layer_points.row(u) = base.row(u % n) + (radii[u] / len) * r;
      ++moved;
    }
  }
  return moved;
}

int ceiling_active_set(const MatrixX3d& base, const MatrixX3d& layer_points, const Eigen::MatrixXd& G,
                       const Eigen::VectorXd& radii, MatrixX3d& normal) {
  const Eigen::Index n = base.rows();
  normal.setZero(radii.size(), 3);
  int active = 0;
  for (Eigen::Index u = 0; u < radii.size(); ++u) {
    const Eigen::RowVector3d r = layer_points.row(u) - base.row(u % n);
    const double len = r.norm();
    if (!(len >= radii[u] * (1 - 1e-7)) || !(len > 0)) continue;
    const Eigen::RowVector3d unit = r / len;
    if (-G.row(u).dot(unit) > 0) {
      normal.row(u) = unit;
      ++active;
    }
  }
  return active;
}

void remove_normal_components(const MatrixX3d& normal, Eigen::MatrixXd& M) {
  for (Eigen::Index u = 0; u < normal.rows(); ++u) {
    const Eigen::RowVector3d a = normal.row(u);
    if (a.squaredNorm() > 0) M.row(u) -= M.row(u).dot(a) * a;
  }
}

OffsetPerHeight offset_per_height(const Shell& shell, const Eigen::VectorXd& h) {
  OffsetPerHeight o;
  const int n = shell.base_vertices, k = shell.layers;
  if (n == 0 || h.size() != n) return o;
  for (int l = 1; l <= k; ++l)
    for (int i = 0; i < n; ++i) {
      const double r = (shell.X.row(shell.point_id(l, i)) - shell.X.row(i)).norm() / h[i];
      o.max = std::max(o.max, r * k / l);
      if (l == k) o.mean += r;
    }
  o.mean /= n;
  return o;
}

}  // namespace shellmaps
