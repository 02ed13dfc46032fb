#pragma once
// A cylinder of radius 1 of nu x nv squares (each split in two), height 0.5 nv, with u = i / nu
// around it and v = j / nv: the last column's faces use u = 1 where the first column's use
// u = 0, so it is one UV chart meeting itself along one seam (at angle 0), related there by the
// translation by 1 in u.
#include <cmath>

#include "core/mesh/tri_mesh.h"

namespace shellmaps::test {

inline TriMesh cut_cylinder(int nu, int nv) {
  TriMesh m;
  m.V.resize(nu * (nv + 1), 3);
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu;
      m.V.row(j * nu + i) << std::cos(a), std::sin(a), 0.5 * j;
    }
  m.F.resize(2 * nu * nv, 3);
  m.UV.resize(2 * nu * nv, 6);
  int f = 0;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int i1 = (i + 1) % nu;
      const int a = j * nu + i, b = j * nu + i1, c = (j + 1) * nu + i1, d = (j + 1) * nu + i;
      const double u0 = double(i) / nu, u1 = double(i + 1) / nu, v0 = double(j) / nv, v1 = double(j + 1) / nv;
      m.F.row(f) << a, b, c;
      m.UV.row(f++) << u0, v0, u1, v0, u1, v1;
      m.F.row(f) << a, c, d;
      m.UV.row(f++) << u0, v0, u1, v1, u0, v1;
    }
  return m;
}

}  // namespace shellmaps::test
