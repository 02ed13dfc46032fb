#pragma once
// The singular value decomposition of a 3x3 matrix by one-sided Jacobi (Hestenes): plane
// rotations of the columns until they are orthogonal to working precision, the singular values
// their norms. High relative accuracy, and several times faster than Eigen's two-sided
// JacobiSVD at this size; for the per-tet loops that need U and V (the barrier offset's
// gradients and projected Hessians, spec §6 Jacobian).
#include <Eigen/Core>

namespace shellmaps {

// A = U diag(s) V^T with s[0] >= s[1] >= s[2] >= 0 and U, V orthogonal (either may be a
// reflection; det U det V has the sign of det A when A is not singular). A column of U whose
// singular value is 0 is completed to an orthonormal basis. A must be finite.
void svd_3x3(const Eigen::Matrix3d& A, Eigen::Matrix3d& U, Eigen::Vector3d& s, Eigen::Matrix3d& V);

// The same for two matrices at once, bit-identical to two calls: their rotations interleaved,
// the CPU overlaps the two chains of square roots and divisions (~1.8x the throughput).
void svd_3x3_pair(const Eigen::Matrix3d A[2], Eigen::Matrix3d U[2], Eigen::Vector3d s[2], Eigen::Matrix3d V[2]);

}  // namespace shellmaps
