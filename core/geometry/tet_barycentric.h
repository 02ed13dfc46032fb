#pragma once
// Barycentric coordinates in one tetrahedron (spec §8: a point of the shell is located in a
// tet and mapped by the barycentric combination of its texture corners): by ratios of signed
// volumes, or through the inverse of the tet's edge matrix for many points in the same tet.
// Either orientation: the coordinates do not depend on it.
#include <algorithm>

#include "core/base/eigen_types.h"

namespace shellmaps {

// Barycentric coordinates of p in the tet with corners c (12 doubles: x y z of corners 0..3),
// by ratios of signed volumes (either orientation). Returns false for a flat tet.
bool tet_barycentric(const double c[12], const double p[3], double lambda[4]);

// A tet prepared for many queries: lambda_{1,2,3} = inv (p - origin), lambda_0 = 1 - sum.
struct TetInverse {
  double inv[9];     // inverse of [c1 - c0, c2 - c0, c3 - c0], row-major
  double origin[3];  // c0
};

// The inverse of the tet with corners c; false when it is flat (|det| <= 1e-14 longest edge^3).
bool tet_inverse(const double c[12], TetInverse& d);

// Barycentric coordinates l of p through a TetInverse's inv and origin; returns their minimum.
inline double barycentric_min(const double inv[9], const double origin[3], const double* p, double l[4]) {
  const double x = p[0] - origin[0], y = p[1] - origin[1], z = p[2] - origin[2];
  l[1] = inv[0] * x + inv[1] * y + inv[2] * z;
  l[2] = inv[3] * x + inv[4] * y + inv[5] * z;
  l[3] = inv[6] * x + inv[7] * y + inv[8] * z;
  l[0] = 1.0 - l[1] - l[2] - l[3];
  return std::min(std::min(l[0], l[1]), std::min(l[2], l[3]));
}

// The corners of tets T over points X as a t x 12 array (no index check).
MatrixX12d tet_corners(const MatrixX3d& X, const MatrixX4i& T);

}  // namespace shellmaps
