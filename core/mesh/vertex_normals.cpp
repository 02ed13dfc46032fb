#include "core/mesh/vertex_normals.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace shellmaps {

namespace {

Eigen::Vector3d corner(const TriMesh& mesh, int f, int j) { return mesh.V.row(mesh.F(f, j)).transpose(); }

// Interior angle between u and w (radians); atan2 keeps it accurate near 0 and pi.
double angle_between(const Eigen::Vector3d& u, const Eigen::Vector3d& w) {
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

}  // namespace

MatrixX3d face_normals(const TriMesh& mesh) {
  const int m = mesh.num_faces();
  MatrixX3d N = MatrixX3d::Zero(m, 3);
  for (int f = 0; f < m; ++f) {
    const Eigen::Vector3d a = corner(mesh, f, 0), b = corner(mesh, f, 1), c = corner(mesh, f, 2);
    const Eigen::Vector3d cr = (b - a).cross(c - a);  // spec §1: right-hand rule
    const double len = cr.norm();
    if (len > 0.0) N.row(f) = (cr / len).transpose();
  }
  return N;
}

Eigen::VectorXd face_areas(const TriMesh& mesh) {
  const int m = mesh.num_faces();
  Eigen::VectorXd A(m);
  for (int f = 0; f < m; ++f) {
    const Eigen::Vector3d a = corner(mesh, f, 0), b = corner(mesh, f, 1), c = corner(mesh, f, 2);
    A[f] = 0.5 * (b - a).cross(c - a).norm();
  }
  return A;
}

MatrixX3d angle_weighted_normals(const TriMesh& mesh) {
  const int n = mesh.num_vertices(), m = mesh.num_faces();
  const MatrixX3d FN = face_normals(mesh);
  MatrixX3d N = MatrixX3d::Zero(n, 3);
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < m; ++f) {
    for (int j = 0; j < 3; ++j) {
      const int i = mesh.F(f, j);
      const Eigen::Vector3d p = corner(mesh, f, j);
      const Eigen::Vector3d q = corner(mesh, f, (j + 1) % 3), r = corner(mesh, f, (j + 2) % 3);
      const double theta = angle_between(q - p, r - p);  // spec §4: Cohen et al. angle weight
      N.row(i) += theta * FN.row(f);
      weight[i] += theta;
    }
  }
  for (int i = 0; i < n; ++i) {
    const double len = N.row(i).norm();
    // A sum below 1e-12 of the total angle is cancellation (opposite fans), not a direction.
    if (len > 1e-12 * weight[i] && len > 0.0) N.row(i) /= len; else N.row(i).setZero();
  }
  return N;
}

}  // namespace shellmaps
