// The symmetric 3x3 eigendecomposition by cyclic Jacobi (core/geometry/symmetric_eigen_3x3.h).
#include "core/geometry/symmetric_eigen_3x3.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace shellmaps {

void symmetric_eigen_3x3(const Eigen::Matrix3d& A, Eigen::Vector3d& l, Eigen::Matrix3d& Q) {
  // a[i][j] for i <= j, kept symmetric; an off-diagonal entry is rotated to 0 while it exceeds
  // tol (|a_pp| + |a_qq|) (any nonzero one between two zero diagonal entries). Quadratic
  // convergence: 3-5 sweeps.
  constexpr double tol = 1e-16;
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) a[i][j] = a[j][i] = A(i, j);
  Q.setIdentity();
  for (int sweep = 0; sweep < 20; ++sweep) {
    bool rotated = false;
    for (int pair = 0; pair < 3; ++pair) {
      const int p = pair == 2 ? 1 : 0, q = pair == 0 ? 1 : 2, r = 3 - p - q;
      const double apq = a[p][q];
      if (!(std::abs(apq) > tol * (std::abs(a[p][p]) + std::abs(a[q][q])))) continue;
      rotated = true;
      // The symmetric Schur rotation (Golub and Van Loan 8.4.2), t = s / c of at most 45 degrees:
      // t = 2 a_pq sign(tau) / (|tau| + rho), tau = a_qq - a_pp, rho = sqrt(tau^2 + 4 a_pq^2),
      // c = sqrt((|tau| + rho) / (2 rho)).
      const double tau = a[q][q] - a[p][p], rho = std::sqrt(tau * tau + 4 * apq * apq), sum = std::abs(tau) + rho;
      const double t = std::copysign(1.0, tau) * (2 * apq) / sum;
      const double c = std::sqrt(sum / (2 * rho)), s = c * t;
      a[p][p] -= t * apq;
      a[q][q] += t * apq;
      a[p][q] = a[q][p] = 0;
      const double arp = a[r][p], arq = a[r][q];
      a[r][p] = a[p][r] = c * arp - s * arq;
      a[r][q] = a[q][r] = s * arp + c * arq;
      for (int k = 0; k < 3; ++k) {
        const double qp = Q(k, p), qq = Q(k, q);
        Q(k, p) = c * qp - s * qq;
        Q(k, q) = s * qp + c * qq;
      }
    }
    if (!rotated) break;
  }
  int order[3] = {0, 1, 2};  // ascending
  if (a[order[0]][order[0]] > a[order[1]][order[1]]) std::swap(order[0], order[1]);
  if (a[order[1]][order[1]] > a[order[2]][order[2]]) std::swap(order[1], order[2]);
  if (a[order[0]][order[0]] > a[order[1]][order[1]]) std::swap(order[0], order[1]);
  const Eigen::Matrix3d Qc = Q;
  for (int i = 0; i < 3; ++i) {
    l[i] = a[order[i]][order[i]];
    Q.col(i) = Qc.col(order[i]);
  }
}

}  // namespace shellmaps
