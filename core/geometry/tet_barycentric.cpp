// Barycentric coordinates in one tetrahedron: signed-volume ratios, the inverse edge matrix.
#include "core/geometry/tet_barycentric.h"

#include <cmath>

#include "core/geometry/tet_volume.h"

namespace shellmaps {

bool tet_barycentric(const double c[12], const double p[3], double lambda[4]) {
  const double* q[4] = {c, c + 3, c + 6, c + 9};
  const double v = tet_volume6(q[0], q[1], q[2], q[3]);
  if (v == 0.0 || !std::isfinite(v)) return false;
  for (int j = 0; j < 4; ++j) {
    const double* r[4] = {q[0], q[1], q[2], q[3]};
    r[j] = p;
    lambda[j] = tet_volume6(r[0], r[1], r[2], r[3]) / v;
  }
  return true;
}

bool tet_inverse(const double* c, TetInverse& d) {
  const double a[9] = {c[3] - c[0], c[6] - c[0], c[9] - c[0],    // row x of the edge matrix
                       c[4] - c[1], c[7] - c[1], c[10] - c[1],   // row y
                       c[5] - c[2], c[8] - c[2], c[11] - c[2]};  // row z
  const double det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
                     a[2] * (a[3] * a[7] - a[4] * a[6]);
  double lmax = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const double dx = c[3 * i] - c[3 * j], dy = c[3 * i + 1] - c[3 * j + 1], dz = c[3 * i + 2] - c[3 * j + 2];
      lmax = std::max(lmax, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  if (!(std::abs(det) > 1e-14 * lmax * lmax * lmax)) return false;
  const double id = 1.0 / det;
  d.inv[0] = (a[4] * a[8] - a[5] * a[7]) * id;
  d.inv[1] = (a[2] * a[7] - a[1] * a[8]) * id;
  d.inv[2] = (a[1] * a[5] - a[2] * a[4]) * id;
  d.inv[3] = (a[5] * a[6] - a[3] * a[8]) * id;
  d.inv[4] = (a[0] * a[8] - a[2] * a[6]) * id;
  d.inv[5] = (a[2] * a[3] - a[0] * a[5]) * id;
  d.inv[6] = (a[3] * a[7] - a[4] * a[6]) * id;
  d.inv[7] = (a[1] * a[6] - a[0] * a[7]) * id;
  d.inv[8] = (a[0] * a[4] - a[1] * a[3]) * id;
  d.origin[0] = c[0];
  d.origin[1] = c[1];
  d.origin[2] = c[2];
  return true;
}

MatrixX12d tet_corners(const MatrixX3d& X, const MatrixX4i& T) {
  MatrixX12d c(T.rows(), 12);
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) c(t, 3 * j + k) = X(T(t, j), k);
  return c;
}

}  // namespace shellmaps
