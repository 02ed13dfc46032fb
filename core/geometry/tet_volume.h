#pragma once
// The signed volume of a tetrahedron (spec §6: V(T) = |det Q| / 6 of the edge matrix Q) and the
// 3x3 determinant it is, in plain doubles, inline for the per-tet loops (tet stretch, point
// location, texture optimization) that call it millions of times.

namespace shellmaps {

// det of the row-major 3x3 m, by cofactors along its first row.
inline double det3(const double m[9]) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
         m[2] * (m[3] * m[7] - m[4] * m[6]);
}

// Six times the signed volume of the tet (a, b, c, d): det of the rows b - a, c - a, d - a;
// positive when d lies on the side of the plane (a, b, c) its right-hand normal points to.
inline double tet_volume6(const double* a, const double* b, const double* c, const double* d) {
  const double e[9] = {b[0] - a[0], b[1] - a[1], b[2] - a[2], c[0] - a[0], c[1] - a[1],
                       c[2] - a[2], d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return det3(e);
}

}  // namespace shellmaps
