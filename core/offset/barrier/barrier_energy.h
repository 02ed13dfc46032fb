#pragma once
// The per-tet density of the barrier offset's energy (spec §6 Jacobian J, from the detached
// right prism of spec §3.1): a function of the singular values of J that goes to infinity as
// a tet degenerates, with its gradient and Hessian. Internal to core/offset/barrier/.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "core/base/eigen_types.h"
#include "core/offset/barrier/barrier_options.h"

namespace shellmaps {
namespace barrier_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The per-tet energy as a function of the singular values s of J, with its gradient and
// Hessian in s (a full 3x3 for the conformal energy, diagonal for the separable ones).
struct Density {
  BarrierEnergy kind;
  double w;
  // Stretch: the frozen coefficients of the linearized objective at the current iterate,
  // cA |J|^2 det J / 3 - cB det J (see BarrierProblem::prepare).
  double cA = 0, cB = 0;
  static double phi1(BarrierEnergy kind, double w, double s) {
    if (kind == BarrierEnergy::ArapInverse) return (s - 1) * (s - 1) + w * (1 / s - 1) * (1 / s - 1);
    return s * s + 1 / (s * s);
  }
  static double dphi1(BarrierEnergy kind, double w, double s) {
    if (kind == BarrierEnergy::ArapInverse) return 2 * (s - 1) - 2 * w * (1 / s - 1) / (s * s);
    return 2 * s - 2 / (s * s * s);
  }
  static double d2phi1(BarrierEnergy kind, double w, double s) {
    if (kind == BarrierEnergy::ArapInverse) return 2 + 2 * w * (3 / (s * s * s * s) - 2 / (s * s * s));
    return 2 + 6 / (s * s * s * s);
  }
  static double bar(double w, double s) { return w * (1 / s - 1) * (1 / s - 1); }
  double value(const double* s) const {
    if (kind == BarrierEnergy::Stretch) {  // only the barrier part; the rest is global (energy())
      return bar(w, s[0]) + bar(w, s[1]) + bar(w, s[2]);
    }
    if (kind == BarrierEnergy::Conformal) {
      const double S = s[0] * s[0] + s[1] * s[1] + s[2] * s[2], D = s[0] * s[1] * s[2];
      return S / (3 * std::cbrt(D * D)) + w * (D + 1 / D - 2);
    }
    return phi1(kind, w, s[0]) + phi1(kind, w, s[1]) + phi1(kind, w, s[2]);
  }
  void grad(const double* s, double* g) const {
    if (kind == BarrierEnergy::Stretch) {
      const double S = s[0] * s[0] + s[1] * s[1] + s[2] * s[2], P = s[0] * s[1] * s[2];
      for (int i = 0; i < 3; ++i)
        g[i] = cA / 3 * (2 * s[i] * P + S * P / s[i]) - cB * P / s[i] - 2 * w * (1 / s[i] - 1) / (s[i] * s[i]);
      return;
    }
    if (kind == BarrierEnergy::Conformal) {
      const double S = s[0] * s[0] + s[1] * s[1] + s[2] * s[2], D = s[0] * s[1] * s[2];
      const double c = 1 / std::cbrt(D * D), fp = w * (1 - 1 / (D * D));
      for (int i = 0; i < 3; ++i) g[i] = (2.0 / 3.0) * c * (s[i] - S / (3 * s[i])) + fp * D / s[i];
      return;
    }
    for (int i = 0; i < 3; ++i) g[i] = dphi1(kind, w, s[i]);
  }
  void hess(const double* s, Eigen::Matrix3d& H) const {
    H.setZero();
    if (kind == BarrierEnergy::Stretch) {
      const double S = s[0] * s[0] + s[1] * s[1] + s[2] * s[2], P = s[0] * s[1] * s[2];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          if (i == j) {
            H(i, i) = cA / 3 * 6 * P + 2 * w * (3 / (s[i] * s[i] * s[i] * s[i]) - 2 / (s[i] * s[i] * s[i]));
          } else {
            const double pij = P / (s[i] * s[j]);
            H(i, j) = cA / 3 * (2 * s[i] * P / s[j] + 2 * s[j] * P / s[i] + S * pij) - cB * pij;
          }
        }
      return;
    }
    if (kind == BarrierEnergy::Conformal) {
      const double S = s[0] * s[0] + s[1] * s[1] + s[2] * s[2], D = s[0] * s[1] * s[2];
      const double c = 1 / std::cbrt(D * D), fp = w * (1 - 1 / (D * D)), fpp = 2 * w / (D * D * D);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          double v = -(2 / (3 * s[j])) * (s[i] - S / (3 * s[i])) - 2 * s[j] / (3 * s[i]);
          if (i == j) v += 1 + S / (3 * s[i] * s[i]);
          H(i, j) = (2.0 / 3.0) * c * v + fpp * D * D / (s[i] * s[j]) + (i == j ? 0.0 : fp * D / (s[i] * s[j]));
        }
      return;
    }
    for (int i = 0; i < 3; ++i) H(i, i) = d2phi1(kind, w, s[i]);
  }
  double floor() const {
    return kind == BarrierEnergy::ArapInverse ? 0.0 : kind == BarrierEnergy::SymmetricDirichlet ? 6.0 : 1.0;
  }
};

inline Eigen::Matrix3d edge_matrix(const MatrixX3d& X, const MatrixX4i& T, Eigen::Index t) {
  Eigen::Matrix3d Q;
  const Eigen::RowVector3d p0 = X.row(T(t, 0));
  for (int j = 0; j < 3; ++j) Q.col(j) = (X.row(T(t, j + 1)) - p0).transpose();
  return Q;
}

}  // namespace barrier_detail
}  // namespace shellmaps
