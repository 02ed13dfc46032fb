// The barrier offset driver: checks, valid start, preconditioner, descent (barrier_descent.h).
#include "core/offset/barrier/barrier_offset.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "core/offset/barrier/barrier_descent.h"
#include "core/offset/barrier/barrier_start.h"
#include "core/base/blas_threads.h"
#include "core/base/parallel_for.h"
#include "core/base/stopwatch.h"
#include "core/shell/shell.h"
#include "core/shell/tet_laplacian.h"
#include "core/solve/sparse_cholesky.h"

namespace shellmaps {

namespace {

using Clock = SteadyClock;

}  // namespace

BarrierResult barrier_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, double max_height_ratio,
                             const BarrierOptions& o, const Progress& progress) {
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
    if (!std::isfinite(h[i]) || !(h[i] >= 0)) {
      res.status = Status::Error(StatusCode::InvalidArgument,
                                 "height " + std::to_string(h[i]) + " at vertex " + std::to_string(i) +
                                     " must be finite and >= 0 (0: pinned)")
                       .at_vertex(i);
      return res;
    }
  if (!(max_height_ratio >= 1)) {
    res.status = Status::Error(StatusCode::InvalidArgument, "the maximum height ratio must be >= 1 (got " +
                                                                std::to_string(max_height_ratio) + ")");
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

  // 1. The valid start (core/offset/barrier/barrier_start.h).
  auto t0 = Clock::now();
  barrier_detail::BarrierStart start = barrier_detail::barrier_start(mesh, h, k, o, detect_threads, progress);
  res.seconds_detect += start.seconds_detect;
  if (!start.status.ok()) {
    res.status = start.status;
    return res;
  }
  Shell shell = std::move(start.shell);
  res.start_fraction = start.mean_fraction;
  res.seconds_start = seconds_since(t0) - res.seconds_detect;  // detection is counted in seconds_detect
  if (aborted()) return res;

  // 2. The preconditioner: the Poisson matrix L_UU of the detached prisms (spec §3.3-§3.4) at
  //    the requested heights, factored once (a Sobolev gradient, as in SLIM).
  t0 = Clock::now();
  progress(0.1, "barrier: factoring the Poisson preconditioner");
  SparseCholesky chol;
  if (o.solver == BarrierSolver::Sobolev) {
    ShellSystem sys;
    const Eigen::VectorXd hp = (h.array() > 0).select(h, h.maxCoeff());  // pinned: any height will do
    res.status = assemble_shell_laplacian(mesh, hp, k, ShellLaplacianPart::EnergyUnknowns, sys, threads);
    if (!res.status.ok()) return res;
    res.status = chol.compute(sys.M, SparseCholesky::Triangle::Upper);
    if (!res.status.ok()) return res;
  }
  res.seconds_factor = seconds_since(t0);

  // 3. Descent: the stages (o.energy, then the Stretch refinement), each in rounds
  //    (core/offset/barrier/barrier_descent.h).
  t0 = Clock::now();
  const double detect_before = res.seconds_detect;
  barrier_detail::BarrierDescent descent(mesh, h, k, max_height_ratio, o, threads, detect_threads, chol, shell, res, progress);
  if (!descent.run()) return res;
  res.seconds_descent = seconds_since(t0) - (res.seconds_detect - detect_before);
  res.status = Status::Success();
  progress(1.0, "barrier: done");
  return res;
}

}  // namespace shellmaps
