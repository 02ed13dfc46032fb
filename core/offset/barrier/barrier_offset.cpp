// The barrier offset: valid start, preconditioned flip-free descent, certification.
#include "core/offset/barrier/barrier_offset.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "core/offset/barrier/barrier_problem.h"
#include "core/offset/barrier/barrier_start.h"
#include "core/base/blas_threads.h"
#include "core/shell/detached_prisms.h"
#include "core/offset/extrusion_directions.h"
#include "core/shell/height_ceiling.h"
#include "core/base/parallel_for.h"
#include "core/shell/shell.h"
#include "core/validity/shell_intersections.h"
#include "core/solve/sparse_cholesky.h"
#include "core/shell/tet_laplacian.h"
#include "core/stretch/tet_stretch.h"
#include "core/mesh/vertex_normals.h"
#include "core/base/enum_names.h"
#include "core/base/stopwatch.h"
#include "core/validity/offending_vertices.h"

namespace shellmaps {

namespace {

const EnumName<BarrierEnergy> kEnergyNames[] = {{BarrierEnergy::ArapInverse, "arap"},
                                                {BarrierEnergy::SymmetricDirichlet, "symmetric-dirichlet"},
                                                {BarrierEnergy::Conformal, "conformal"},
                                                {BarrierEnergy::Stretch, "stretch"}};

}  // namespace

const char* to_string(BarrierEnergy e) { return enum_name(kEnergyNames, e); }
bool parse_barrier_energy(const std::string& s, BarrierEnergy& e) { return parse_enum_name(kEnergyNames, s, e); }

namespace {

using Clock = SteadyClock;
using barrier_detail::BarrierProblem;
using barrier_detail::Density;
using barrier_detail::kInf;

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
