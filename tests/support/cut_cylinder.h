#pragma once
// A cylinder of radius 1 of nu x nv squares (each split in two), height 0.5 nv, with u = i / nu
// around it and v = j / nv: the last column's faces use u = 1 where the first column's use
// u = 0, so it is one UV chart meeting itself along one seam (at angle 0), related there by the
// translation by 1 in u.
#include <cmath>

#include "core/mesh/tri_mesh.h"

namespace shellmaps::test {

// The 2 nu nv faces of an nu x nv grid of squares over vertex rows of nu (row j + 1 taken
// mod `rows`, so a torus wraps), with u = i / nu and v = j / nv per corner (1 at the far side).
inline void cut_grid_faces(TriMesh& m, int nu, int nv, int rows) {
  m.F.resize(2 * nu * nv, 3);
  m.UV.resize(2 * nu * nv, 6);
  int f = 0;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int i1 = (i + 1) % nu, j1 = (j + 1) % rows;
      const int a = j * nu + i, b = j * nu + i1, c = j1 * nu + i1, d = j1 * nu + i;
      const double u0 = double(i) / nu, u1 = double(i + 1) / nu, v0 = double(j) / nv, v1 = double(j + 1) / nv;
      m.F.row(f) << a, b, c;
      m.UV.row(f++) << u0, v0, u1, v0, u1, v1;
      m.F.row(f) << a, c, d;
      m.UV.row(f++) << u0, v0, u1, v1, u0, v1;
    }
}

inline TriMesh cut_cylinder(int nu, int nv) {
  TriMesh m;
  m.V.resize(nu * (nv + 1), 3);
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu;
      m.V.row(j * nu + i) << std::cos(a), std::sin(a), 0.5 * j;
    }
  cut_grid_faces(m, nu, nv, nv + 1);
  return m;
}

// A torus (radii 2 and 0.6) of nu x nv squares with the same UVs: one chart meeting itself
// along two seams (translations by 1 in u and in v) that cross at vertex 0.
inline TriMesh cut_torus(int nu, int nv) {
  TriMesh m;
  m.V.resize(nu * nv, 3);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      m.V.row(j * nu + i) << (2 + 0.6 * std::cos(b)) * std::cos(a), (2 + 0.6 * std::cos(b)) * std::sin(a),
          0.6 * std::sin(b);
    }
  cut_grid_faces(m, nu, nv, nv);
  return m;
}

}  // namespace shellmaps::test
