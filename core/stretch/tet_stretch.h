#pragma once
// Tetrahedron stretch (spec §6; Zhou et al. 2006): the affine map of each tet from its
// texture corners to its shell corners, J = Q P^-1, its singular values and the
// global raw and normalized L2 and Linf stretch.
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/progress.h"

namespace shellmaps {

struct TetStretch {      // per tet
  Eigen::VectorXd l2;    // sqrt((G1^2 + G2^2 + G3^2) / 3)
  Eigen::VectorXd linf;  // G1
  Eigen::VectorXd min_singular;  // G3
  Eigen::VectorXd det_j;         // det J, times the tet's texture orientation
  Eigen::VectorXd shell_volume;    // V(T) >= 0 (absolute)
  Eigen::VectorXd texture_volume;  // V'(T) >= 0 (absolute)
  std::vector<char> pinned;  // per tet (Shell overload; empty when none): a pinned tet (spec §10),
                             // zero in both spaces, its values 0 (det J NaN), left out of the sums
  bool aborted = false;  // progress.aborted() returned true; the arrays are incomplete
};

// Sums that reduce across processes (MPI) before finalizing.
struct StretchSums {
  double l2sq_v = 0;   // sum L2(T)^2 V(T)
  double v = 0;        // sum V(T)
  double v_tex = 0;    // sum V'(T)
  double linf_max = 0; // max Linf(T)
  long long inverted = 0;  // tets with det J <= 0
  long long tets = 0;
};

struct GlobalStretch {
  double l2_raw = 0, l2 = 0;      // L2(M), L2n(M)
  double linf_raw = 0, linf = 0;  // max G1, and normalized by the same factor
  long long inverted = 0, tets = 0;
};

// Per-tet stretch of the tets T over shell points X with texture corners TC (t x 12);
// orientation (+1/-1 per tet, or empty) says which sign of det J is not inverted.
// Singular values by a closed form on J^T J with a Jacobi fallback where the closed
// form is ill-conditioned (~1e-13 relative). A tet with a degenerate texture tet
// (det P == 0) gets L2 = Linf = +inf, G3 = 0, det J = 0 (so it counts as inverted).
// threads = 0: default_thread_count() (core/base/parallel_for.h); results do not depend on it.
// Indices are not checked: T must index rows of X, and TC must have T.rows() rows.
TetStretch compute_tet_stretch(const MatrixX3d& X, const MatrixX4i& T, const MatrixX12d& TC,
                               const Eigen::VectorXi& orientation, const Progress& progress = {},
                               int threads = 0);

// The same for a Shell (its X, T, texture_corners, texture_orientation).
struct Shell;
TetStretch compute_tet_stretch(const Shell& shell, const Progress& progress = {}, int threads = 0);

// Singular values G1 >= G2 >= G3 >= 0 of a 3x3 matrix (row-major m[9]), the method used
// per tet above; exposed for tests and for other per-tet measures.
void singular_values_3x3(const double m[9], double g[3]);

// The sums of spec §6 over all tets, accumulated in fixed blocks combined in block order
// (bit-identical whatever the thread count). Combine sums of several parts with
// combine_stretch_sums (sums add, linf_max takes the max).
StretchSums stretch_sums(const TetStretch& s, int threads = 0);
StretchSums combine_stretch_sums(const StretchSums& a, const StretchSums& b);

// L2(M) = sqrt(sum L2^2 V / sum V), L2n = L2(M) (sum V' / sum V)^(1/3) (spec §6), Linf raw
// (max G1) and normalized by the same factor. Zero tets or zero total volume: all 0.
GlobalStretch finalize_stretch(const StretchSums& sums);

// The global stretch of a whole shell: finalize_stretch(stretch_sums(compute_tet_stretch(shell))).
GlobalStretch global_stretch(const Shell& shell, int threads = 0);

}  // namespace shellmaps
