#pragma once
// Tetrahedron stretch (spec §6; Zhou et al. 2006): the affine map of each tet from its
// texture corners to its shell corners, J = Q P^-1, its singular values and the
// global raw and normalized L2 and Linf stretch.
#include "core/eigen_types.h"
#include "core/progress.h"

namespace shellmaps {

struct TetStretch {      // per tet
  Eigen::VectorXd l2;    // sqrt((G1^2 + G2^2 + G3^2) / 3)
  Eigen::VectorXd linf;  // G1
  Eigen::VectorXd min_singular;  // G3
  Eigen::VectorXd det_j;         // det J, times the tet's texture orientation
  Eigen::VectorXd shell_volume;    // V(T) >= 0 (absolute)
  Eigen::VectorXd texture_volume;  // V'(T) >= 0 (absolute)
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
TetStretch compute_tet_stretch(const MatrixX3d& X, const MatrixX4i& T, const MatrixX12d& TC,
                               const Eigen::VectorXi& orientation, const Progress& progress = {});

StretchSums stretch_sums(const TetStretch& s);
GlobalStretch finalize_stretch(const StretchSums& sums);

}  // namespace shellmaps
