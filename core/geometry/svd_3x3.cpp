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

// N decompositions at once, their rotations interleaved (each matrix goes through exactly the
// operations it would alone; a converged one only repeats its checks).
template <int N>
void svd_n(const Eigen::Matrix3d* A, Eigen::Matrix3d* U, Eigen::Vector3d* s, Eigen::Matrix3d* V) {
  // Columns w_p, w_q of W = A V are rotated (V with them) until w_p . w_q <= tol |w_p| |w_q| for
  // every pair; then W = U diag(s) with orthogonal columns. Quadratic convergence: 3-5 sweeps.
  constexpr double tol = 1e-15;
  Eigen::Matrix3d W[N];
  int e[N];
  double n2[N][3];
  for (int k = 0; k < N; ++k) {
    // Far from 1 the squared norms would over- or underflow: scale by a power of 2 (exact).
    const double big = A[k].cwiseAbs().maxCoeff();
    e[k] = 0;
    if (big > 1e50 || (big < 1e-50 && big > 0)) std::frexp(big, &e[k]);
    const int ek = e[k];
    W[k] = ek != 0 ? Eigen::Matrix3d(A[k].unaryExpr([ek](double x) { return std::ldexp(x, -ek); })) : A[k];
    V[k].setIdentity();
    for (int i = 0; i < 3; ++i) n2[k][i] = W[k].col(i).squaredNorm();
  }
  bool rotating[N];
  for (int k = 0; k < N; ++k) rotating[k] = true;
  for (int sweep = 0; sweep < 20; ++sweep) {
    bool any = false;
    for (int k = 0; k < N; ++k) any = any || rotating[k];
    if (!any) break;
    bool rotated[N];
    for (int k = 0; k < N; ++k) rotated[k] = false;
    for (int pair = 0; pair < 3; ++pair) {
      const int p = pair == 2 ? 1 : 0, q = pair == 0 ? 1 : 2;
      for (int k = 0; k < N; ++k) {
        if (!rotating[k]) continue;
        const double a = n2[k][p], b = n2[k][q], g = W[k].col(p).dot(W[k].col(q));
        if (!(g * g > (tol * tol) * (a * b))) continue;  // also a zero column
        rotated[k] = true;
        // The rotation (c, s) with (c w_p - s w_q) . (s w_p + c w_q) = 0 of at most 45 degrees:
        // t = s / c = 2 g sign(tau) / (|tau| + r) with tau = b - a, r = sqrt(tau^2 + 4 g^2), and
        // c = 1 / sqrt(1 + t^2) = sqrt((|tau| + r) / (2 r)): three long operations on the chain.
        const double tau = b - a, r = std::sqrt(tau * tau + 4 * g * g), sum = std::abs(tau) + r;
        const double t = std::copysign(1.0, tau) * (2 * g) / sum;
        const double c = std::sqrt(sum / (2 * r)), sn = c * t;
        for (int i = 0; i < 3; ++i) {
          const double wp = W[k](i, p), wq = W[k](i, q);
          W[k](i, p) = c * wp - sn * wq;
          W[k](i, q) = sn * wp + c * wq;
          const double vp = V[k](i, p), vq = V[k](i, q);
          V[k](i, p) = c * vp - sn * vq;
          V[k](i, q) = sn * vp + c * vq;
        }
        // Recomputed (a - t g, exact in exact arithmetic, cancels for a tiny column).
        n2[k][p] = W[k].col(p).squaredNorm();
        n2[k][q] = W[k].col(q).squaredNorm();
      }
    }
    for (int k = 0; k < N; ++k) rotating[k] = rotating[k] && rotated[k];
  }
  for (int k = 0; k < N; ++k) {
    // Sort the columns by decreasing norm.
    int order[3] = {0, 1, 2};
    if (n2[k][order[0]] < n2[k][order[1]]) std::swap(order[0], order[1]);
    if (n2[k][order[1]] < n2[k][order[2]]) std::swap(order[1], order[2]);
    if (n2[k][order[0]] < n2[k][order[1]]) std::swap(order[0], order[1]);
    const Eigen::Matrix3d Wc = W[k], Vc = V[k];
    for (int i = 0; i < 3; ++i) {
      W[k].col(i) = Wc.col(order[i]);
      V[k].col(i) = Vc.col(order[i]);
      s[k][i] = std::sqrt(n2[k][order[i]]);
    }
    // U: the normalized columns; a zero one completed (cross products keep U orthonormal).
    int rank = 0;
    for (int i = 0; i < 3; ++i)
      if (s[k][i] > 0) {
        U[k].col(i) = W[k].col(i) / s[k][i];
        rank = i + 1;
      }
    if (rank == 0) U[k].col(0) = Eigen::Vector3d::UnitX();
    if (rank <= 1) U[k].col(1) = orthogonal_unit(U[k].col(0));
    if (rank <= 2) U[k].col(2) = U[k].col(0).cross(U[k].col(1));
    if (e[k] != 0)
      for (int i = 0; i < 3; ++i) s[k][i] = std::ldexp(s[k][i], e[k]);
  }
}

}  // namespace

void svd_3x3(const Eigen::Matrix3d& A, Eigen::Matrix3d& U, Eigen::Vector3d& s, Eigen::Matrix3d& V) {
  svd_n<1>(&A, &U, &s, &V);
}

void svd_3x3_pair(const Eigen::Matrix3d A[2], Eigen::Matrix3d U[2], Eigen::Vector3d s[2], Eigen::Matrix3d V[2]) {
  svd_n<2>(A, U, s, V);
}

}  // namespace shellmaps
