#pragma once
// Plain-array types shared by the whole core: row-major so that rows are
// contiguous (one vertex, one face, one tet) and convert to VTK arrays by copy.
// Spec §1 (objects): V n x 3, F m x 3, shell tets T x 4 are these types.
#include <Eigen/Core>

namespace shellmaps {

template <typename T, int C>
using RowMatrix = Eigen::Matrix<T, Eigen::Dynamic, C, (C == 1 ? Eigen::ColMajor : Eigen::RowMajor)>;

using MatrixX3d = RowMatrix<double, 3>;   // positions, n x 3
using MatrixX3i = RowMatrix<int, 3>;      // triangles, m x 3
using MatrixX4i = RowMatrix<int, 4>;      // tetrahedra, t x 4
using MatrixX6d = RowMatrix<double, 6>;   // per-corner UVs of a triangle: u0 v0 u1 v1 u2 v2
using MatrixX12d = RowMatrix<double, 12>; // per-corner (u, v, w) of a tet's 4 corners

}  // namespace shellmaps
