#pragma once
// Face and vertex normals of a triangle mesh (spec §1, §4): unit face normals by the
// right-hand rule, face areas, and the angle-weighted vertex normals of Cohen et al. 1996
// used by the `normal` offset and as the start direction of the distance-gradient offset.
#include "core/base/eigen_types.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Unit normal n_t of every face (m x 3), right-hand rule over (a, b, c). A face of zero
// area gets a zero row. Assumes every index is in range (validate_for_shell).
MatrixX3d face_normals(const TriMesh& mesh);

// Area A_t of every face (m values, squared units of V). Assumes indices in range.
Eigen::VectorXd face_areas(const TriMesh& mesh);

// Angle-weighted vertex normals (n x 3, unit): N_i = normalize(sum_t theta_i^t n_t) over
// the faces t around i, theta_i^t the interior angle of t at i (radians). A vertex that no
// face uses, or whose weighted sum vanishes, gets a zero row. Assumes indices in range.
MatrixX3d angle_weighted_normals(const TriMesh& mesh);

}  // namespace shellmaps
