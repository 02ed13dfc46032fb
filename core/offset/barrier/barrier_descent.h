#pragma once
// The descent of the barrier offset (spec §5 certification, spec §6 energy, spec §10 height
// ceiling): from a valid shell, stages of one energy each (the requested one, then the
// Stretch refinement), each in rounds of flip-free steps (Sobolev-preconditioned gradient or
// projected Newton) certified by the exact detection, the targets of the offending faces
// lowered between rounds. Internal to core/offset/barrier/barrier_offset.cpp, the driver.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/offset/barrier/barrier_offset.h"
#include "core/offset/barrier/barrier_problem.h"
#include "core/offset/barrier/flip_free_line_search.h"
#include "core/base/progress.h"
#include "core/shell/shell.h"
#include "core/solve/sparse_cholesky.h"
#include "core/validity/shell_intersections.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {
namespace barrier_detail {

// One descent over `shell` (its points are the valid start; they end as the last certified
// iterate). Fills the descent's parts of `res` (histories, counts, energies, targets, stop
// reason, layer points); `sobolev` is the factored preconditioner L_UU (unused by Newton);
// max_height_ratio is R of the height ceiling (spec §10) the descent holds.
class BarrierDescent {
 public:
  BarrierDescent(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, double max_height_ratio,
                 const BarrierOptions& o, int threads, int detect_threads, const SparseCholesky& sobolev, Shell& shell, BarrierResult& res,
                 const Progress& progress);

  // Runs every stage; false when res.status holds an error (or the abort).
  bool run();

 private:
  // The state of one round: its energy's problem, the current energy and the iterates since
  // the round began (certification bisects over them).
  struct Round {
    BarrierProblem& problem;
    double E;
    std::vector<MatrixX3d> snaps;
  };
  enum class Outcome { Error, Converged, Continue, Proceed };

  bool aborted();
  bool last_stage_energy(const Eigen::VectorXd& heights, double& out);
  ShellIntersections detect_at(const MatrixX3d& P);
  bool run_stage(BarrierEnergy energy, double tolerance);
  bool retarget(Round& r);
  void accept(Round& r, MatrixX3d& Xn, double En, double a, double amax);
  bool descent_direction(BarrierProblem& problem, Eigen::MatrixXd& G, Eigen::MatrixXd& D);
  Outcome check_step(Round& r, MatrixX3d& dX, const Eigen::MatrixXd& G, LineSearchStep& step);
  Outcome certify_round(Round& r, int round);
  void lower_targets(const ShellIntersections& found);

  const TriMesh& mesh_;
  const Eigen::VectorXd& h_;
  const int n_, k_;
  const Eigen::Index nu_;
  const BarrierOptions& o_;
  const int threads_, detect_threads_;
  const SparseCholesky& sobolev_;
  Shell& shell_;
  BarrierResult& res_;
  const Progress& progress_;
  const MatrixX3d fn_;
  const Eigen::VectorXd radii_;
  const CeilingConstraint ceiling_;
  std::vector<BarrierEnergy> stages_;
  SparseCholesky newton_;
  DetectionCache detect_cache_;  // candidate pairs kept across the detections of the descent
  MatrixX3d active_normal_;
  Eigen::VectorXd target_;
  MatrixX3d X_;  // the current (valid) shell points
  int iterations_ = 0, lowerings_ = 0;
  bool certified_ = false, check_each_step_ = false;
  std::string stop_ = "iteration limit";
};

}  // namespace barrier_detail
}  // namespace shellmaps
