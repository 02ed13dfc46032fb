// The 3x3 SVD by one-sided Jacobi (core/geometry/svd_3x3.h).
#include "core/geometry/svd_3x3.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

namespace shellmaps {

namespace {

// A unit vector orthogonal to the unit vector u.
Eigen::Vector3d orthogonal_unit(const Eigen::Vector3d& u) {
  const Eigen::Vector3d e = std::abs(u[0]) <= std::abs(u[1]) && std::abs(u[0]) <= std::abs(u[2])
                                ? Eigen::Vector3d::UnitX()
                                : (std::abs(u[1]) <= std::abs(u[2]) ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ());
  return u.cross(e).normalized();
}

}  // namespace

void svd_3x3(const Eigen::Matrix3d& A, Eigen::Matrix3d& U, Eigen::Vector3d& s, Eigen::Matrix3d& V) {
  // Columns w_p, w_q of W = A V are rotated (V with them) until w_p . w_q <= tol |w_p| |w_q| for
  // every pair; then W = U diag(s) with orthogonal columns. Quadratic convergence: 3-5 sweeps.
  constexpr double tol = 1e-15;
  // Far from 1 the squared norms would over- or underflow: scale by a power of 2 (exact).
  const double big = A.cwiseAbs().maxCoeff();
  int e = 0;
  if (big > 1e50 || (big < 1e-50 && big > 0)) std::frexp(big, &e);
  Eigen::Matrix3d W = e != 0 ? Eigen::Matrix3d(A.unaryExpr([e](double x) { return std::ldexp(x, -e); })) : A;
  V.setIdentity();
  double n2[3] = {W.col(0).squaredNorm(), W.col(1).squaredNorm(), W.col(2).squaredNorm()};
  for (int sweep = 0; sweep < 20; ++sweep) {
    bool rotated = false;
    for (int pair = 0; pair < 3; ++pair) {
      const int p = pair == 2 ? 1 : 0, q = pair == 0 ? 1 : 2;
      const double a = n2[p], b = n2[q], g = W.col(p).dot(W.col(q));
      if (!(g * g > (tol * tol) * (a * b))) continue;  // also a zero column
      rotated = true;
      // The rotation (c, s) with (c w_p - s w_q) . (s w_p + c w_q) = 0 of at most 45 degrees:
      // t = s / c = 2 g sign(tau) / (|tau| + r) with tau = b - a, r = sqrt(tau^2 + 4 g^2), and
      // c = 1 / sqrt(1 + t^2) = sqrt((|tau| + r) / (2 r)): three long operations on the chain.
      const double tau = b - a, r = std::sqrt(tau * tau + 4 * g * g), sum = std::abs(tau) + r;
      const double t = std::copysign(1.0, tau) * (2 * g) / sum;
      const double c = std::sqrt(sum / (2 * r)), sn = c * t;
      for (int k = 0; k < 3; ++k) {
        const double wp = W(k, p), wq = W(k, q);
        W(k, p) = c * wp - sn * wq;
        W(k, q) = sn * wp + c * wq;
        const double vp = V(k, p), vq = V(k, q);
        V(k, p) = c * vp - sn * vq;
        V(k, q) = sn * vp + c * vq;
      }
      // Recomputed (a - t g, exact in exact arithmetic, cancels for a tiny column).
      n2[p] = W.col(p).squaredNorm();
      n2[q] = W.col(q).squaredNorm();
    }
    if (!rotated) break;
  }
  // Sort the columns by decreasing norm.
  int order[3] = {0, 1, 2};
  if (n2[order[0]] < n2[order[1]]) std::swap(order[0], order[1]);
  if (n2[order[1]] < n2[order[2]]) std::swap(order[1], order[2]);
  if (n2[order[0]] < n2[order[1]]) std::swap(order[0], order[1]);
  const Eigen::Matrix3d Wc = W, Vc = V;
  for (int i = 0; i < 3; ++i) {
    W.col(i) = Wc.col(order[i]);
    V.col(i) = Vc.col(order[i]);
    s[i] = std::sqrt(n2[order[i]]);
  }
  // U: the normalized columns; a zero one completed (cross products keep U orthonormal).
  int rank = 0;
  for (int i = 0; i < 3; ++i)
    if (s[i] > 0) {
      U.col(i) = W.col(i) / s[i];
      rank = i + 1;
    }
  if (rank == 0) U.col(0) = Eigen::Vector3d::UnitX();
  if (rank <= 1) U.col(1) = orthogonal_unit(U.col(0));
  if (rank <= 2) U.col(2) = U.col(0).cross(U.col(1));
  if (e != 0)
    for (int i = 0; i < 3; ++i) s[i] = std::ldexp(s[i], e);
}

}  // namespace shellmaps
