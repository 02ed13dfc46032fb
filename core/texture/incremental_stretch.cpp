#include "core/texture/incremental_stretch.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/tet_volume.h"

namespace shellmaps {

TetTerm tet_term(const double* p, const double* Q, double volume) {
  double P[9];  // row-major, columns p2-p1, p3-p1, p4-p1
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) P[3 * r + c] = p[3 * (c + 1) + r] - p[r];
  // Adjugate (transposed cofactors) of P: P^-1 = adj(P) / det P.
  double A[9];
  A[0] = P[4] * P[8] - P[5] * P[7];
  A[1] = P[2] * P[7] - P[1] * P[8];
  A[2] = P[1] * P[5] - P[2] * P[4];
  A[3] = P[5] * P[6] - P[3] * P[8];
  A[4] = P[0] * P[8] - P[2] * P[6];
  A[5] = P[2] * P[3] - P[0] * P[5];
  A[6] = P[3] * P[7] - P[4] * P[6];
  A[7] = P[1] * P[6] - P[0] * P[7];
  A[8] = P[0] * P[4] - P[1] * P[3];
  TetTerm t;
  t.det_p = P[0] * A[0] + P[1] * A[3] + P[2] * A[6];
  t.c3 = std::abs(t.det_p) / 6.0;
  if (t.det_p == 0 || !std::isfinite(t.det_p)) return t;  // degenerate texture tet: L2 = +inf (spec §6)
  double fro2 = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const double j = Q[3 * r + 0] * A[c] + Q[3 * r + 1] * A[3 + c] + Q[3 * r + 2] * A[6 + c];
      fro2 += j * j;
    }
  fro2 /= t.det_p * t.det_p;  // J = Q adj(P) / det P
  t.c1 = fro2 / 3.0 * volume;  // spec §6: L2(T)^2 = ||J||_F^2 / 3, times V(T)
  return t;
}

double l2n_of_sums(double s1, double s2, double s3) {
  if (!(s2 > 0) || !std::isfinite(s1)) return std::numeric_limits<double>::infinity();
  return std::sqrt(s1 / s2) * std::cbrt(s3 / s2);
}

IncrementalStretch::IncrementalStretch(const Shell& shell, MatrixX12d& TC, const Eigen::VectorXi& orient)
    : TC_(TC), orient_(orient) {
  const int nt = shell.num_tets();
  Q_.resize(nt);
  vol_.resize(nt);
  for (int t = 0; t < nt; ++t) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Q_[t][3 * r + c] = shell.X(shell.T(t, c + 1), r) - shell.X(shell.T(t, 0), r);
    vol_[t] = std::abs(det3(Q_[t].data())) / 6.0;  // V(T)
  }
  term_.resize(nt);
  recompute();
}

void IncrementalStretch::recompute() {
  s1_ = s2_ = s3_ = 0;
  for (int t = 0; t < static_cast<int>(term_.size()); ++t) {
    term_[t] = tet_term(&TC_(t, 0), Q_[t].data(), vol_[t]);
    s1_ += term_[t].c1;
    s2_ += vol_[t];
    s3_ += term_[t].c3;
  }
}

double IncrementalStretch::local_l2(const std::vector<TetCorner>& corners) const {
  double a = 0, b = 0;
  for (const TetCorner& c : corners) {
    a += term_[c.tet].c1;
    b += vol_[c.tet];
  }
  return b > 0 ? std::sqrt(a / b) : 0.0;
}

double IncrementalStretch::flip_free_bound(const std::vector<TetCorner>& corners, double u0, double v0, double du,
                                           double dv, double tmax) const {
  for (const TetCorner& c : corners) {
    if (!good(c.tet, term_[c.tet].det_p)) continue;
    double p[12];
    std::copy(&TC_(c.tet, 0), &TC_(c.tet, 0) + 12, p);
    p[3 * c.q] = u0 + du;
    p[3 * c.q + 1] = v0 + dv;
    const double slope = orient_[c.tet] * (tet_term(p, Q_[c.tet].data(), vol_[c.tet]).det_p - term_[c.tet].det_p);
    if (slope < 0) tmax = std::min(tmax, orient_[c.tet] * term_[c.tet].det_p / -slope);
  }
  return tmax;
}

double IncrementalStretch::evaluate(const std::vector<TetCorner>& corners, double u, double v) {
  double a1 = 0, a3 = 0;
  trial_.resize(corners.size());
  for (size_t j = 0; j < corners.size(); ++j) {
    const TetCorner& c = corners[j];
    double p[12];
    std::copy(&TC_(c.tet, 0), &TC_(c.tet, 0) + 12, p);
    p[3 * c.q] = u;
    p[3 * c.q + 1] = v;
    trial_[j] = tet_term(p, Q_[c.tet].data(), vol_[c.tet]);
    if (good(c.tet, term_[c.tet].det_p) && !good(c.tet, trial_[j].det_p)) return std::numeric_limits<double>::infinity();
    a1 += trial_[j].c1 - term_[c.tet].c1;
    a3 += trial_[j].c3 - term_[c.tet].c3;
  }
  d1_ = a1;
  d3_ = a3;
  return l2n_of_sums(s1_ + a1, s2_, s3_ + a3);
}

void IncrementalStretch::accept(const std::vector<TetCorner>& corners, double u, double v) {
  for (size_t j = 0; j < corners.size(); ++j) {
    const TetCorner& c = corners[j];
    term_[c.tet] = trial_[j];
    TC_(c.tet, 3 * c.q) = u;
    TC_(c.tet, 3 * c.q + 1) = v;
  }
  s1_ += d1_;
  s3_ += d3_;
}

}  // namespace shellmaps
