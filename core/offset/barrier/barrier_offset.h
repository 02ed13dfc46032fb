#pragma once
// The barrier offset (beyond the paper): an inversion-free, full-thickness,
// low-distortion shell. Start from a thin valid extrusion (core/offset/extrusion_directions.h),
// then minimize over the offset-layer vertices (layers 1..k) a per-tet energy of the
// Jacobian J from the detached right prism (spec §3.1, the intrinsic texture space of spec
// §1) to the shell that goes to infinity as a tet degenerates. The start is the thickest
// per-vertex extrusion that exact orient3d and the exact detection accept (not one uniform
// thickness: a single deep concavity would make the whole start thin and its barrier huge).
// Steps are projected Newton (per-tet Hessians made positive semidefinite, CHOLMOD on a fixed
// pattern analysed once) or, as an option, the Sobolev gradient of the Poisson matrix L_UU
// (spec §3.4, factored once); they never invert a tet (flip-free line search from the per-tet
// cubic det(J + a dJ) = 0, then Armijo backtracking), and the result is certified by the exact
// detection of spec §5: where it finds offending faces, the last valid iterate is kept and the
// target height of those faces' vertices is lowered before the descent continues; after such a
// round every step is checked, and the vertices of the faces it would make offending are held
// still for that step (their targets lowered).
// Every shell vertex stays within its height ceiling (spec §10, BarrierOptions::max_height_ratio):
// projected Newton, every trial point projected onto the ceiling and its segment checked flip-free.
// By default the descent has two stages: as-rigid-as-possible (plus the inverse barrier) as a
// warm start, then the Stretch energy, the metric L2n itself plus the barrier.
#include <string>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

enum class BarrierEnergy {
  // Symmetric as-rigid-as-possible: sum_i (sigma_i - 1)^2 + w sum_i (1 / sigma_i - 1)^2
  // = |J - R|_F^2 + w |J^-1 - R^T|_F^2 (R the rotation of J's polar decomposition):
  // ARAP plus a small weight on |J^-1|_F^2, with the barrier shifted so that a
  // rigid J is the exact minimizer (a planar patch keeps v + h n).
  ArapInverse,
  // Symmetric Dirichlet: |J|_F^2 + |J^-1|_F^2 = sum_i sigma_i^2 + sigma_i^-2 (minimum 6 at rotations).
  SymmetricDirichlet,
  // Conformal (MIPS, the per-tet L2 stretch of spec §6 normalized by its volume change) plus a
  // volume term: |J|_F^2 / (3 det(J)^(2/3)) + w (det J + 1 / det J - 2); minimum 1 at rotations.
  Conformal,
  // The metric itself: V' L2n(M)^2 (spec §6, intrinsic texture space: a global ratio of sums)
  // plus the barrier w sum_i (1 / sigma_i - 1)^2 per tet. Newton steps freeze the ratio's
  // coefficients at the iterate (exact gradient, per-tet Hessians without the global
  // rank-one terms); minimum V' (1 at every tet a rotation).
  Stretch,
};

// The descent direction: projected Newton (per-tet Hessians made positive semidefinite, one
// CHOLMOD factorization per step on a fixed pattern) or the Sobolev gradient (the Poisson matrix
// L_UU factored once, as SLIM does; cheaper steps, many more of them).
enum class BarrierSolver { Newton, Sobolev };

// "arap" / "symmetric-dirichlet" / "conformal" / "stretch".
const char* to_string(BarrierEnergy e);
bool parse_barrier_energy(const std::string& s, BarrierEnergy& e);

struct BarrierOptions {
  BarrierEnergy energy = BarrierEnergy::ArapInverse;
  double inverse_weight = 0.02;  // w of ArapInverse, Conformal and Stretch
  BarrierSolver solver = BarrierSolver::Newton;
  // After the descent of `energy` (a warm start, stopped at warm_tolerance) is certified,
  // continue with the Stretch energy (the metric itself) from there, in the same iteration
  // budget. ARAP alone keeps less thickness, Stretch alone from the thin start is slow and
  // self-intersects early; the two stages keep more thickness at a lower L2n (bench/bench_barrier).
  bool stretch_refinement = true;
  double warm_tolerance = 1e-2;
  int max_iterations = 60;       // descent iterations in all, over every round
  double tolerance = 3e-3;       // stop when the energy drops by less than tolerance * (energy - its floor) in one step
  double start_margin = 0.9;     // the start uses this fraction of each vertex's largest valid thickness
  double start_ratio = 2.0;      // start thicknesses of neighbouring vertices differ by at most this factor
  double start_lower_factor = 0.8;  // start thickness factor per lowering round (inverted tets, findings)
  bool certify = true;           // exact self-intersection detection (spec §5) and height lowering
  int max_rounds = 8;            // detection rounds (each lowers the target of offending vertices)
  double lower_factor = 0.7;     // target height factor applied to offending vertices per round
  int ring = 1;                  // vertex rings around offending faces also lowered
  int threads = 0;               // 0 = default_thread_count()
  // The height ceiling (spec §10): |p_(l,i) - p_(0,i)| <= (l / k) R h_i for every shell vertex,
  // a constraint of the descent (projected Newton, core/shell/height_ceiling.h). R >= 1; +inf lets
  // the offset fluctuate freely.
  double max_height_ratio = 1.0;
  // Threads of the BLAS under CHOLMOD during the descent (core/base/blas_threads.h); 0 leaves it.
  int blas_threads = 0;
};

struct BarrierResult {
  Status status;
  MatrixX3d layer_points;        // k n x 3: row (l - 1) n + i is shell vertex (l, i)
  int iterations = 0;            // accepted descent steps
  int rounds = 0;                // detection rounds made
  double energy_start = 0;       // last stage's energy per unit reference volume at the start shell (requested heights)
  double energy_end = 0;         // at the end (final target heights)
  std::vector<double> energy_history;  // per accepted step (per unit volume); a reset at each new round or stage
  std::vector<int> round_start;        // index into energy_history where each round (of any stage) begins
  std::vector<double> step_history;    // per accepted step: the step length a taken along the direction
  std::vector<double> step_bound_history;  // per accepted step: the flip-free bound (first tet root) on a
  double start_fraction = 0;     // mean over vertices of the start thickness fraction
  Eigen::VectorXd target_fraction;  // per base vertex: final target height / requested (<= 1)
  bool certified = false;        // the result passed the exact detection with zero findings
  int checked_steps = 0;         // steps checked one by one by the detection (after a round failed it)
  int held_steps = 0;            // of those, steps accepted with some vertices held still
  std::string stop_reason;
  // Wall time: the start (without its detection), the Sobolev factorization, the descent
  // (without detection) and every exact detection (the start's and the certification's).
  double seconds_start = 0, seconds_factor = 0, seconds_descent = 0, seconds_detect = 0;
  // Parts of seconds_descent: the gradient and Hessian, their factorization and solve, the
  // flip-free bound and the line search.
  double seconds_system = 0, seconds_solve = 0, seconds_line_search = 0;
};

// Layer points of the barrier offset of `mesh` (must pass validate_for_shell) with absolute
// per-vertex heights h (n values >= 0, units of V) and k layers. h_i = 0 pins vertex i (spec §10):
// its offset points stay at its base point, it needs no extrusion direction, and the tets of its
// zero vertical edges are left out of the energy and the flip-free bound (its faces must have
// no other pinned corner). Fails with InvalidArgument (bad h or layers), InvalidMesh (an
// unpinned vertex without an extrusion direction, naming it; a face that stays invalid),
// NumericalFailure (the factorization), Aborted (progress.aborted()).
BarrierResult barrier_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers,
                             const BarrierOptions& options = {}, const Progress& progress = {});

}  // namespace shellmaps
