#pragma once
// A Moebius strip (not orientable) for the tests of mesh checks, orientation and repair.
#include <cmath>

#include "core/mesh/tri_mesh.h"

namespace shellmaps::test {

// n quads (2n triangles) around a circle of radius 2, the last one glued with a half twist
// (bottom meets top). Vertices 2i ("bottom") and 2i+1 ("top").
inline TriMesh moebius_strip(int n) {
  TriMesh m;
  m.V.resize(2 * n, 3);
  m.F.resize(2 * n, 3);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n, t = a / 2;  // the segment turns by half a turn overall
    const double cx = 2 * std::cos(a), cy = 2 * std::sin(a);
    const double dx = std::cos(t) * std::cos(a), dy = std::cos(t) * std::sin(a), dz = std::sin(t);
    m.V.row(2 * i) << cx - 0.5 * dx, cy - 0.5 * dy, -0.5 * dz;
    m.V.row(2 * i + 1) << cx + 0.5 * dx, cy + 0.5 * dy, 0.5 * dz;
  }
  for (int i = 0; i < n; ++i) {
    const int b0 = 2 * i, t0 = 2 * i + 1;
    const int b1 = i == n - 1 ? 1 : 2 * (i + 1), t1 = i == n - 1 ? 0 : 2 * (i + 1) + 1;
    m.F.row(2 * i) << b0, b1, t1;
    m.F.row(2 * i + 1) << b0, t1, t0;
  }
  return m;
}

}  // namespace shellmaps::test
