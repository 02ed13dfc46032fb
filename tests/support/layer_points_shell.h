#pragma once
// Test helper: the k-layer shell (core/shell/shell.h, texture corners left empty) of a base mesh
// and its offset-layer points (k n x 3, row (l - 1) n + i), tets by the spec §2 split.
#include "core/mesh/tri_mesh.h"
#include "core/shell/prism_split.h"
#include "core/shell/shell.h"

namespace shellmaps {

inline Shell layer_points_shell(const TriMesh& mesh, const MatrixX3d& layer_points, int k) {
  Shell s;
  const int n = mesh.num_vertices();
  s.base_vertices = n;
  s.base_faces = mesh.num_faces();
  s.layers = k;
  s.X.resize(static_cast<Eigen::Index>(k + 1) * n, 3);
  s.X.topRows(n) = mesh.V;
  s.X.bottomRows(static_cast<Eigen::Index>(k) * n) = layer_points;
  s.T = split_prisms(mesh.F, n, k, &s.prism_id, &s.layer);
  return s;
}

}  // namespace shellmaps
