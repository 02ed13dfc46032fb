#include "core/offset/poisson_offset.h"

#include <chrono>
#include <string>
#include <vector>

#include <SuiteSparseQR.hpp>

#include "core/offset/normal_offset.h"
#include "core/solve/cholmod_views.h"
#include "core/solve/sparse_cholesky.h"
#include "core/shell/tet_laplacian.h"
#include "core/base/blas_threads.h"
#include "core/base/stopwatch.h"

namespace shellmaps {

namespace {

// spec §3.4 "paper-lsq": X_U = argmin || A X_U - r ||, A = L[:, U], r = b - L[:, B] f_B, by a
// sparse QR of A (SuiteSparseQR; A^T A is never formed): X = E R^-1 (Q^T r).
Status solve_paper_lsq(const TriMesh& mesh, const ShellSystem& sys, Eigen::MatrixXd& X, PoissonTimings& time,
                       double& rnz) {
  const Eigen::Index n = mesh.num_vertices();
  const Eigen::Index N = sys.M.rows();
  auto t0 = std::chrono::steady_clock::now();
  SparseMatrixL A = sys.M.rightCols(N - n);
  A.makeCompressed();
  Eigen::MatrixXd r = sys.rhs;
  r -= sys.M.leftCols(n) * mesh.V;
  time.assemble += seconds_since(t0);

  cholmod_common cc;
  cholmod_l_start(&cc);
  cc.print = 0;
  Status status;
  t0 = std::chrono::steady_clock::now();
  cholmod_sparse a = cholmod_sparse_view(A, 0);
  SuiteSparseQR_factorization<double>* QR = SuiteSparseQR_factorize<double>(SPQR_ORDERING_DEFAULT, SPQR_DEFAULT_TOL, &a, &cc);
  time.factor = seconds_since(t0);
  if (!QR) {
    status = Status::Error(StatusCode::NumericalFailure, "SPQR factorization failed (status " +
                                                             std::to_string(cc.status) + ")");
  } else {
    rnz = QR->QRnum ? static_cast<double>(cc.SPQR_istat[0]) : 0;  // nnz(R)
    if (QR->rank < static_cast<SuiteSparse_long>(A.cols())) {
      status = Status::Error(StatusCode::NumericalFailure, "paper-lsq system is rank deficient (rank " +
                                                               std::to_string(QR->rank) + " of " +
                                                               std::to_string(A.cols()) + ")");
    } else {
      t0 = std::chrono::steady_clock::now();
      cholmod_dense rv = cholmod_dense_view(r);
      cholmod_dense* y = SuiteSparseQR_qmult<double>(SPQR_QTX, QR, &rv, &cc);
      cholmod_dense* x = y ? SuiteSparseQR_solve<double>(SPQR_RETX_EQUALS_B, QR, y, &cc) : nullptr;
      time.solve = seconds_since(t0);
      if (!x) {
        status = Status::Error(StatusCode::NumericalFailure, "SPQR solve failed (status " +
                                                                 std::to_string(cc.status) + ")");
      } else {
        X = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x->x), A.cols(), 3);
        cholmod_l_free_dense(&x, &cc);
      }
      if (y) cholmod_l_free_dense(&y, &cc);
    }
    SuiteSparseQR_free<double>(&QR, &cc);
  }
  cholmod_l_finish(&cc);
  return status;
}

}  // namespace

Status factor_energy_system(const SparseMatrixL& M, int n, int layers, SparseCholesky& chol, double* analyze_seconds,
                            double* factor_seconds) {
  auto t0 = std::chrono::steady_clock::now();
  Status st;
  if (layers > 1) {
    // Order the base graph once (the layer-1 block has the base mesh's pattern) and keep
    // each vertex's k unknowns together: METIS on n nodes instead of k n.
    std::vector<std::int64_t> base, perm;
    SparseMatrixL B = M.topLeftCorner(n, n);
    B.makeCompressed();
    st = SparseCholesky::metis_ordering(B, SparseCholesky::Triangle::Upper, base);
    if (st.ok()) {
      perm.reserve(static_cast<size_t>(layers) * n);
      for (std::int64_t i : base)
        for (int l = 0; l < layers; ++l) perm.push_back(static_cast<std::int64_t>(l) * n + i);
      st = chol.analyze(M, SparseCholesky::Triangle::Upper, perm);
    }
  } else {
    // One factorization: AMD analyses several times faster than METIS, which more than pays
    // for its extra fill (OpenBLAS, 2 cores: bunny 30k 0.03 + 0.09 s against 0.12 + 0.05 s;
    // Loop x2, 477k vertices, 0.5 + 1.9 s against 2.8 + 1.1 s). Prevention, which factors
    // the same pattern many times, keeps METIS.
    chol.set_ordering(SparseCholesky::Ordering::AMD);
    st = chol.analyze(M, SparseCholesky::Triangle::Upper);
  }
  if (analyze_seconds) *analyze_seconds = seconds_since(t0);
  if (!st.ok()) return st;
  t0 = std::chrono::steady_clock::now();
  st = chol.factorize(M, SparseCholesky::Triangle::Upper);
  if (factor_seconds) *factor_seconds = seconds_since(t0);
  return st;
}

PoissonOffsetResult poisson_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers,
                                   PoissonReading reading, const Progress& progress) {
  PoissonOffsetResult res;
  // One solver thread: CHOLMOD's 4-thread OpenMP regions and OpenBLAS's threads spin beside each
  // other on a small machine (bunny 10k: 0.065 -> 0.045 s, Loop x2 160k: 1.33 -> 1.13 s for the
  // whole plain Poisson shell, 2 cores, loaded), as the prevention loop and the barrier already do.
  const ScopedBlasThreads one_solver_thread(1);
  res.status = check_offset_heights(mesh, h, layers);
  if (!res.status.ok()) return res;
  const Eigen::Index n = mesh.num_vertices();
  progress(0.0, "assembling the Poisson system");
  if (progress.should_abort()) {
    res.status = Status::Error(StatusCode::Aborted, "aborted");
    return res;
  }
  auto t0 = std::chrono::steady_clock::now();
  ShellSystem sys;
  const auto part = reading == PoissonReading::Energy ? ShellLaplacianPart::EnergyUnknowns : ShellLaplacianPart::Full;
  res.status = assemble_shell_laplacian(mesh, h, layers, part, sys);
  res.time.assemble = seconds_since(t0);
  if (!res.status.ok()) return res;
  progress(0.3, "factoring");
  if (progress.should_abort()) {
    res.status = Status::Error(StatusCode::Aborted, "aborted");
    return res;
  }
  Eigen::MatrixXd X;
  if (reading == PoissonReading::Energy) {
    // spec §3.4 "energy": L_UU X_U = b_U - L_UB f_B, factor once, three solves.
    t0 = std::chrono::steady_clock::now();
    SparseCholesky chol;
    res.status = factor_energy_system(sys.M, static_cast<int>(n), layers, chol);
    res.time.factor = seconds_since(t0);
    if (!res.status.ok()) {
      if (res.status.vertex >= 0) {
        const int u = res.status.vertex;
        res.status.message += " (shell vertex (" + std::to_string(u / n + 1) + ", " + std::to_string(u % n) + "))";
        res.status.vertex = static_cast<int>(u % n);
      }
      return res;
    }
    res.factor_nonzeros = chol.factor_nonzeros();
    progress(0.8, "solving");
    t0 = std::chrono::steady_clock::now();
    const Eigen::MatrixXd B = sys.rhs;
    res.status = chol.solve(B, X);
    res.time.solve = seconds_since(t0);
    if (!res.status.ok()) return res;
  } else {
    res.status = solve_paper_lsq(mesh, sys, X, res.time, res.factor_nonzeros);
    if (!res.status.ok()) return res;
  }
  res.layer_points = X;
  if (!res.layer_points.allFinite()) {
    res.status = Status::Error(StatusCode::NumericalFailure, "the Poisson solve produced non-finite positions");
    res.layer_points.resize(0, 3);
    return res;
  }
  progress(1.0, "done");
  return res;
}

}  // namespace shellmaps
