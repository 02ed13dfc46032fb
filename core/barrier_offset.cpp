// The barrier offset (issue 9): valid start, preconditioned flip-free descent, certification.
#include "core/barrier_offset.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "core/blas_threads.h"
#include "core/detached_prisms.h"
#include "core/extrusion_directions.h"
#include "core/height_ceiling.h"
#include "core/parallel_for.h"
#include "core/shell.h"
#include "core/shell_intersections.h"
#include "core/sparse_cholesky.h"
#include "core/tet_laplacian.h"
#include "core/tet_stretch.h"
#include "core/vertex_normals.h"

namespace shellmaps {

const char* to_string(BarrierEnergy e) {
  switch (e) {
    case BarrierEnergy::ArapInverse: return "arap";
    case BarrierEnergy::SymmetricDirichlet: return "symmetric-dirichlet";
    case BarrierEnergy::Conformal: return "conformal";
    case BarrierEnergy::Stretch: return "stretch";
  }
  return "unknown";
}

bool parse_barrier_energy(const std::string& s, BarrierEnergy& e) {
  for (BarrierEnergy c : {BarrierEnergy::ArapInverse, BarrierEnergy::SymmetricDirichlet, BarrierEnergy::Conformal,
                          BarrierEnergy::Stretch})
    if (s == to_string(c)) {
      e = c;
      return true;
    }
  return false;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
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

Eigen::Matrix3d edge_matrix(const MatrixX3d& X, const MatrixX4i& T, Eigen::Index t) {
  Eigen::Matrix3d Q;
  const Eigen::RowVector3d p0 = X.row(T(t, 0));
  for (int j = 0; j < 3; ++j) Q.col(j) = (X.row(T(t, j + 1)) - p0).transpose();
  return Q;
}

// The energy sum_T |T| sum_i phi(sigma_i(J_T)) with J_T = Q_T P_T^-1 (spec §3.1 reference,
// spec §6 Jacobian), J from the detached right prism of each tet to the shell.
class BarrierProblem {
 public:
  BarrierProblem(const Shell& shell, Density density, int threads)
      : shell_(shell), density_(density), threads_(threads) {}

  // Reference (detached right prisms at target heights ht, spec §3.1).
  Status set_reference(const TriMesh& mesh, const MatrixX3d& fn, const Eigen::VectorXd& ht) {
    const MatrixX12d P = detached_tet_corners(mesh, fn, ht, shell_.layers, shell_.T, shell_.prism_id);
    const Eigen::Index nt = shell_.T.rows();
    pinv_.resize(nt);
    vol_.resize(nt);
    volume_ = 0;
    for (Eigen::Index t = 0; t < nt; ++t) {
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
      for (long long t = s; t < e; ++t) {
        const Eigen::Matrix3d J = edge_matrix(X, shell_.T, t) * pinv_[t];
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Eigen::Vector3d sv = svd.singularValues();
        double sg[3] = {std::max(sv[0], 1e-300), std::max(sv[1], 1e-300), std::max(sv[2], 1e-300)};
        Eigen::Vector3d ds;
        density_.grad(sg, ds.data());
        // dE/dJ = U diag(phi'(sigma)) V^T; dE/dQ = |T| dE/dJ P^-T.
        dq[t] = vol_[t] * (svd.matrixU() * ds.asDiagonal() * svd.matrixV().transpose()) * pinv_[t].transpose();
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
  }


  // Projected Newton (issue 9): the Hessian of the energy over the offset-layer coordinates
  // (3 k n unknowns, row 3 u + c for unknown vertex u = id - n and coordinate c), with every
  // per-tet Hessian made positive semidefinite through the analytic eigensystem of an isotropic
  // energy of the singular values (3 scaling modes u_i v_i^T with eigenvalue phi''(s_i); per pair
  // i < j a twist (u_i v_j^T - u_j v_i^T) / sqrt 2 with (phi'_i + phi'_j) / (s_i + s_j) and a flip
  // (u_i v_j^T + u_j v_i^T) / sqrt 2 with (phi'_i - phi'_j) / (s_i - s_j); negative ones clamped
  // to 0). The sparsity pattern (3x3 blocks of the vertex adjacency of the tets, both
  // triangles) is built once, so the symbolic factorization is reused.
  const SparseMatrixL& hessian_pattern() {
    if (H_.rows() == 0) build_pattern();
    return H_;
  }

  // Fills the gradient G (k n x 3) and the values of H (pattern of hessian_pattern()).
  void newton_system(const MatrixX3d& X, Eigen::MatrixXd& G) {
    if (H_.rows() == 0) build_pattern();
    prepare(X);
    const Eigen::Index nt = shell_.T.rows();
    const int n = shell_.base_vertices;
    G.setZero(static_cast<Eigen::Index>(shell_.layers) * n, 3);
    double* val = H_.valuePtr();
    std::fill(val, val + H_.nonZeros(), 0.0);
    const long long chunk = 8192;
    std::vector<Eigen::Matrix<double, 12, 12>> hl(static_cast<size_t>(std::min<long long>(chunk, nt)));
    std::vector<Eigen::Matrix<double, 12, 1>> gl(hl.size());
    for (long long c0 = 0; c0 < nt; c0 += chunk) {
      const long long c1 = std::min<long long>(nt, c0 + chunk);
      parallel_for_blocks(c1 - c0, 512, threads_, [&](long long, long long s, long long e) {
        for (long long i = s; i < e; ++i) local_system(X, c0 + i, hl[i], gl[i]);
      });
      for (long long t = c0; t < c1; ++t) {
        const Eigen::Matrix<double, 12, 12>& Ht = hl[t - c0];
        const Eigen::Matrix<double, 12, 1>& gt = gl[t - c0];
        for (int a = 0; a < 4; ++a) {
          const int ua = shell_.T(t, a) - n;
          if (ua < 0) continue;
          for (int c = 0; c < 3; ++c) G(ua, c) += gt[3 * a + c];
          for (int b = 0; b < 4; ++b) {
            if (shell_.T(t, b) < n) continue;
            const std::int64_t* o = &off_[static_cast<size_t>(t) * 48 + (a * 4 + b) * 3];
            for (int d = 0; d < 3; ++d)
              for (int c = 0; c < 3; ++c) val[o[d] + c] += Ht(3 * a + c, 3 * b + d);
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

  // Largest a > 0 with every tet positive on [0, a) along X + a dX (per-tet cubic).
  double max_step(const MatrixX3d& X, const MatrixX3d& dX) const {
    const Eigen::Index nt = shell_.T.rows();
    const long long bs = 2048;
    std::vector<double> part((nt + bs - 1) / bs, kInf);
    parallel_for_blocks(nt, bs, threads_, [&](long long b, long long s, long long e) {
      double m = kInf;
      for (long long t = s; t < e; ++t) {
        Eigen::Vector3d A[3], B[3];
        const Eigen::RowVector3d p0 = X.row(shell_.T(t, 0)), d0 = dX.row(shell_.T(t, 0));
        for (int j = 0; j < 3; ++j) {
          A[j] = (X.row(shell_.T(t, j + 1)) - p0).transpose();
          B[j] = (dX.row(shell_.T(t, j + 1)) - d0).transpose();
        }
        double c[4];
        det_cubic(A, B, c);
        m = std::min(m, smallest_positive_cubic_root(c));
      }
      part[b] = m;
    });
    double m = kInf;
    for (double p : part) m = std::min(m, p);
    return m;
  }

 private:
  const Shell& shell_;
  Density density_;
  int threads_;
  std::vector<Eigen::Matrix3d> pinv_;
  std::vector<double> vol_;
  double volume_ = 0;

  // Per-tet gradient and PSD-projected Hessian over its 12 corner coordinates (3 a + c).
  void local_system(const MatrixX3d& X, Eigen::Index t, Eigen::Matrix<double, 12, 12>& H,
                    Eigen::Matrix<double, 12, 1>& g) const {
    const Eigen::Matrix3d& D = pinv_[t];
    Eigen::Matrix<double, 3, 4> B;  // J = sum_a x_a B.col(a)^T
    for (int j = 0; j < 3; ++j) B.col(j + 1) = D.row(j).transpose();
    B.col(0) = -(B.col(1) + B.col(2) + B.col(3));
    const Eigen::Matrix3d J = edge_matrix(X, shell_.T, t) * D;
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sv = svd.singularValues().cwiseMax(1e-300);
    const Eigen::Matrix3d& U = svd.matrixU();
    const Eigen::Matrix3d& V = svd.matrixV();
    double sg[3] = {sv[0], sv[1], sv[2]}, d1[3];
    density_.grad(sg, d1);
    Eigen::Matrix3d Hs;
    density_.hess(sg, Hs);
    const Eigen::Matrix3d GJ = U * Eigen::Vector3d(d1[0], d1[1], d1[2]).asDiagonal() * V.transpose();
    for (int a = 0; a < 4; ++a) g.segment<3>(3 * a) = vol_[t] * (GJ * B.col(a));
    H.setZero();
    auto add_mode = [&](const Eigen::Matrix3d& M, double lambda) {
      if (!(lambda > 0)) return;
      Eigen::Matrix<double, 12, 1> w;
      for (int a = 0; a < 4; ++a) w.segment<3>(3 * a) = M * B.col(a);
      H.noalias() += (vol_[t] * lambda) * (w * w.transpose());
    };
    // Scaling modes: eigenvectors q of the Hessian in s give U diag(q) V^T.
    if (density_.kind == BarrierEnergy::Conformal || density_.kind == BarrierEnergy::Stretch) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Hs);
      for (int m = 0; m < 3; ++m)
        add_mode(U * es.eigenvectors().col(m).asDiagonal() * V.transpose(), es.eigenvalues()[m]);
    } else {
      for (int i = 0; i < 3; ++i) add_mode(U.col(i) * V.col(i).transpose(), Hs(i, i));
    }
    const double r2 = std::sqrt(0.5);
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const Eigen::Matrix3d A = U.col(i) * V.col(j).transpose(), Bm = U.col(j) * V.col(i).transpose();
        add_mode(r2 * (A - Bm), (d1[i] + d1[j]) / (sv[i] + sv[j]));
        const double gap = sv[i] - sv[j];
        const double flip = std::abs(gap) > 1e-7 * (sv[i] + sv[j]) ? (d1[i] - d1[j]) / gap : Hs(i, i) - Hs(i, j);
        add_mode(r2 * (A + Bm), flip);
      }
  }

  void build_pattern() {
    const Eigen::Index nt = shell_.T.rows();
    const int n = shell_.base_vertices;
    const Eigen::Index nu = static_cast<Eigen::Index>(shell_.layers) * n;
    std::vector<std::vector<int>> nb(static_cast<size_t>(nu));
    for (Eigen::Index t = 0; t < nt; ++t)
      for (int a = 0; a < 4; ++a) {
        const int ua = shell_.T(t, a) - n;
        if (ua < 0) continue;
        for (int b = 0; b < 4; ++b) {
          const int ub = shell_.T(t, b) - n;
          if (ub >= 0) nb[ua].push_back(ub);
        }
      }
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
    off_.assign(static_cast<size_t>(nt) * 48, -1);
    for (Eigen::Index t = 0; t < nt; ++t)
      for (int a = 0; a < 4; ++a) {
        const int ua = shell_.T(t, a) - n;
        if (ua < 0) continue;
        for (int b = 0; b < 4; ++b) {
          const int ub = shell_.T(t, b) - n;
          if (ub < 0) continue;
          const auto& v = nb[ub];
          const std::int64_t pos = std::lower_bound(v.begin(), v.end(), ua) - v.begin();
          for (int d = 0; d < 3; ++d)
            off_[static_cast<size_t>(t) * 48 + (a * 4 + b) * 3 + d] = outer[3 * ub + d] + 3 * pos;
        }
      }
  }

  SparseMatrixL H_;
  std::vector<std::int64_t> off_, diag_;
};

// Base vertices of the offending faces (any layer) and `ring` rings around them.
std::vector<char> offending_vertices(const TriMesh& mesh, const ShellIntersections& found, int ring) {
  const int n = mesh.num_vertices();
  std::vector<char> mark(n, 0);
  for (size_t l = 1; l < found.offending_faces.size(); ++l)
    for (int f : found.offending_faces[l])
      for (int j = 0; j < 3; ++j) mark[mesh.F(f, j)] = 1;
  for (int r = 0; r < ring; ++r) {
    std::vector<char> next = mark;
    for (int f = 0; f < mesh.num_faces(); ++f)
      if (mark[mesh.F(f, 0)] || mark[mesh.F(f, 1)] || mark[mesh.F(f, 2)])
        for (int j = 0; j < 3; ++j) next[mesh.F(f, j)] = 1;
    mark.swap(next);
  }
  return mark;
}

}  // namespace

BarrierResult barrier_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, const BarrierOptions& o,
                             const Progress& progress) {
  BarrierResult res;
  const int n = mesh.num_vertices(), k = layers;
  if (k < 1) {
    res.status = Status::Error(StatusCode::InvalidArgument, "layers must be >= 1 (got " + std::to_string(k) + ")");
    return res;
  }
  if (h.size() != n) {
    res.status = Status::Error(StatusCode::InvalidArgument, "the height field has " + std::to_string(h.size()) +
                                                                " values for " + std::to_string(n) + " vertices");
    return res;
  }
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(h[i]) || !(h[i] > 0)) {
      res.status = Status::Error(StatusCode::InvalidArgument,
                                 "height " + std::to_string(h[i]) + " at vertex " + std::to_string(i) +
                                     " must be finite and > 0")
                       .at_vertex(i);
      return res;
    }
  if (!(o.max_height_ratio >= 1)) {
    res.status = Status::Error(StatusCode::InvalidArgument, "the maximum height ratio must be >= 1 (got " +
                                                                std::to_string(o.max_height_ratio) + ")");
    return res;
  }
  const int threads = o.threads > 0 ? o.threads : default_thread_count();
  const ScopedBlasThreads blas(o.blas_threads);
  const int detect_threads = std::min(threads, 2);
  auto aborted = [&]() {
    if (!progress.should_abort()) return false;
    res.status = Status::Error(StatusCode::Aborted, "aborted");
    return true;
  };

  // 1. The valid start: extrusion directions, the largest uniform positive thickness, and
  //    (certify) per-vertex lowering until the exact detection finds nothing (spec §5).
  auto t0 = Clock::now();
  progress(0.0, "barrier: extrusion directions");
  const ExtrusionDirections ed = extrusion_directions(mesh);
  if (!ed.status.ok()) {
    res.status = ed.status;
    return res;
  }
  const UniformThickness ut = max_uniform_thickness(mesh, ed.d, h, k);
  if (!(ut.fraction > 0)) {
    res.status = Status::Error(StatusCode::InvalidMesh, "no positive uniform extrusion thickness was certified");
    return res;
  }
  // The thickest per-vertex start (issue 9): each vertex starts at the root of its own tets,
  // neighbours limited to a thickness ratio, the vertices of non-positive tets lowered until
  // exact orient3d finds every tet positive; then (certify) the vertices of faces the exact
  // detection flags (spec §5) are lowered until it finds nothing.
  Eigen::VectorXd s = thickest_extrusion(mesh, ed.d, h, k, ut.vertex_root * o.start_margin, o.start_ratio,
                                         o.start_lower_factor);
  if (!(s.minCoeff() > 0)) s.setConstant(o.start_margin * ut.fraction);
  Shell shell = extruded_shell(mesh, ed.d, h, k, s);
  if (o.certify) {
    for (int it = 0;; ++it) {
      const auto td = Clock::now();
      ShellIntersections found = detect_shell_intersections(shell, detect_threads);
      res.seconds_detect += seconds_since(td);
      if (!found.status.ok()) {
        res.status = found.status;
        return res;
      }
      if (found.valid()) break;
      if (it >= 40) {
        const int f = !found.offending_faces.empty() && found.offending_faces.size() > 1 &&
                              !found.offending_faces[1].empty()
                          ? found.offending_faces[1].front()
                          : -1;
        res.status = Status::Error(StatusCode::InvalidMesh,
                                   "no valid start shell: face " + std::to_string(f) +
                                       " stays invalid at the lowest thickness (does the base touch itself?)")
                         .at_face(f);
        return res;
      }
      const std::vector<char> mark = offending_vertices(mesh, found, o.ring);
      for (int i = 0; i < n; ++i)
        if (mark[i]) s[i] = it < 20 ? s[i] * o.start_lower_factor : std::min(s[i], ut.fraction) * 0.5;
      shell = extruded_shell(mesh, ed.d, h, k, s);
    }
  }
  res.start_fraction = s.mean();
  res.seconds_start = seconds_since(t0) - res.seconds_detect;  // detection is counted in seconds_detect
  if (aborted()) return res;

  // 2. The preconditioner: the Poisson matrix L_UU of the detached prisms (spec §3.3-§3.4) at
  //    the requested heights, factored once (a Sobolev gradient, as in SLIM).
  t0 = Clock::now();
  progress(0.1, "barrier: factoring the Poisson preconditioner");
  SparseCholesky chol, hchol;
  if (o.solver == BarrierSolver::Sobolev) {
    ShellSystem sys;
    res.status = assemble_shell_laplacian(mesh, h, k, ShellLaplacianPart::EnergyUnknowns, sys, threads);
    if (!res.status.ok()) return res;
    res.status = chol.compute(sys.M, SparseCholesky::Triangle::Upper);
    if (!res.status.ok()) return res;
  }
  res.seconds_factor = seconds_since(t0);

  // 3. Descent: the stages (o.energy, then the Stretch refinement), each in rounds.
  t0 = Clock::now();
  const double detect_before = res.seconds_detect;
  const MatrixX3d fn = face_normals(mesh);
  // The height ceiling (spec §10), a constraint of the descent: see the line search below.
  const Eigen::VectorXd radii = ceiling_radii(h, k, o.max_height_ratio);
  const bool ceiling = radii.array().isFinite().any();
  MatrixX3d active_normal;
  Eigen::VectorXd target = Eigen::VectorXd::Ones(n);
  const Eigen::Index nu = static_cast<Eigen::Index>(k) * n;
  MatrixX3d X = shell.X;  // current (valid) shell points
  std::vector<BarrierEnergy> stages{o.energy};
  if (o.stretch_refinement && o.energy != BarrierEnergy::Stretch) stages.push_back(BarrierEnergy::Stretch);
  // energy_start and energy_end are the last stage's energy per unit reference volume (at the
  // requested heights for the start, at the final targets for the end), also when the
  // iteration budget ends before that stage runs.
  auto last_stage_energy = [&](const Eigen::VectorXd& heights, double& out) -> bool {
    BarrierProblem last(shell, Density{stages.back(), o.inverse_weight}, threads);
    res.status = last.set_reference(mesh, fn, heights);
    if (!res.status.ok()) return false;
    out = last.energy(X) / last.volume();
    return true;
  };
  if (!last_stage_energy(h, res.energy_start)) return res;
  // The exact detection (spec §5) of the shell with points P.
  auto detect_at = [&](const MatrixX3d& P) {
    shell.X = P;
    return detect_shell_intersections(shell, detect_threads);
  };
  int iterations = 0, lowerings = 0;
  bool certified = false, check_each_step = false;
  std::string stop = "iteration limit";
  // One stage: descent rounds of one energy from X, each certified (spec §5), the offending
  // faces' targets lowered between rounds. False when res.status holds an error.
  auto run_stage = [&](BarrierEnergy energy, double tolerance) -> bool {
    const Density density{energy, o.inverse_weight};
    BarrierProblem problem(shell, density, threads);
    res.status = problem.set_reference(mesh, fn, h.cwiseProduct(target));
    if (!res.status.ok()) return false;
    double E = problem.energy(X);
    if (!std::isfinite(E)) {
      res.status = Status::Error(StatusCode::NumericalFailure, "the start shell has a degenerate tet in floating point");
      return false;
    }
    for (int round = 0;; ++round) {
      ++res.rounds;
      res.round_start.push_back(static_cast<int>(res.energy_history.size()));
      res.energy_history.push_back(E / problem.volume());
      std::vector<MatrixX3d> snaps{X};
      bool converged = false;
      // New targets change the reference, so the energy restarts: a new round from X.
      auto retarget = [&]() -> bool {
        res.status = problem.set_reference(mesh, fn, h.cwiseProduct(target));
        if (!res.status.ok()) return false;
        E = problem.energy(X);
        ++res.rounds;
        res.round_start.push_back(static_cast<int>(res.energy_history.size()));
        res.energy_history.push_back(E / problem.volume());
        snaps.assign(1, X);
        return true;
      };
      // Accepts the step to Xn (energy En, length a of the bound amax).
      auto accept = [&](MatrixX3d& Xn, double En, double a, double amax) {
        res.step_history.push_back(a);
        res.step_bound_history.push_back(amax);
        X = std::move(Xn);
        E = En;
        ++iterations;
        res.energy_history.push_back(E / problem.volume());
        if (o.certify) snaps.push_back(X);
        progress(0.15 + 0.8 * std::min(1.0, static_cast<double>(iterations) / o.max_iterations),
                 "barrier: iteration " + std::to_string(iterations));
      };
      while (iterations < o.max_iterations) {
        if (aborted()) return false;
        Eigen::MatrixXd G, D;
        auto tp = Clock::now();
        if (o.solver == BarrierSolver::Newton) {
          problem.newton_system(X, G);
          res.seconds_system += seconds_since(tp);
          tp = Clock::now();
          // A tiny shift keeps the projected (semidefinite) Hessian definite; raised on failure.
          double mu = 1e-8 * std::max(problem.mean_diagonal(), 1e-300);
          // Vertices on their ceiling that the descent pushes outward lose their radial freedom:
          // their gradient's radial part is removed and a stiff radial term pins the step
          // (the reduced Newton step of projected Newton).
          if (ceiling && ceiling_active_set(mesh.V, X.bottomRows(nu), G, radii, active_normal) > 0) {
            remove_normal_components(active_normal, G);
            const double stiff = 1e6 * std::max(problem.mean_diagonal(), 1e-300);
            for (Eigen::Index u = 0; u < nu; ++u)
              if (active_normal.row(u).squaredNorm() > 0) problem.add_to_block(u, active_normal.row(u), stiff);
          }
          problem.add_diagonal(mu);
          if (!hchol.analyzed()) {
            res.status = hchol.analyze(problem.hessian(), SparseCholesky::Triangle::Upper);
            if (!res.status.ok()) return false;
          }
          Eigen::MatrixXd rhs(G.rows() * 3, 1);
          for (Eigen::Index u = 0; u < G.rows(); ++u)
            for (int c = 0; c < 3; ++c) rhs(3 * u + c, 0) = -G(u, c);
          for (int attempt = 0;; ++attempt) {
            res.status = hchol.factorize(problem.hessian(), SparseCholesky::Triangle::Upper);
            if (res.status.ok()) break;
            if (attempt >= 8) return false;
            problem.add_diagonal(99 * mu);
            mu *= 100;
          }
          Eigen::MatrixXd sol;
          res.status = hchol.solve(rhs, sol);
          if (!res.status.ok()) return false;
          D.resize(G.rows(), 3);
          for (Eigen::Index u = 0; u < G.rows(); ++u)
            for (int c = 0; c < 3; ++c) D(u, c) = sol(3 * u + c, 0);
        } else {
          problem.gradient(X, G);
          res.seconds_system += seconds_since(tp);
          tp = Clock::now();
          const bool any_active = ceiling && ceiling_active_set(mesh.V, X.bottomRows(nu), G, radii, active_normal) > 0;
          if (any_active) remove_normal_components(active_normal, G);
          res.status = chol.solve(-0.5 * G, D);  // D = -(2 L_UU)^-1 G: Newton's step for |J - I|^2
          if (!res.status.ok()) return false;
          if (any_active) remove_normal_components(active_normal, D);
        }
        res.seconds_solve += seconds_since(tp);
        tp = Clock::now();
        const double slope = (G.array() * D.array()).sum();
        if (!(slope < 0)) {
          converged = true;
          stop = "converged (no descent direction)";
          break;
        }
        MatrixX3d dX = MatrixX3d::Zero(X.rows(), 3);
        dX.bottomRows(nu) = D;
        double amax = 0, a = 0, En = kInf;
        MatrixX3d Xn;
        // The flip-free bound along dX, then Armijo backtracking from 0.9 of it. Each trial point
        // is projected onto the height ceiling (spec §10); a projected one is accepted only when
        // the straight segment to it is flip-free too (it stays under the ceiling: the balls are
        // convex) and by the Armijo test along it (Bertsekas' projection arc).
        auto line_search = [&](double slope_dx) {
          amax = problem.max_step(X, dX);
          a = std::min(1.0, 0.9 * amax);
          En = kInf;
          for (int bt = 0; bt < 40; ++bt) {
            Xn = X + a * dX;
            double predicted = a * slope_dx;
            if (ceiling) {
              MatrixX3d top = Xn.bottomRows(nu);
              if (clamp_to_ceiling(mesh.V, top, radii) > 0) {
                Xn.bottomRows(nu) = top;
                const MatrixX3d step = Xn - X;
                predicted = (G.array() * step.bottomRows(nu).array()).sum();
                if (!(problem.max_step(X, step) > 1) || !(predicted < 0)) {
                  a *= 0.5;
                  continue;
                }
              }
            }
            En = problem.energy(Xn);
            if (En <= E + 1e-4 * predicted) break;
            a *= 0.5;
            En = kInf;
          }
        };
        line_search(slope);
        res.seconds_line_search += seconds_since(tp);
        if (!std::isfinite(En) || !(En <= E)) {
          converged = true;
          stop = "converged (line search)";
          break;
        }
        if (o.certify && check_each_step) {
          // After a round whose end failed certification, every step is checked (spec §5): the
          // vertices of faces where the stepped offset meets itself or the base are held still
          // (their rows of the step zeroed, the line search redone), up to three times, and
          // their targets lowered. When that does not clear the step, the targets of the
          // offending faces are lowered and the step is recomputed from the same iterate.
          const auto td = Clock::now();
          ++res.checked_steps;
          ShellIntersections f = detect_at(Xn);
          std::vector<char> held(n, 0);
          for (int attempt = 0; f.status.ok() && !f.valid() && attempt < 3; ++attempt) {
            const std::vector<char> mark = offending_vertices(mesh, f, o.ring);
            for (int i = 0; i < n; ++i)
              if (mark[i]) {
                held[i] = 1;
                for (int l = 1; l <= k; ++l) dX.row(static_cast<Eigen::Index>(l) * n + i).setZero();
              }
            const double slope_held = (G.array() * dX.bottomRows(nu).array()).sum();
            if (!(slope_held < 0)) break;
            line_search(slope_held);
            if (!std::isfinite(En) || !(En <= E)) break;
            f = detect_at(Xn);
          }
          res.seconds_detect += seconds_since(td);
          if (!f.status.ok()) {
            res.status = f.status;
            return false;
          }
          const bool cleared = f.valid() && std::isfinite(En) && En <= E;
          if (!cleared) {
            const std::vector<char> mark = offending_vertices(mesh, f, o.ring);
            for (int i = 0; i < n; ++i) held[i] = held[i] || mark[i];
          }
          bool any_held = false;
          for (int i = 0; i < n; ++i)
            if (held[i]) {
              target[i] *= o.lower_factor;
              any_held = true;
            }
          if (!cleared) {
            if (++lowerings > 4 * o.max_rounds) {
              converged = true;
              stop = "lowering limit (last valid iterate)";
              break;
            }
            if (!retarget()) return false;
            continue;
          }
          if (any_held) {  // accept the step, then continue with the lowered targets
            ++res.held_steps;
            accept(Xn, En, a, amax);
            if (!retarget()) return false;
            continue;
          }
        }
        const double drop = E - En;
        accept(Xn, En, a, amax);
        if (drop <= tolerance * (E + drop - density.floor() * problem.volume())) {
          converged = true;
          stop = "converged";
          break;
        }
      }
      if (!converged) stop = "iteration limit";
      if (!o.certify) break;
      // Certification (spec §5): the final iterate, else the last valid one found by bisection
      // over the iterates (iterate 0 is valid), and lower the target of the offending faces.
      const auto td = Clock::now();
      ShellIntersections last = detect_at(snaps.back());
      if (!last.status.ok()) {
        res.status = last.status;
        return false;
      }
      if (last.valid()) {
        res.seconds_detect += seconds_since(td);
        certified = true;
        break;
      }
      check_each_step = true;  // from now on every step is checked (see above)
      int lo = 0, hi = static_cast<int>(snaps.size()) - 1;
      ShellIntersections bad = std::move(last);
      while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        ShellIntersections f = detect_at(snaps[mid]);
        if (f.valid()) lo = mid;
        else {
          hi = mid;
          bad = std::move(f);
        }
      }
      res.seconds_detect += seconds_since(td);
      X = snaps[lo];
      shell.X = X;
      if (round + 1 >= o.max_rounds || iterations >= o.max_iterations) {
        certified = true;  // snaps[0] passed detection (the start or an earlier certified iterate)
        stop = "round limit (last valid iterate)";
        break;
      }
      const std::vector<char> mark = offending_vertices(mesh, bad, o.ring);
      for (int i = 0; i < n; ++i)
        if (mark[i]) target[i] *= o.lower_factor;
      res.status = problem.set_reference(mesh, fn, h.cwiseProduct(target));
      if (!res.status.ok()) return false;
      E = problem.energy(X);
    }
    return true;
  };
  for (size_t stage = 0; stage < stages.size() && (stage == 0 || iterations < o.max_iterations); ++stage) {
    const bool last = stage + 1 == stages.size();
    if (!run_stage(stages[stage], last ? o.tolerance : std::max(o.tolerance, o.warm_tolerance))) return res;
  }
  if (!last_stage_energy(h.cwiseProduct(target), res.energy_end)) return res;
  res.seconds_descent = seconds_since(t0) - (res.seconds_detect - detect_before);
  res.iterations = iterations;
  res.target_fraction = target;
  res.certified = certified || !o.certify;
  res.stop_reason = stop;
  res.layer_points = X.bottomRows(nu);
  res.status = Status::Success();
  progress(1.0, "barrier: done");
  return res;
}

}  // namespace shellmaps
