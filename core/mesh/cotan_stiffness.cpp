// Per-face cotangent stiffness matrices (spec §10).
#include "core/mesh/cotan_stiffness.h"

#include <cmath>

#include <Eigen/Geometry>

namespace shellmaps {

std::vector<Eigen::Matrix3d> cotan_face_stiffness(const TriMesh& mesh) {
  std::vector<Eigen::Matrix3d> K(static_cast<size_t>(mesh.num_faces()), Eigen::Matrix3d::Zero());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Matrix3d k = Eigen::Matrix3d::Zero();
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, l = (i + 2) % 3;
      const Eigen::Vector3d e1 = mesh.V.row(mesh.F(f, j)) - mesh.V.row(mesh.F(f, i)),
                            e2 = mesh.V.row(mesh.F(f, l)) - mesh.V.row(mesh.F(f, i));
      const double w = 0.5 * e1.dot(e2) / e1.cross(e2).norm();  // half the cotangent at corner i
      if (!std::isfinite(w)) ok = false;
      k(j, j) += w;
      k(l, l) += w;
      k(j, l) -= w;
      k(l, j) -= w;
    }
    if (ok) K[static_cast<size_t>(f)] = k;
  }
  return K;
}

}  // namespace shellmaps
