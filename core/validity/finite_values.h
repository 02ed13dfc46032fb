#pragma once
// Checks that a shell's numbers are finite before anything is computed from them: one
// NaN point makes every stretch figure NaN, which compares as "no distortion" (spec §6).
#include "core/base/eigen_types.h"
#include "core/base/status.h"

namespace shellmaps {

// The first row of `M` holding a NaN or an infinity, -1 when every entry is finite.
Eigen::Index first_non_finite_row(const Eigen::Ref<const Eigen::MatrixXd>& M);

// Fails (InvalidMesh) naming the first non-finite point ("point 17 is not finite",
// at_vertex) or texture corner row ("tet 3 has a non-finite texture corner", at_face).
Status check_shell_finite(const MatrixX3d& X, const MatrixX12d& texture_corners);

}  // namespace shellmaps
