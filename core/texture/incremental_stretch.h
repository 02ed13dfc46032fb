#pragma once
// The global normalized L2 stretch of spec §6, L2n(M) = sqrt(sum L2^2 V / sum V) (sum V' / sum V)^(1/3),
// kept up to date while single texture vertices move (spec §7): per tet its share of the sums
// from the fixed shell edges Q and the texture corners P, a move's exact deltas over the tets
// it touches, and the flip-free bound along a direction (det P is affine in one corner).
// Used by core/texture/texture_optimizer.h.
#include <array>
#include <limits>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/shell/shell.h"
#include "core/texture/texture_vertices.h"

namespace shellmaps {

// One tet's share of the sums: c1 = L2(T)^2 V(T) with L2^2 = ||Q P^-1||_F^2 / 3, c3 = V'(T) =
// |det P| / 6, and det P itself (c1 = +inf for a flat texture tet).
struct TetTerm {
  double c1 = std::numeric_limits<double>::infinity(), c3 = 0, det_p = 0;
};

// The term of the tet with texture corners p (4 x (u, v, w)), shell edge matrix Q (row-major,
// columns q2-q1, q3-q1, q4-q1) and shell volume V(T).
TetTerm tet_term(const double* p, const double* Q, double volume);

// L2n from the sums s1 = sum L2^2 V, s2 = sum V, s3 = sum V' (+inf when s2 <= 0 or s1 is not finite).
double l2n_of_sums(double s1, double s2, double s3);

class IncrementalStretch {
 public:
  // Over the tets of `shell` with texture corners TC (t x 12, moved in place by accept) and
  // texture orientations orient (t values, +-1). Computes the sums from scratch.
  IncrementalStretch(const Shell& shell, MatrixX12d& TC, const Eigen::VectorXi& orient);

  void recompute();  // exact sums from scratch (removes incremental rounding drift)
  double l2n() const { return l2n_of_sums(s1_, s2_, s3_); }
  // The local L2 stretch at a texture vertex: sqrt(sum c1 / sum V) over its corners' tets (0 when no volume).
  double local_l2(const std::vector<TetCorner>& corners) const;
  // The largest t <= tmax such that moving the corners from (u0, v0) along (du, dv) by [0, t)
  // inverts no texture tet that is not inverted now.
  double flip_free_bound(const std::vector<TetCorner>& corners, double u0, double v0, double du, double dv,
                         double tmax) const;
  // L2n after moving the corners to (u, v), +inf when a tet that was not inverted becomes
  // inverted; keeps the move's terms for accept.
  double evaluate(const std::vector<TetCorner>& corners, double u, double v);
  // Makes the move last evaluated at (u, v) for these corners: terms, sums and TC.
  void accept(const std::vector<TetCorner>& corners, double u, double v);

 private:
  bool good(int t, double det_p) const { return orient_[t] * det_p > 0; }

  MatrixX12d& TC_;
  const Eigen::VectorXi& orient_;
  std::vector<std::array<double, 9>> Q_;  // fixed shell edge matrices
  std::vector<double> vol_;               // V(T)
  std::vector<TetTerm> term_, trial_;
  double s1_ = 0, s2_ = 0, s3_ = 0, d1_ = 0, d3_ = 0;
};

}  // namespace shellmaps
