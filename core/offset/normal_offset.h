#pragma once
// The `normal` baseline offset of Cohen et al. 1996 (spec §4): every base vertex moves
// along its angle-weighted vertex normal, layer l of k at (l / k) h_i.
#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Layer points of the normal offset: layer_points is k n x 3 with row (l-1) n + i equal to
// v_i + (l / k) h_i N_i for l = 1..k (N_i: angle_weighted_normals). h holds n absolute
// heights > 0 (units of V). Fails (InvalidArgument naming the vertex) when h has the wrong
// size or a non-positive or non-finite entry, when layers < 1, or (InvalidMesh) when a
// vertex has no normal (unused by every face, or its fan's normals cancel).
Status normal_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, MatrixX3d& layer_points);

// The angle-weighted vertex normals N (n x 3) the normal and distance-gradient offsets start
// from. Fails (InvalidMesh naming the vertex) when a vertex has none (unused by every face,
// or its fan's normals cancel).
Status offset_normals(const TriMesh& mesh, MatrixX3d& N);

// The checks on h and layers shared by the offsets: size n, every h_i finite and > 0, k >= 1.
Status check_offset_heights(const TriMesh& mesh, const Eigen::VectorXd& h, int layers);

}  // namespace shellmaps
