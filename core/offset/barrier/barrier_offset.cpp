// The barrier offset driver: checks, valid start, preconditioner, descent (barrier_descent.h).
#include "core/offset/barrier/barrier_offset.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "core/offset/barrier/barrier_descent.h"
#include "core/offset/barrier/barrier_problem.h"
#include "core/offset/barrier/barrier_start.h"
#include "core/offset/extrusion_directions.h"
#include "core/shell/height_ceiling.h"
#include "core/mesh/vertex_normals.h"
#include "core/base/blas_threads.h"
#include "core/base/parallel_for.h"
#include "core/base/stopwatch.h"
#include "core/shell/shell.h"
#include "core/shell/tet_laplacian.h"
#include "core/solve/sparse_cholesky.h"

namespace shellmaps {

namespace {

using Clock = SteadyClock;

// The checks of both entry points; false with res.status set on bad input.
bool check_input(const TriMesh& mesh, const Eigen::VectorXd& h, int k, double max_height_ratio, BarrierResult& res) {
  const int n = mesh.num_vertices();
  if (k < 1) {
    res.status = Status::Error(StatusCode::InvalidArgument, "layers must be >= 1 (got " + std::to_string(k) + ")");
    return false;
  }
  if (h.size() != n) {
    res.status = Status::Error(StatusCode::InvalidArgument, "the height field has " + std::to_string(h.size()) +
                                                                " values for " + std::to_string(n) + " vertices");
    return false;
  }
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(h[i]) || !(h[i] >= 0)) {
      res.status = Status::Error(StatusCode::InvalidArgument,
                                 "height " + std::to_string(h[i]) + " at vertex " + std::to_string(i) +
                                     " must be finite and >= 0 (0: pinned)")
                       .at_vertex(i);
      return false;
    }
  if (!(max_height_ratio >= 1)) {
    res.status = Status::Error(StatusCode::InvalidArgument, "the maximum height ratio must be >= 1 (got " +
                                                                std::to_string(max_height_ratio) + ")");
    return false;
  }
  return true;
}

// The given start as a shell: k n points, within the ceiling (a relative 1e-9 for rounding),
// pinned points at their base points, every tet positive by exact orient3d.
Status given_start(const TriMesh& mesh, const Eigen::VectorXd& h, int k, double max_height_ratio,
                   const MatrixX3d& points, Shell& shell) {
  const int n = mesh.num_vertices();
  if (points.rows() != static_cast<Eigen::Index>(k) * n)
    return Status::Error(StatusCode::InvalidArgument, "the start has " + std::to_string(points.rows()) +
                                                          " offset points for " + std::to_string(k * n));
  const Eigen::VectorXd radii = ceiling_radii(h, k, max_height_ratio);
  for (Eigen::Index u = 0; u < points.rows(); ++u) {
    const double r = (points.row(u) - mesh.V.row(u % n)).norm();
    if (!(r <= radii[u] * (1 + 1e-9)))
      return Status::Error(StatusCode::InvalidArgument,
                           "the start point of base vertex " + std::to_string(u % n) + " in layer " +
                               std::to_string(u / n + 1) + " is beyond its height ceiling")
          .at_vertex(static_cast<int>(u % n));
  }
  shell = extruded_shell(mesh, MatrixX3d::Zero(n, 3), h, k, Eigen::VectorXd::Zero(n));
  shell.X.bottomRows(points.rows()) = points;
  const std::vector<int> bad = nonpositive_tets(shell);
  if (!bad.empty())
    return Status::Error(StatusCode::InvalidArgument, "the start has a tet that is not positive (prism of face " +
                                                          std::to_string(shell.prism_id[bad.front()]) + ")")
        .at_face(shell.prism_id[bad.front()]);
  return Status::Success();
}

// Both entry points: the start (thin extrusion, or `given`), the preconditioner, the descent.
BarrierResult run_barrier(const TriMesh& mesh, const Eigen::VectorXd& h, int k, double max_height_ratio,
                          const MatrixX3d* given, const BarrierOptions& o, const Progress& progress) {
  BarrierResult res;
  if (!check_input(mesh, h, k, max_height_ratio, res)) return res;
  const int threads = o.threads > 0 ? o.threads : default_thread_count();
  const ScopedBlasThreads blas(o.blas_threads);
  const int detect_threads = std::min(threads, 2);
  auto aborted = [&]() {
    if (!progress.should_abort()) return false;
    res.status = Status::Error(StatusCode::Aborted, "aborted");
    return true;
  };

  // 1. The valid start (core/offset/barrier/barrier_start.h). With a given one, the one of the two
  //    where the last stage's energy at the requested heights is lower (the thin start compared
  //    before its detection rounds, which only lower it further).
  auto t0 = Clock::now();
  bool from_given = false;
  Shell shell;
  barrier_detail::BarrierStart thin;  // with a given start: compared with it, and certified if it wins
  if (given) {
    res.status = given_start(mesh, h, k, max_height_ratio, *given, shell);
    if (!res.status.ok()) return res;
    thin = barrier_detail::thin_barrier_start(mesh, h, k, o, progress);
    const BarrierEnergy last = o.stretch_refinement ? BarrierEnergy::Stretch : o.energy;
    barrier_detail::BarrierProblem problem(shell, barrier_detail::Density{last, o.inverse_weight}, threads);
    res.status = problem.set_reference(mesh, face_normals(mesh), h);
    if (!res.status.ok()) return res;
    from_given = !thin.status.ok() || problem.energy(shell.X) <= problem.energy(thin.shell.X);
    if (from_given) {
      double sum = 0;
      for (int i = 0; i < mesh.num_vertices(); ++i)
        if (h[i] > 0)
          sum += (given->row(static_cast<Eigen::Index>(k - 1) * mesh.num_vertices() + i) - mesh.V.row(i)).norm() / h[i];
      res.start_fraction = mesh.num_vertices() > 0 ? sum / mesh.num_vertices() : 0.0;
    }
  }
  if (!from_given) {
    barrier_detail::BarrierStart start = std::move(thin);
    if (!given) start = barrier_detail::barrier_start(mesh, h, k, o, detect_threads, progress);
    else if (o.certify) barrier_detail::certify_barrier_start(mesh, h, k, o, detect_threads, start, progress);
    res.seconds_detect += start.seconds_detect;
    if (!start.status.ok()) {
      res.status = start.status;
      return res;
    }
    shell = std::move(start.shell);
    res.start_fraction = start.mean_fraction;
  }
  res.started_from_given = from_given;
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

  // 3. Descent: the stages (o.energy, then the Stretch refinement; from a given start only the
  //    last of them), each in rounds (core/offset/barrier/barrier_descent.h).
  BarrierOptions stages = o;
  if (from_given && o.stretch_refinement) stages.energy = BarrierEnergy::Stretch;
  t0 = Clock::now();
  const double detect_before = res.seconds_detect;
  barrier_detail::BarrierDescent descent(mesh, h, k, max_height_ratio, stages, threads, detect_threads, chol, shell, res,
                                         progress);
  if (!descent.run()) return res;
  res.seconds_descent = seconds_since(t0) - (res.seconds_detect - detect_before);
  res.status = Status::Success();
  progress(1.0, "barrier: done");
  return res;
}

}  // namespace

BarrierResult barrier_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, double max_height_ratio,
                             const BarrierOptions& o, const Progress& progress) {
  return run_barrier(mesh, h, layers, max_height_ratio, nullptr, o, progress);
}

BarrierResult barrier_offset_from(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, double max_height_ratio,
                                  const MatrixX3d& valid_start, const BarrierOptions& o, const Progress& progress) {
  return run_barrier(mesh, h, layers, max_height_ratio, &valid_start, o, progress);
}

}  // namespace shellmaps
