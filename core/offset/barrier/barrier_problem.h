#pragma once
// The energy the barrier offset descends (spec §3.1 reference, spec §6 Jacobian), assembled
// over a shell from the per-tet density (core/offset/barrier/barrier_energy.h), with its
// gradient, Hessian and flip-free step bound (BarrierProblem). Internal to the barrier offset
// (core/offset/barrier/barrier_descent.h drives the descent over it).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "core/offset/barrier/barrier_energy.h"
#include "core/offset/barrier/barrier_offset.h"
#include "core/shell/detached_prisms.h"
#include "core/offset/extrusion_directions.h"
#include "core/base/parallel_for.h"
#include "core/shell/shell.h"
#include "core/solve/sparse_cholesky.h"
#include "core/base/status.h"
#include "core/shell/tet_laplacian.h"
#include "core/stretch/tet_stretch.h"
#include "core/mesh/tri_mesh.h"
#include "core/geometry/svd_3x3.h"
#include "core/geometry/symmetric_eigen_3x3.h"

namespace shellmaps {
namespace barrier_detail {

// The energy sum_T |T| sum_i phi(sigma_i(J_T)) with J_T = Q_T P_T^-1 (spec §3.1 reference,
// spec §6 Jacobian), J from the detached right prism of each tet to the shell.
class BarrierProblem {
 public:
  BarrierProblem(const Shell& shell, Density density, int threads)
      : shell_(shell), density_(density), threads_(threads) {}

  // Reference (detached right prisms at target heights ht, spec §3.1). A vertex with ht = 0 is
  // pinned (spec §10): its offset points are fixed at the base point and the tets with its
  // zero vertical edge are left out of the energy and the step bound, as the validity check
  // leaves them out.
  Status set_reference(const TriMesh& mesh, const MatrixX3d& fn, const Eigen::VectorXd& ht) {
    const MatrixX12d P = detached_tet_corners(mesh, fn, ht, shell_.layers, shell_.T, shell_.prism_id);
    const Eigen::Index nt = shell_.T.rows();
    const int n = shell_.base_vertices;
    fixed_.assign(static_cast<size_t>(n), 0);
    for (int i = 0; i < n && i < ht.size(); ++i) fixed_[i] = ht[i] == 0;
    skip_.assign(static_cast<size_t>(nt), 0);
    pinv_.resize(nt);
    vol_.resize(nt);
    volume_ = 0;
    for (Eigen::Index t = 0; t < nt; ++t) {
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
          if (shell_.T(t, a) % n == shell_.T(t, b) % n && fixed_[shell_.T(t, a) % n]) skip_[t] = 1;
      if (skip_[t]) {
        pinv_[t].setZero();
        vol_[t] = 0;
        continue;
      }
      Eigen::Matrix3d M;
      for (int j = 0; j < 3; ++j)
        M.col(j) = (P.block<1, 3>(t, 3 * (j + 1)) - P.block<1, 3>(t, 0)).transpose();
      const double det = M.determinant();
      if (!(det > 0))
        return Status::Error(StatusCode::InvalidMesh, "degenerate detached tet in prism of face " +
                                                          std::to_string(shell_.prism_id[t]))
            .at_face(shell_.prism_id[t]);
      pinv_[t] = M.inverse();
      vol_[t] = det / 6.0;
      volume_ += vol_[t];
    }
    return Status::Success();
  }

  double volume() const { return volume_; }

  // Energy at shell points X; +inf when any tet has det <= 0 (floating point).
  double energy(const MatrixX3d& X, std::pair<double, double>* sums = nullptr) const {
    const Eigen::Index nt = shell_.T.rows();
    const long long bs = 2048;
    const bool stretch = density_.kind == BarrierEnergy::Stretch;
    std::vector<double> part((nt + bs - 1) / bs, 0.0), part_a(part.size(), 0.0), part_b(part.size(), 0.0);
    parallel_for_blocks(nt, bs, threads_, [&](long long b, long long s, long long e) {
      double acc = 0, acc_a = 0, acc_b = 0;
      for (long long t = s; t < e; ++t) {
        if (skip_[t]) continue;
        const Eigen::Matrix3d Q = edge_matrix(X, shell_.T, t);
        if (!(Q.determinant() > 0)) {
          acc = kInf;
          break;
        }
        const Eigen::Matrix3d J = Q * pinv_[t];
        Eigen::Matrix<double, 3, 3, Eigen::RowMajor> Jr = J;
        double g[3];
        singular_values_3x3(Jr.data(), g);
        if (!(g[2] > 0)) {
          acc = kInf;
          break;
        }
        acc += vol_[t] * density_.value(g);
        if (stretch) {
          const double dj = g[0] * g[1] * g[2];
          acc_a += vol_[t] * (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) * dj / 3;
          acc_b += vol_[t] * dj;
        }
      }
      part[b] = acc;
      part_a[b] = acc_a;
      part_b[b] = acc_b;
    });
    double sum = 0, A = 0, B = 0;
    for (size_t b = 0; b < part.size(); ++b) {
      sum += part[b];
      A += part_a[b];
      B += part_b[b];
    }
    if (stretch && std::isfinite(sum)) {
      // Spec §6: L2n^2 = (A / B) (V' / B)^(2/3), A = sum V' |J|^2 det J / 3, B = sum V' det J.
      sum += volume_ * (A / B) * std::cbrt((volume_ / B) * (volume_ / B));
      if (sums) *sums = {A, B};
    }
    return std::isfinite(sum) ? sum : kInf;
  }

  // Stretch: freeze the coefficients of the linearized global term at X (gradient exact,
  // Hessian without the global rank-one terms).
  void prepare(const MatrixX3d& X) {
    if (density_.kind != BarrierEnergy::Stretch) return;
    std::pair<double, double> ab{0, 0};
    energy(X, &ab);
    const double A = ab.first, B = ab.second;
    const double E1 = volume_ * (A / B) * std::cbrt((volume_ / B) * (volume_ / B));
    density_.cA = E1 / A;
    density_.cB = (5.0 / 3.0) * E1 / B;
  }

  // Gradient with respect to the offset-layer points (k n x 3, row id - n).
  void gradient(const MatrixX3d& X, Eigen::MatrixXd& G) {
    prepare(X);
    const Eigen::Index nt = shell_.T.rows();
    const int n = shell_.base_vertices;
    std::vector<Eigen::Matrix3d> dq(nt);
    parallel_for_blocks(nt, 2048, threads_, [&](long long, long long s, long long e) {
      // Two tets' SVDs at a time (svd_3x3_pair, bit-identical to one at a time).
      for (long long t = s; t < e;) {
        long long at[2];
        Eigen::Matrix3d J[2], U[2], V[2];
        Eigen::Vector3d sv[2];
        int k = 0;
        for (; k < 2 && t < e; ++t) {
          if (skip_[t]) {
            dq[t].setZero();
            continue;
          }
          J[k] = edge_matrix(X, shell_.T, t) * pinv_[t];
          at[k++] = t;
        }
        if (k == 2) svd_3x3_pair(J, U, sv, V);
        else if (k == 1) svd_3x3(J[0], U[0], sv[0], V[0]);
        for (int j = 0; j < k; ++j) {
          const long long u = at[j];
          double sg[3] = {std::max(sv[j][0], 1e-300), std::max(sv[j][1], 1e-300), std::max(sv[j][2], 1e-300)};
          Eigen::Vector3d ds;
          density_.grad(sg, ds.data());
          // dE/dJ = U diag(phi'(sigma)) V^T; dE/dQ = |T| dE/dJ P^-T.
          dq[u] = vol_[u] * (U[j] * ds.asDiagonal() * V[j].transpose()) * pinv_[u].transpose();
        }
      }
    });
    G.setZero(static_cast<Eigen::Index>(shell_.layers) * n, 3);
    for (Eigen::Index t = 0; t < nt; ++t) {
      const Eigen::Matrix3d& D = dq[t];
      const Eigen::Vector3d sum = D.rowwise().sum();
      const int g0 = shell_.T(t, 0);
      if (g0 >= n) G.row(g0 - n) -= sum.transpose();
      for (int j = 0; j < 3; ++j) {
        const int g = shell_.T(t, j + 1);
        if (g >= n) G.row(g - n) += D.col(j).transpose();
      }
    }
    zero_fixed(G);
  }

  // Zeroes the rows (k n x 3, row id - n) of the pinned vertices' offset points (spec §10).
  template <class M>
  void zero_fixed(M& D) const {
    const int n = shell_.base_vertices;
    for (Eigen::Index u = 0; u < D.rows(); ++u)
      if (fixed_[static_cast<size_t>(u % n)]) D.row(u).setZero();
  }


  // Projected Newton: the Hessian of the energy over the offset-layer coordinates
  // (3 k n unknowns, row 3 u + c for unknown vertex u = id - n and coordinate c), with every
  // per-tet Hessian made positive semidefinite through the analytic eigensystem of an isotropic
  // energy of the singular values (3 scaling modes u_i v_i^T with eigenvalue phi''(s_i); per pair
  // i < j a twist (u_i v_j^T - u_j v_i^T) / sqrt 2 with (phi'_i + phi'_j) / (s_i + s_j) and a flip
  // (u_i v_j^T + u_j v_i^T) / sqrt 2 with (phi'_i - phi'_j) / (s_i - s_j); negative ones clamped
  // to 0). Stored as the upper triangle (the 3x3 blocks (u, v) with u <= v of the vertex
  // adjacency of the tets, diagonal blocks whole) for Triangle::Upper; the pattern is built
  // once, so the symbolic factorization is reused.
  const SparseMatrixL& hessian_pattern() {
    if (H_.rows() == 0) build_pattern();
    return H_;
  }

  // Fills the gradient G (k n x 3) and the values of H (pattern of hessian_pattern()). The
  // per-tet systems of a chunk of tets are computed in parallel, then added in tet order (the
  // sums do not depend on the thread count).
  void newton_system(const MatrixX3d& X, Eigen::MatrixXd& G) {
    if (H_.rows() == 0) build_pattern();
    prepare(X);
    const Eigen::Index nt = shell_.T.rows();
    const int n = shell_.base_vertices;
    G.setZero(static_cast<Eigen::Index>(shell_.layers) * n, 3);
    double* val = H_.valuePtr();
    std::fill(val, val + H_.nonZeros(), 0.0);
    const long long chunk = 4096;
    std::vector<LocalSystem> loc(static_cast<size_t>(std::min<long long>(chunk, nt)));
    for (long long c0 = 0; c0 < nt; c0 += chunk) {
      const long long c1 = std::min<long long>(nt, c0 + chunk);
      parallel_for_blocks(c1 - c0, 512, threads_, [&](long long, long long s, long long e) {
        // Two tets' SVDs at a time (svd_3x3_pair, bit-identical to one at a time).
        for (long long i = s; i < e;) {
          long long at[2];
          Eigen::Matrix3d J[2], U[2], V[2];
          Eigen::Vector3d sv[2];
          int k = 0;
          for (; k < 2 && i < e; ++i)
            if (local_jacobian(X, c0 + i, loc[i], J[k])) at[k++] = i;
          if (k == 2) svd_3x3_pair(J, U, sv, V);
          else if (k == 1) svd_3x3(J[0], U[0], sv[0], V[0]);
          for (int j = 0; j < k; ++j) local_system(c0 + at[j], U[j], sv[j], V[j], loc[at[j]]);
        }
      });
      for (long long t = c0; t < c1; ++t) {
        const LocalSystem& L = loc[t - c0];
        for (int i = 0; i < L.m; ++i) {
          const int a = L.corner[i], ua = shell_.T(t, a) - n;
          for (int c = 0; c < 3; ++c) G(ua, c) += L.g[3 * i + c];
          for (int j = i; j < L.m; ++j) {
            const int b = L.corner[j], ub = shell_.T(t, b) - n;
            const double* h = L.h[pair_index(i, j)];
            const std::int64_t* o = &off_[static_cast<size_t>(t) * 30 + corner_pair(a, b) * 3];
            if (ua <= ub) {  // block (ua, ub) = H_ab: entry (c, d) at o[d] + c
              for (int d = 0; d < 3; ++d)
                for (int c = 0; c < 3; ++c) val[o[d] + c] += h[c + 3 * d];
            } else {  // block (ub, ua) = H_ab^T
              for (int d = 0; d < 3; ++d)
                for (int c = 0; c < 3; ++c) val[o[d] + c] += h[d + 3 * c];
            }
          }
        }
      }
    }
  }

  // Adds lambda a a^T to the 3x3 diagonal block of unknown u (entry (c, d) of the block sits
  // at diag_[3 u + d] - d + c).
  void add_to_block(Eigen::Index u, const Eigen::RowVector3d& a, double lambda) {
    double* val = H_.valuePtr();
    for (int d = 0; d < 3; ++d)
      for (int c = 0; c < 3; ++c) val[diag_[3 * u + d] - d + c] += lambda * a[c] * a[d];
  }
  // Adds mu to the diagonal of H.
  void add_diagonal(double mu) {
    double* val = H_.valuePtr();
    for (std::int64_t p : diag_) val[p] += mu;
  }
  double mean_diagonal() const {
    const double* val = H_.valuePtr();
    double s = 0;
    for (std::int64_t p : diag_) s += val[p];
    return diag_.empty() ? 0.0 : s / static_cast<double>(diag_.size());
  }
  const SparseMatrixL& hessian() const { return H_; }

  // Largest a > 0 with every tet positive on [0, a) along X + a dX (per-tet cubic), when it is
  // at most `limit`; otherwise some value above limit. A tet whose cubic is certified positive
  // on [0, m] by a lower bound of its terms, m the smallest root found so far (by any block),
  // cannot lower the minimum and is not solved: the result is the same minimum.
  double max_step(const MatrixX3d& X, const MatrixX3d& dX, double limit = kInf) const {
    const Eigen::Index nt = shell_.T.rows();
    const long long bs = 2048;
    std::atomic<double> best{limit < kInf ? std::nextafter(limit, kInf) : kInf};
    parallel_for_blocks(nt, bs, threads_, [&](long long, long long s, long long e) {
      double m = best.load(std::memory_order_relaxed);
      for (long long t = s; t < e; ++t) {
        if (skip_[t]) continue;
        Eigen::Vector3d A[3], B[3];
        const Eigen::RowVector3d p0 = X.row(shell_.T(t, 0)), d0 = dX.row(shell_.T(t, 0));
        for (int j = 0; j < 3; ++j) {
          A[j] = (X.row(shell_.T(t, j + 1)) - p0).transpose();
          B[j] = (dX.row(shell_.T(t, j + 1)) - d0).transpose();
        }
        double c[4];
        det_cubic(A, B, c);
        if (m < kInf) {
          const double m2 = m * m, m3 = m2 * m;
          const double low = c[0] + std::min(c[1], 0.0) * m + std::min(c[2], 0.0) * m2 + std::min(c[3], 0.0) * m3;
          const double size = std::abs(c[0]) + std::abs(c[1]) * m + std::abs(c[2]) * m2 + std::abs(c[3]) * m3;
          if (low > 1e-12 * size) continue;  // positive on [0, m]: its root lies beyond m
        }
        m = std::min(m, smallest_positive_cubic_root(c));
      }
      double cur = best.load(std::memory_order_relaxed);
      while (m < cur && !best.compare_exchange_weak(cur, m, std::memory_order_relaxed)) {
      }
    });
    return best.load();
  }

 private:
  const Shell& shell_;
  Density density_;
  int threads_;
  std::vector<Eigen::Matrix3d> pinv_;
  std::vector<double> vol_;
  double volume_ = 0;
  std::vector<char> fixed_;  // per base vertex: pinned (target height 0, spec §10)
  std::vector<char> skip_;   // per tet: a pinned tet (its zero vertical edge over a fixed vertex)

  // The gradient and PSD-projected Hessian of one tet over its unknown corners: m corners
  // (corner[i], in tet order; offset-layer points that are not pinned), g[3 i + c], and the
  // 3x3 blocks H(corner[i], corner[j]) for i <= j (h[pair_index(i, j)], entry (c, d) at c + 3 d).
  struct LocalSystem {
    int m = 0;
    int corner[4];
    double g[12];
    double h[10][9];
  };
  static int pair_index(int i, int j) { return i * (7 - i) / 2 + j; }  // i <= j < 4: 0..9
  static int corner_pair(int a, int b) { return pair_index(std::min(a, b), std::max(a, b)); }

  // With J = U diag(s) V^T and C = V^T B (J = sum_a x_a B.col(a)^T), a mode M = U E V^T of the
  // energy's Hessian in J moves corner a by M B.col(a) = U (E C.col(a)): the Hessian is
  // sum_m vol lambda_m w_m w_m^T over the modes with lambda_m > 0, assembled as Z Z^T with the
  // columns sqrt(vol lambda_m) w_m, block by block for the unknown corners only.
  // Its unknown corners (L.m, L.corner) and J; false when it has none (or is pinned): nothing
  // to add.
  bool local_jacobian(const MatrixX3d& X, Eigen::Index t, LocalSystem& L, Eigen::Matrix3d& J) const {
    L.m = 0;
    if (skip_[t]) return false;
    const int n = shell_.base_vertices;
    for (int a = 0; a < 4; ++a) {
      const int ua = shell_.T(t, a) - n;
      if (ua >= 0 && !fixed_[ua % n]) L.corner[L.m++] = a;
    }
    if (L.m == 0) return false;
    J = edge_matrix(X, shell_.T, t) * pinv_[t];
    return true;
  }
  // The rest from the SVD J = U diag(sv) V^T.
  void local_system(Eigen::Index t, const Eigen::Matrix3d& U, Eigen::Vector3d sv, const Eigen::Matrix3d& V,
                    LocalSystem& L) const {
    const Eigen::Matrix3d& D = pinv_[t];
    Eigen::Matrix<double, 3, 4> B;  // J = sum_a x_a B.col(a)^T
    for (int j = 0; j < 3; ++j) B.col(j + 1) = D.row(j).transpose();
    B.col(0) = -(B.col(1) + B.col(2) + B.col(3));
    sv = sv.cwiseMax(1e-300);
    double sg[3] = {sv[0], sv[1], sv[2]}, d1[3];
    density_.grad(sg, d1);
    Eigen::Matrix3d Hs;
    density_.hess(sg, Hs);
    const Eigen::Matrix<double, 3, 4> C = V.transpose() * B;
    const double vol = vol_[t];
    for (int i = 0; i < L.m; ++i) {
      const int a = L.corner[i];
      const Eigen::Vector3d ga = vol * (U * Eigen::Vector3d(d1[0] * C(0, a), d1[1] * C(1, a), d1[2] * C(2, a)));
      for (int c = 0; c < 3; ++c) L.g[3 * i + c] = ga[c];
    }
    // Z: rows 3 i + c for the unknown corners, a column per mode.
    Eigen::Matrix<double, 12, 9> Z = Eigen::Matrix<double, 12, 9>::Zero();  // unused modes stay 0
    int modes = 0;
    auto scaling = [&](const Eigen::Vector3d& q, double lambda) {
      if (!(lambda > 0)) return;
      const double w = std::sqrt(vol * lambda);
      for (int i = 0; i < L.m; ++i) {
        const int a = L.corner[i];
        Z.block<3, 1>(3 * i, modes) = U * Eigen::Vector3d(w * q[0] * C(0, a), w * q[1] * C(1, a), w * q[2] * C(2, a));
      }
      ++modes;
    };
    // (u_i v_j^T + sign u_j v_i^T) / sqrt 2 moves corner a by (C(j, a) u_i + sign C(i, a) u_j) / sqrt 2.
    auto pair_mode = [&](int i, int j, double sign, double lambda) {
      if (!(lambda > 0)) return;
      const double w = std::sqrt(0.5 * vol * lambda);
      for (int r = 0; r < L.m; ++r) {
        const int a = L.corner[r];
        Z.block<3, 1>(3 * r, modes) = (w * C(j, a)) * U.col(i) + (sign * w * C(i, a)) * U.col(j);
      }
      ++modes;
    };
    // Scaling modes: eigenvectors q of the Hessian in s give U diag(q) V^T.
    if (density_.kind == BarrierEnergy::Conformal || density_.kind == BarrierEnergy::Stretch) {
      Eigen::Vector3d lambda;
      Eigen::Matrix3d q;
      symmetric_eigen_3x3(Hs, lambda, q);
      for (int m = 0; m < 3; ++m) scaling(q.col(m), lambda[m]);
    } else {
      for (int i = 0; i < 3; ++i) scaling(Eigen::Vector3d::Unit(i), Hs(i, i));
    }
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        pair_mode(i, j, -1.0, (d1[i] + d1[j]) / (sv[i] + sv[j]));  // twist
        const double gap = sv[i] - sv[j];
        pair_mode(i, j, 1.0, std::abs(gap) > 1e-7 * (sv[i] + sv[j]) ? (d1[i] - d1[j]) / gap : Hs(i, i) - Hs(i, j));  // flip
      }
    for (int i = 0; i < L.m; ++i)
      for (int j = i; j < L.m; ++j) {
        Eigen::Map<Eigen::Matrix3d> h(L.h[pair_index(i, j)]);
        h.noalias() = Z.block<3, 9>(3 * i, 0) * Z.block<3, 9>(3 * j, 0).transpose();
      }
  }

  // The upper block pattern: per unknown v, the unknowns u <= v sharing a tet with it; and per
  // tet and corner pair (a, b) (corner_pair) the positions of the 3 columns of their block.
  void build_pattern() {
    const Eigen::Index nt = shell_.T.rows();
    const int n = shell_.base_vertices;
    const Eigen::Index nu = static_cast<Eigen::Index>(shell_.layers) * n;
    std::vector<std::vector<int>> nb(static_cast<size_t>(nu));
    for_each_unknown_pair([&](Eigen::Index, int, int, int ua, int ub) { nb[ub].push_back(ua); });
    std::int64_t nnz = 0;
    for (auto& v : nb) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
      nnz += 9 * static_cast<std::int64_t>(v.size());
    }
    H_ = SparseMatrixL(3 * nu, 3 * nu);
    H_.resizeNonZeros(nnz);
    std::int64_t* outer = H_.outerIndexPtr();
    std::int64_t* inner = H_.innerIndexPtr();
    std::int64_t p = 0;
    diag_.assign(static_cast<size_t>(3 * nu), 0);
    for (Eigen::Index ub = 0; ub < nu; ++ub)
      for (int d = 0; d < 3; ++d) {
        outer[3 * ub + d] = p;
        for (int ua : nb[ub])
          for (int c = 0; c < 3; ++c) {
            if (ua == ub && c == d) diag_[3 * ub + d] = p;
            inner[p++] = 3 * static_cast<std::int64_t>(ua) + c;
          }
      }
    outer[3 * nu] = p;
    std::fill(H_.valuePtr(), H_.valuePtr() + nnz, 0.0);
    off_.assign(static_cast<size_t>(nt) * 30, -1);
    for_each_unknown_pair([&](Eigen::Index t, int a, int b, int ua, int ub) {
      const auto& v = nb[ub];
      const std::int64_t pos = std::lower_bound(v.begin(), v.end(), ua) - v.begin();
      for (int d = 0; d < 3; ++d)
        off_[static_cast<size_t>(t) * 30 + corner_pair(a, b) * 3 + d] = outer[3 * ub + d] + 3 * pos;
    });
  }

  // Calls f(t, a, b, ua, ub) for every pair of corners a, b of tet t that are both unknowns
  // (offset-layer vertices; ua = shell id - n) with ua <= ub, tets and corners in order.
  template <class Fn>
  void for_each_unknown_pair(Fn&& f) const {
    const int n = shell_.base_vertices;
    for (Eigen::Index t = 0; t < shell_.T.rows(); ++t)
      for (int a = 0; a < 4; ++a) {
        const int ua = shell_.T(t, a) - n;
        if (ua < 0) continue;
        for (int b = 0; b < 4; ++b) {
          const int ub = shell_.T(t, b) - n;
          if (ub >= ua) f(t, a, b, ua, ub);
        }
      }
  }

  SparseMatrixL H_;
  std::vector<std::int64_t> off_, diag_;
};

}  // namespace barrier_detail
}  // namespace shellmaps
