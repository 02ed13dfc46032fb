#pragma once
// The detached right prisms of the Poisson offset (spec §3.1): every face moves along its
// own unit normal n_t, so shell vertex (l, i) has one copy per face t around i,
// p_i^t(l) = v_i + (l / k) h_i n_t. Neighbouring prisms no longer meet.
#include <Eigen/Geometry>

#include "core/base/eigen_types.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// p_i^t(l) = v_i + (l / k) h_i n_t (spec §3.1). face_normal: the unit n_t of face t;
// h: absolute heights per base vertex (units of V); 0 <= l <= k.
inline Eigen::Vector3d detached_point(const TriMesh& mesh, const Eigen::Vector3d& face_normal,
                                      const Eigen::VectorXd& h, int layers, int l, int i) {
  return mesh.V.row(i).transpose() + (static_cast<double>(l) / layers) * h[i] * face_normal;
}

// The detached corner positions of every shell tet (T x 12: x, y, z of the tet's 4 corners
// in its point order). T holds global shell-vertex ids l n + i (spec §1), prism_id the face
// of each tet, normals the unit face normals (F x 3). Assumes ids in range.
MatrixX12d detached_tet_corners(const TriMesh& mesh, const MatrixX3d& normals, const Eigen::VectorXd& h,
                                int layers, const MatrixX4i& T, const Eigen::VectorXi& prism_id);

// Signed volume of the tet with corners p0..p3: det[p1-p0, p2-p0, p3-p0] / 6.
inline double tet_signed_volume(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                const Eigen::Vector3d& p3) {
  return (p1 - p0).cross(p2 - p0).dot(p3 - p0) / 6.0;
}

}  // namespace shellmaps
