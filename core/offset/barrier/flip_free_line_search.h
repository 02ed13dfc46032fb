#pragma once
// The flip-free line search of the barrier offset (spec §6 validity, spec §10 height
// ceiling): the largest step before a tet of the shell inverts, then Armijo backtracking
// under that bound, each trial projected onto the height ceiling. The part of the descent
// that libigl keeps in flip_avoiding_line_search.h; internal to core/offset/barrier/.
#include <Eigen/Dense>

#include "core/offset/barrier/barrier_energy.h"
#include "core/offset/barrier/barrier_problem.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {
namespace barrier_detail {

// The height ceiling as the line search sees it (spec §10): the base points and the radius
// of each unknown's ball (core/shell/height_ceiling.h); `active` is false when every radius
// is infinite (no ceiling).
struct CeilingConstraint {
  const MatrixX3d& base;
  const Eigen::VectorXd& radii;
  bool active = false;
};

// The step found: the flip-free bound along dX, the accepted length, the energy there (kInf
// when backtracking found no acceptable point) and the trial shell points.
struct LineSearchStep {
  double bound = 0;
  double length = 0;
  double energy = kInf;
  MatrixX3d X;
};

// Searches from X (energy E) along dX (rows of all shell points; G, the gradient over the
// unknowns, and slope = <G, dX> < 0 give the Armijo model): starts at min(1, 0.9 bound) and
// halves up to 40 times. A trial point projected onto the ceiling is accepted only when the
// straight segment to it is flip-free too (it stays under the ceiling: the balls are convex)
// and by the Armijo test along it (Bertsekas' projection arc).
LineSearchStep flip_free_line_search(const BarrierProblem& problem, const MatrixX3d& X, double E,
                                     const MatrixX3d& dX, const Eigen::MatrixXd& G, double slope,
                                     const CeilingConstraint& ceiling);

}  // namespace barrier_detail
}  // namespace shellmaps
