#include "core/validity/finite_values.h"

#include <string>

namespace shellmaps {

Eigen::Index first_non_finite_row(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    if (!M.row(r).allFinite()) return r;
  return -1;
}

Status check_shell_finite(const MatrixX3d& X, const MatrixX12d& texture_corners) {
  // The common case in one pass over the arrays as they lie (the search below copies them).
  if (X.allFinite() && texture_corners.allFinite()) return Status::Success();
  const Eigen::Index p = first_non_finite_row(X);
  if (p >= 0)
    return Status::Error(StatusCode::InvalidMesh, "point " + std::to_string(p) + " is not finite")
        .at_vertex(static_cast<int>(p));
  const Eigen::Index t = first_non_finite_row(texture_corners);
  if (t >= 0)
    return Status::Error(StatusCode::InvalidMesh, "tet " + std::to_string(t) + " has a non-finite texture corner")
        .at_face(static_cast<int>(t));
  return Status::Success();
}

}  // namespace shellmaps
