#pragma once
// The Poisson offset of Ye et al. 2007 (spec §3): offset every triangle on its own
// (detached right prisms), split into tets, and stitch the layers 1..k back together by one
// sparse solve of the tetrahedral Poisson system, in either reading of spec §3.4.
#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/solve/sparse_cholesky.h"
#include "core/base/status.h"
#include "core/shell/tet_laplacian.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

enum class PoissonReading {
  Energy,    // spec §3.4 "energy": L_UU X_U = b_U - L_UB f_B (SPD, CHOLMOD supernodal)
  PaperLsq,  // spec §3.4 "paper-lsq": min || L[:,U] X_U - (b - L[:,B] f_B) || (SPQR)
};

struct PoissonTimings {  // seconds
  double assemble = 0, factor = 0, solve = 0;
};

struct PoissonOffsetResult {
  Status status;
  MatrixX3d layer_points;  // k n x 3: row (l - 1) n + i is shell vertex (l, i), l = 1..k
  PoissonTimings time;
  double factor_nonzeros = 0;  // nonzeros of the Cholesky factor (energy) or of R (paper-lsq)
};

// Layer points of the k-layer Poisson offset of `mesh` with absolute per-vertex heights h
// (n values > 0, units of V), base vertices fixed (spec §3.4). Assumes a mesh that passed
// validate_for_shell. Fails with InvalidArgument (bad h or layers, naming the vertex),
// InvalidMesh (degenerate detached tet, naming the face), NumericalFailure (the solver),
// Aborted (progress.aborted()). The matrix is factored once and solved for x, y, z.
PoissonOffsetResult poisson_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers,
                                   PoissonReading reading = PoissonReading::Energy, const Progress& progress = {});

// Analyze and factorize the energy matrix M (upper triangle of L_UU, k n unknowns, from
// assemble_shell_laplacian EnergyUnknowns). For k > 1 the ordering is METIS on the base
// graph (the layer-1 block) with each vertex's k unknowns kept together; for k = 1, AMD
// (cheaper to analyse, for a single factorization). Times in seconds
// go to the optional outputs. Fails as SparseCholesky does (NumericalFailure, column).
Status factor_energy_system(const SparseMatrixL& M, int n, int layers, SparseCholesky& chol,
                            double* analyze_seconds = nullptr, double* factor_seconds = nullptr);

}  // namespace shellmaps
