#include "core/mesh/mesh_cleanup.h"

#include <vector>

namespace shellmaps {

Eigen::VectorXi remove_unreferenced_vertices(TriMesh& mesh) {
  const int n = mesh.num_vertices();
  const int m = mesh.num_faces();
  Eigen::VectorXi old_to_new = Eigen::VectorXi::Constant(n, -1);
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      if (v >= 0 && v < n) old_to_new[v] = 0;
    }
  int next = 0;
  for (int v = 0; v < n; ++v)
    if (old_to_new[v] == 0) old_to_new[v] = next++;
  MatrixX3d kept(next, 3);
  for (int v = 0; v < n; ++v)
    if (old_to_new[v] >= 0) kept.row(old_to_new[v]) = mesh.V.row(v);
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      mesh.F(f, k) = (v >= 0 && v < n) ? old_to_new[v] : -1;  // out of range stays out of range
    }
  mesh.V.swap(kept);
  return old_to_new;
}

}  // namespace shellmaps
