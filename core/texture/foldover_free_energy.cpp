// The foldover-free energy density of Garanzha et al. 2021 with its derivatives (spec §10).
#include "core/texture/foldover_free_energy.h"

#include <cmath>

#include <Eigen/LU>

namespace shellmaps {

double regularized_determinant(double d, double eps) {
  const double s = std::sqrt(eps * eps + d * d);
  return d >= 0 ? 0.5 * (d + s) : 0.5 * eps * eps / (s - d);
}

double FoldoverFreeDensity::value(const Eigen::Matrix2d& J) const {
  const double d = J.determinant();
  return ((1 - theta) * J.squaredNorm() + theta * (d * d + 1)) / regularized_determinant(d, eps);
}

double FoldoverFreeDensity::derivatives(const Eigen::Matrix2d& J, Eigen::Vector4d& grad, Eigen::Matrix4d& hess) const {
  const Eigen::Vector4d j(J(0, 0), J(0, 1), J(1, 0), J(1, 1));
  const double d = J.determinant();
  const Eigen::Vector4d c(J(1, 1), -J(1, 0), -J(0, 1), J(0, 0));  // d det / d vec(J)
  Eigen::Matrix4d Hd = Eigen::Matrix4d::Zero();                    // d^2 det / d vec(J)^2
  Hd(0, 3) = Hd(3, 0) = 1;
  Hd(1, 2) = Hd(2, 1) = -1;
  const double s = std::sqrt(eps * eps + d * d);
  const double chi = regularized_determinant(d, eps);
  const double chi1 = chi / s;                       // chi'(d) = (1 + d / s) / 2
  const double chi2 = 0.5 * eps * eps / (s * s * s);  // chi''(d)
  const double N = (1 - theta) * j.squaredNorm() + theta * (d * d + 1);
  const Eigen::Vector4d gN = 2 * (1 - theta) * j + 2 * theta * d * c;
  const Eigen::Matrix4d HN = 2 * (1 - theta) * Eigen::Matrix4d::Identity() + 2 * theta * (c * c.transpose() + d * Hd);
  grad = gN / chi - (N * chi1 / (chi * chi)) * c;
  const Eigen::Matrix4d cross = gN * c.transpose();
  hess = HN / chi - (chi1 / (chi * chi)) * (cross + cross.transpose()) -
         (N / (chi * chi)) * (chi2 * c * c.transpose() + chi1 * Hd) +
         (2 * N * chi1 * chi1 / (chi * chi * chi)) * c * c.transpose();
  return N / chi;
}

}  // namespace shellmaps
