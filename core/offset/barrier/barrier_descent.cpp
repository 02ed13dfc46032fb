// The barrier offset's descent: stages, rounds, steps, step checks and round certification.
#include "core/offset/barrier/barrier_descent.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/offset/barrier/newton_ordering.h"
#include "core/shell/height_ceiling.h"
#include "core/mesh/vertex_normals.h"
#include "core/base/stopwatch.h"
#include "core/validity/offending_vertices.h"

namespace shellmaps {
namespace barrier_detail {

using Clock = SteadyClock;

BarrierDescent::BarrierDescent(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, double max_height_ratio,
                               const BarrierOptions& o, int threads, int detect_threads, const SparseCholesky& sobolev, Shell& shell,
                               BarrierResult& res, const Progress& progress)
    : mesh_(mesh),
      h_(h),
      n_(mesh.num_vertices()),
      k_(layers),
      nu_(static_cast<Eigen::Index>(layers) * mesh.num_vertices()),
      o_(o),
      threads_(threads),
      detect_threads_(detect_threads),
      sobolev_(sobolev),
      shell_(shell),
      res_(res),
      progress_(progress),
      fn_(face_normals(mesh)),
      radii_(ceiling_radii(h, layers, max_height_ratio)),
      ceiling_{mesh.V, radii_, radii_.array().isFinite().any()},
      stages_{o.energy},
      target_(Eigen::VectorXd::Ones(mesh.num_vertices())),
      X_(shell.X) {
  if (o.stretch_refinement && o.energy != BarrierEnergy::Stretch) stages_.push_back(BarrierEnergy::Stretch);
}

bool BarrierDescent::aborted() {
  if (!progress_.should_abort()) return false;
  res_.status = Status::Error(StatusCode::Aborted, "aborted");
  return true;
}

// energy_start and energy_end are the last stage's energy per unit reference volume (at the
// requested heights for the start, at the final targets for the end), also when the
// iteration budget ends before that stage runs.
bool BarrierDescent::last_stage_energy(const Eigen::VectorXd& heights, double& out) {
  BarrierProblem last(shell_, Density{stages_.back(), o_.inverse_weight}, threads_);
  res_.status = last.set_reference(mesh_, fn_, heights);
  if (!res_.status.ok()) return false;
  out = last.energy(X_) / last.volume();
  return true;
}

// The exact detection (spec §5) of the shell with points P.
ShellIntersections BarrierDescent::detect_at(const MatrixX3d& P) {
  shell_.X = P;
  return detect_shell_intersections(shell_, detect_cache_, detect_threads_);
}

bool BarrierDescent::run() {
  if (!last_stage_energy(h_, res_.energy_start)) return false;
  for (size_t stage = 0; stage < stages_.size() && (stage == 0 || iterations_ < o_.max_iterations); ++stage) {
    const bool last = stage + 1 == stages_.size();
    if (!run_stage(stages_[stage], last ? o_.tolerance : std::max(o_.tolerance, o_.warm_tolerance))) return false;
  }
  if (!last_stage_energy(h_.cwiseProduct(target_), res_.energy_end)) return false;
  res_.iterations = iterations_;
  res_.target_fraction = target_;
  res_.certified = certified_ || !o_.certify;
  res_.stop_reason = stop_;
  res_.layer_points = X_.bottomRows(nu_);
  return true;
}

// New targets change the reference, so the energy restarts: a new round from X.
bool BarrierDescent::retarget(Round& r) {
  res_.status = r.problem.set_reference(mesh_, fn_, h_.cwiseProduct(target_));
  if (!res_.status.ok()) return false;
  r.E = r.problem.energy(X_);
  ++res_.rounds;
  res_.round_start.push_back(static_cast<int>(res_.energy_history.size()));
  res_.energy_history.push_back(r.E / r.problem.volume());
  r.snaps.assign(1, X_);
  return true;
}

// Accepts the step to Xn (energy En, length a of the bound amax).
void BarrierDescent::accept(Round& r, MatrixX3d& Xn, double En, double a, double amax) {
  res_.step_history.push_back(a);
  res_.step_bound_history.push_back(amax);
  X_ = std::move(Xn);
  r.E = En;
  ++iterations_;
  res_.energy_history.push_back(r.E / r.problem.volume());
  if (o_.certify) r.snaps.push_back(X_);
  progress_(0.15 + 0.8 * std::min(1.0, static_cast<double>(iterations_) / o_.max_iterations),
            "barrier: iteration " + std::to_string(iterations_));
}

// The gradient G over the unknowns and the step D: projected Newton, or the Sobolev gradient
// D = -(2 L_UU)^-1 G (Newton's step for |J - I|^2). Vertices on their ceiling that the descent
// pushes outward lose their radial freedom (spec §10).
bool BarrierDescent::descent_direction(BarrierProblem& problem, Eigen::MatrixXd& G, Eigen::MatrixXd& D) {
  auto tp = Clock::now();
  if (o_.solver == BarrierSolver::Newton) {
    problem.newton_system(X_, G);
    res_.seconds_system += seconds_since(tp);
    tp = Clock::now();
    // A tiny shift keeps the projected (semidefinite) Hessian definite; raised on failure.
    double mu = 1e-8 * std::max(problem.mean_diagonal(), 1e-300);
    // The gradient's radial part is removed and a stiff radial term pins the step (the
    // reduced Newton step of projected Newton).
    if (ceiling_.active && ceiling_active_set(mesh_.V, X_.bottomRows(nu_), G, radii_, active_normal_) > 0) {
      remove_normal_components(active_normal_, G);
      const double stiff = 1e6 * std::max(problem.mean_diagonal(), 1e-300);
      for (Eigen::Index u = 0; u < nu_; ++u)
        if (active_normal_.row(u).squaredNorm() > 0) problem.add_to_block(u, active_normal_.row(u), stiff);
    }
    problem.add_diagonal(mu);
    if (!newton_.analyzed()) {  // core/offset/barrier/newton_ordering.h
      std::vector<std::int64_t> perm;
      res_.status = newton_ordering(problem.hessian(), n_, k_, perm);
      if (!res_.status.ok()) return false;
      newton_.set_amalgamation(SparseCholesky::Amalgamation::Wide);  // 3 x 3 blocks: wider supernodes pay
      res_.status = newton_.analyze(problem.hessian(), SparseCholesky::Triangle::Upper, perm);
      if (!res_.status.ok()) return false;
    }
    Eigen::MatrixXd rhs(G.rows() * 3, 1);
    for (Eigen::Index u = 0; u < G.rows(); ++u)
      for (int c = 0; c < 3; ++c) rhs(3 * u + c, 0) = -G(u, c);
    for (int attempt = 0;; ++attempt) {
      res_.status = newton_.factorize(problem.hessian(), SparseCholesky::Triangle::Upper);
      if (res_.status.ok()) break;
      if (attempt >= 8) return false;
      problem.add_diagonal(99 * mu);
      mu *= 100;
    }
    Eigen::MatrixXd sol;
    res_.status = newton_.solve(rhs, sol);
    if (!res_.status.ok()) return false;
    D.resize(G.rows(), 3);
    for (Eigen::Index u = 0; u < G.rows(); ++u)
      for (int c = 0; c < 3; ++c) D(u, c) = sol(3 * u + c, 0);
  } else {
    problem.gradient(X_, G);
    res_.seconds_system += seconds_since(tp);
    tp = Clock::now();
    const bool any_active =
        ceiling_.active && ceiling_active_set(mesh_.V, X_.bottomRows(nu_), G, radii_, active_normal_) > 0;
    if (any_active) remove_normal_components(active_normal_, G);
    res_.status = sobolev_.solve(-0.5 * G, D);
    if (!res_.status.ok()) return false;
    if (any_active) remove_normal_components(active_normal_, D);
  }
  problem.zero_fixed(D);  // pinned offset points stay at their base point (spec §10)
  res_.seconds_solve += seconds_since(tp);
  return true;
}

// After a round whose end failed certification, every step is checked (spec §5): the
// vertices of faces where the stepped offset meets itself or the base are held still (their
// rows of the step zeroed, the line search redone), up to three times, and their targets
// lowered. When that does not clear the step, the targets of the offending faces are lowered
// and the step is recomputed from the same iterate. Proceed: the step is clear, accept it.
BarrierDescent::Outcome BarrierDescent::check_step(Round& r, MatrixX3d& dX, const Eigen::MatrixXd& G,
                                                   LineSearchStep& step) {
  const auto td = Clock::now();
  ++res_.checked_steps;
  ShellIntersections f = detect_at(step.X);
  std::vector<char> held(n_, 0);
  for (int attempt = 0; f.status.ok() && !f.valid() && attempt < 3; ++attempt) {
    const std::vector<char> mark = offending_vertices(mesh_, f, o_.ring);
    for (int i = 0; i < n_; ++i)
      if (mark[i]) {
        held[i] = 1;
        for (int l = 1; l <= k_; ++l) dX.row(static_cast<Eigen::Index>(l) * n_ + i).setZero();
      }
    const double slope_held = (G.array() * dX.bottomRows(nu_).array()).sum();
    if (!(slope_held < 0)) break;
    step = flip_free_line_search(r.problem, X_, r.E, dX, G, slope_held, ceiling_);
    if (!std::isfinite(step.energy) || !(step.energy <= r.E)) break;
    f = detect_at(step.X);
  }
  res_.seconds_detect += seconds_since(td);
  if (!f.status.ok()) {
    res_.status = f.status;
    return Outcome::Error;
  }
  const bool cleared = f.valid() && std::isfinite(step.energy) && step.energy <= r.E;
  if (!cleared) {
    const std::vector<char> mark = offending_vertices(mesh_, f, o_.ring);
    for (int i = 0; i < n_; ++i) held[i] = held[i] || mark[i];
  }
  bool any_held = false;
  for (int i = 0; i < n_; ++i)
    if (held[i]) {
      target_[i] *= o_.lower_factor;
      any_held = true;
    }
  if (!cleared) {
    if (++lowerings_ > 4 * o_.max_rounds) {
      stop_ = "lowering limit (last valid iterate)";
      return Outcome::Converged;
    }
    return retarget(r) ? Outcome::Continue : Outcome::Error;
  }
  if (any_held) {  // accept the step, then continue with the lowered targets
    ++res_.held_steps;
    accept(r, step.X, step.energy, step.length, step.bound);
    return retarget(r) ? Outcome::Continue : Outcome::Error;
  }
  return Outcome::Proceed;
}

// Certification (spec §5): the final iterate, else the last valid one found by bisection over
// the round's iterates (iterate 0 is valid), and the target of the offending faces lowered.
// Converged: the descent ends (certified); Continue: a new round from the lowered targets.
BarrierDescent::Outcome BarrierDescent::certify_round(Round& r, int round) {
  const auto td = Clock::now();
  ShellIntersections last = detect_at(r.snaps.back());
  if (!last.status.ok()) {
    res_.status = last.status;
    return Outcome::Error;
  }
  if (last.valid()) {
    res_.seconds_detect += seconds_since(td);
    certified_ = true;
    return Outcome::Converged;
  }
  check_each_step_ = true;  // from now on every step is checked (check_step)
  int lo = 0, hi = static_cast<int>(r.snaps.size()) - 1;
  ShellIntersections bad = std::move(last);
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    ShellIntersections f = detect_at(r.snaps[mid]);
    if (f.valid()) lo = mid;
    else {
      hi = mid;
      bad = std::move(f);
    }
  }
  res_.seconds_detect += seconds_since(td);
  X_ = r.snaps[lo];
  shell_.X = X_;
  if (round + 1 >= o_.max_rounds || iterations_ >= o_.max_iterations) {
    certified_ = true;  // snaps[0] passed detection (the start or an earlier certified iterate)
    stop_ = "round limit (last valid iterate)";
    return Outcome::Converged;
  }
  lower_targets(bad);
  res_.status = r.problem.set_reference(mesh_, fn_, h_.cwiseProduct(target_));
  if (!res_.status.ok()) return Outcome::Error;
  r.E = r.problem.energy(X_);
  return Outcome::Continue;
}

void BarrierDescent::lower_targets(const ShellIntersections& found) {
  const std::vector<char> mark = offending_vertices(mesh_, found, o_.ring);
  for (int i = 0; i < n_; ++i)
    if (mark[i]) target_[i] *= o_.lower_factor;
}

// One stage: descent rounds of one energy from X, each certified (spec §5), the offending
// faces' targets lowered between rounds. False when res.status holds an error.
bool BarrierDescent::run_stage(BarrierEnergy energy, double tolerance) {
  const Density density{energy, o_.inverse_weight};
  BarrierProblem problem(shell_, density, threads_);
  res_.status = problem.set_reference(mesh_, fn_, h_.cwiseProduct(target_));
  if (!res_.status.ok()) return false;
  Round r{problem, problem.energy(X_), {}};
  if (!std::isfinite(r.E)) {
    res_.status = Status::Error(StatusCode::NumericalFailure, "the start shell has a degenerate tet in floating point");
    return false;
  }
  for (int round = 0;; ++round) {
    ++res_.rounds;
    res_.round_start.push_back(static_cast<int>(res_.energy_history.size()));
    res_.energy_history.push_back(r.E / problem.volume());
    r.snaps.assign(1, X_);
    bool converged = false;
    while (iterations_ < o_.max_iterations) {
      if (aborted()) return false;
      Eigen::MatrixXd G, D;
      if (!descent_direction(problem, G, D)) return false;
      const auto tp = Clock::now();
      const double slope = (G.array() * D.array()).sum();
      if (!(slope < 0)) {
        converged = true;
        stop_ = "converged (no descent direction)";
        break;
      }
      MatrixX3d dX = MatrixX3d::Zero(X_.rows(), 3);
      dX.bottomRows(nu_) = D;
      LineSearchStep step = flip_free_line_search(problem, X_, r.E, dX, G, slope, ceiling_);
      res_.seconds_line_search += seconds_since(tp);
      if (!std::isfinite(step.energy) || !(step.energy <= r.E)) {
        converged = true;
        stop_ = "converged (line search)";
        break;
      }
      if (o_.certify && check_each_step_) {
        const Outcome c = check_step(r, dX, G, step);
        if (c == Outcome::Error) return false;
        if (c == Outcome::Continue) continue;
        if (c == Outcome::Converged) {
          converged = true;
          break;
        }
      }
      const double drop = r.E - step.energy;
      accept(r, step.X, step.energy, step.length, step.bound);
      if (drop <= tolerance * (r.E + drop - density.floor() * problem.volume())) {
        converged = true;
        stop_ = "converged";
        break;
      }
    }
    if (!converged) stop_ = "iteration limit";
    if (!o_.certify) break;
    const Outcome c = certify_round(r, round);
    if (c == Outcome::Error) return false;
    if (c == Outcome::Converged) break;
  }
  return true;
}

}  // namespace barrier_detail
}  // namespace shellmaps
