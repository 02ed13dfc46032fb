#include "core/offset/normal_offset.h"

#include <cmath>
#include <string>

#include "core/mesh/vertex_normals.h"

namespace shellmaps {

Status check_offset_heights(const TriMesh& mesh, const Eigen::VectorXd& h, int layers) {
  const int n = mesh.num_vertices();
  if (layers < 1)
    return Status::Error(StatusCode::InvalidArgument, "layers must be >= 1, got " + std::to_string(layers));
  if (h.size() != n)
    return Status::Error(StatusCode::InvalidArgument, "height field has " + std::to_string(h.size()) +
                                                          " values for " + std::to_string(n) + " vertices");
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(h[i]) || h[i] <= 0.0)
      return Status::Error(StatusCode::InvalidArgument,
                           "height at vertex " + std::to_string(i) + " is " + std::to_string(h[i]) +
                               ", must be finite and > 0")
          .at_vertex(i);
  }
  return Status::Success();
}

Status offset_normals(const TriMesh& mesh, MatrixX3d& N) {
  N = angle_weighted_normals(mesh);
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    if (N.row(i).squaredNorm() == 0.0)
      return Status::Error(StatusCode::InvalidMesh,
                           "vertex " + std::to_string(i) + " has no normal (no face uses it, or its faces cancel)")
          .at_vertex(i);
  }
  return Status::Success();
}

Status normal_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, MatrixX3d& layer_points) {
  Status st = check_offset_heights(mesh, h, layers);
  if (!st.ok()) return st;
  const int n = mesh.num_vertices();
  MatrixX3d N;
  st = offset_normals(mesh, N);
  if (!st.ok()) return st;
  layer_points.resize(static_cast<Eigen::Index>(layers) * n, 3);
  for (int l = 1; l <= layers; ++l) {
    const double frac = static_cast<double>(l) / layers;
    for (int i = 0; i < n; ++i)  // spec §4: v_i + (l/k) h_i N_i
      layer_points.row(static_cast<Eigen::Index>(l - 1) * n + i) = mesh.V.row(i) + frac * h[i] * N.row(i);
  }
  return Status::Success();
}

}  // namespace shellmaps
