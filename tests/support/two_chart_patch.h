#pragma once
// A planar unit patch (nx x nx squares, z = 0) whose faces right of x = 0.5 have their UVs
// moved by a rigid motion of the plane (a rotation by `angle` and a shift, optionally after a
// reflection u -> -u): two charts meeting along the seam x = 0.5, related there by exactly
// that motion. With normal offset and h = H the shell map is an isometry of each chart.
#include <cmath>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps::test {

inline Eigen::Vector2d move_uv(const Eigen::Vector2d& p, double angle, const Eigen::Vector2d& shift, bool mirror) {
  const double x = mirror ? -p.x() : p.x();
  return {std::cos(angle) * x - std::sin(angle) * p.y() + shift.x(),
          std::sin(angle) * x + std::cos(angle) * p.y() + shift.y()};
}

inline TriMesh two_chart_patch(int nx, double angle, const Eigen::Vector2d& shift, bool mirror) {
  TriMesh m = make_planar_patch(nx, nx);
  for (int f = 0; f < m.num_faces(); ++f) {
    const double cx = (m.V(m.F(f, 0), 0) + m.V(m.F(f, 1), 0) + m.V(m.F(f, 2), 0)) / 3.0;
    if (cx <= 0.5) continue;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d q = move_uv({m.UV(f, 2 * k), m.UV(f, 2 * k + 1)}, angle, shift, mirror);
      m.UV(f, 2 * k) = q.x();
      m.UV(f, 2 * k + 1) = q.y();
    }
  }
  return m;
}

}  // namespace shellmaps::test
