#pragma once
// The eigendecomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations, to working
// precision (as accurate as Eigen's SelfAdjointEigenSolver, about twice as fast at this size);
// for the per-tet loops that project a 3x3 Hessian (the barrier offset's scaling modes,
// spec §6).
#include <Eigen/Core>

namespace shellmaps {

// A = Q diag(l) Q^T with l ascending and Q orthogonal, from the upper triangle of A (its lower
// one is not read). A must be finite.
void symmetric_eigen_3x3(const Eigen::Matrix3d& A, Eigen::Vector3d& l, Eigen::Matrix3d& Q);

}  // namespace shellmaps
