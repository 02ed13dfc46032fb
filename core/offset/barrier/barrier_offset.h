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
// Every shell vertex stays within its height ceiling (spec §10, R = max_height_ratio):
// projected Newton, every trial point projected onto the ceiling and its segment checked flip-free.
// By default the descent has two stages: as-rigid-as-possible (plus the inverse barrier) as a
// warm start, then the Stretch energy, the metric L2n itself plus the barrier.
#include <string>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "core/offset/barrier/barrier_options.h"

namespace shellmaps {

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
  bool started_from_given = false;  // barrier_offset_from: the descent began at the given start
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
// per-vertex heights h (n values >= 0, units of V), k layers and the height ceiling's ratio
// max_height_ratio (R >= 1 of spec §10, +inf: none; ShellOptions holds its default). h_i = 0 pins
// vertex i (spec §10): its offset points stay at its base point, it needs no extrusion direction,
// and the tets of its zero vertical edges are left out of the energy and the flip-free bound (its
// faces must have no other pinned corner). Fails with InvalidArgument (bad h, layers or ratio),
// InvalidMesh (an unpinned vertex without an extrusion direction, naming it; a face that stays
// invalid), NumericalFailure (the factorization), Aborted (progress.aborted()).
BarrierResult barrier_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, double max_height_ratio,
                             const BarrierOptions& options = {}, const Progress& progress = {});

// The same, also offered a start: given layer points (k n x 3, row (l - 1) n + i) that the exact
// detection of spec §5 found valid (no inverted tet, no self- or base intersection), within the
// ceiling, pinned points (h_i = 0) at their base points, e.g. the valid Poisson shell. The
// descent starts from whichever of it and the thin extrusion has the lower energy of the last
// stage at the requested heights (started_from_given says which); from the given one the
// warm-up stage is skipped (it exists for the thin start). Fails with InvalidArgument when the
// points are not k n, leave the ceiling or leave a tet not positive (exact orient3d); the rest
// as above.
BarrierResult barrier_offset_from(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, double max_height_ratio,
                                  const MatrixX3d& valid_start, const BarrierOptions& options = {},
                                  const Progress& progress = {});

}  // namespace shellmaps
