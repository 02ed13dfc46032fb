#pragma once
// The tetrahedral cotangent Laplacian and the divergence of the guidance field over the
// detached tets (spec §3.2-§3.3), assembled by global shell-vertex id l n + i:
//   L_ij = sum_T |T| grad phi_i^T . grad phi_j^T,   b_i = sum_T |T| grad phi_i^T (x, y, z).
#include <cstdint>

#include <Eigen/SparseCore>

#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Column-major sparse matrix with 64-bit indices (CHOLMOD's and SPQR's "long" interface).
using SparseMatrixL = Eigen::SparseMatrix<double, Eigen::ColMajor, std::int64_t>;

// Gradients g[0..3] of the barycentric basis functions of the tet with corners p[0..3]
// (units 1/length) and its unsigned volume |T| (length^3). Returns false (g, volume left
// unspecified) when the tet is degenerate (|det| <= 1e-300 or not finite).
bool tet_basis_gradients(const Eigen::Vector3d p[4], Eigen::Vector3d g[4], double& volume);

struct TetLaplacian {
  SparseMatrixL L;  // N x N, both triangles stored
  MatrixX3d b;      // N x 3: b_i = sum_T |T| grad phi_i^T
};

// Reference assembly over arbitrary tets: T (t x 4 point ids < num_points) with corner
// positions P (t x 12, x y z per corner in T's order), by triplets. Fails (InvalidMesh,
// naming the tet in `face`) on a degenerate tet. The fast shell path is assemble_shell_laplacian.
Status assemble_tet_laplacian(const MatrixX4i& T, const MatrixX12d& P, int num_points, TetLaplacian& out);

enum class ShellLaplacianPart {
  Full,            // M = L over all (k+1) n shell vertices (both triangles), rhs = b
  EnergyUnknowns,  // M = upper triangle of L_UU (k n unknowns, layers 1..k), rhs = b_U - L_UB f_B
};

struct ShellSystem {
  SparseMatrixL M;
  MatrixX3d rhs;
};

// L and b of the detached prisms of a k-layer shell (spec §3.1-§3.3: tets of spec §2 over
// p_i^t(l) = v_i + (l/k) h_i n_t), by direct CSC assembly on the shell's precomputed pattern,
// column by column (parallel over base vertices with `threads` threads, 0 = default;
// deterministic: each column is summed by one thread in a fixed order). Unknown ids in
// EnergyUnknowns are (l - 1) n + i; f_B = the base positions (spec §3.4). Assumes a mesh that
// passed validate_for_shell and h > 0; fails (InvalidMesh naming the face) on a degenerate tet.
Status assemble_shell_laplacian(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, ShellLaplacianPart part,
                                ShellSystem& out, int threads = 0);

}  // namespace shellmaps
