#include "core/shell/detached_prisms.h"

namespace shellmaps {

MatrixX12d detached_tet_corners(const TriMesh& mesh, const MatrixX3d& normals, const Eigen::VectorXd& h,
                                int layers, const MatrixX4i& T, const Eigen::VectorXi& prism_id) {
  const int n = mesh.num_vertices();
  MatrixX12d P(T.rows(), 12);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const Eigen::Vector3d nt = normals.row(prism_id[t]).transpose();
    for (int q = 0; q < 4; ++q) {
      const int g = T(t, q);
      const Eigen::Vector3d p = detached_point(mesh, nt, h, layers, g / n, g % n);  // spec §3.1
      P.block<1, 3>(t, 3 * q) = p.transpose();
    }
  }
  return P;
}

}  // namespace shellmaps
