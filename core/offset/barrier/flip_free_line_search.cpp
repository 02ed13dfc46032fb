// The flip-free line search of the barrier offset: bound, projection, Armijo backtracking.
#include "core/offset/barrier/flip_free_line_search.h"

#include <algorithm>

#include "core/shell/height_ceiling.h"

namespace shellmaps {
namespace barrier_detail {

LineSearchStep flip_free_line_search(const BarrierProblem& problem, const MatrixX3d& X, double E,
                                     const MatrixX3d& dX, const Eigen::MatrixXd& G, double slope,
                                     const CeilingConstraint& ceiling) {
  const Eigen::Index nu = G.rows();
  LineSearchStep s;
  s.bound = problem.max_step(X, dX);
  s.length = std::min(1.0, 0.9 * s.bound);
  s.energy = kInf;
  for (int bt = 0; bt < 40; ++bt) {
    s.X = X + s.length * dX;
    double predicted = s.length * slope;
    if (ceiling.active) {
      MatrixX3d top = s.X.bottomRows(nu);
      if (clamp_to_ceiling(ceiling.base, top, ceiling.radii) > 0) {
        s.X.bottomRows(nu) = top;
        const MatrixX3d step = s.X - X;
        predicted = (G.array() * step.bottomRows(nu).array()).sum();
        if (!(problem.max_step(X, step, 1.0) > 1) || !(predicted < 0)) {
          s.length *= 0.5;
          continue;
        }
      }
    }
    s.energy = problem.energy(s.X);
    if (s.energy <= E + 1e-4 * predicted) break;
    s.length *= 0.5;
    s.energy = kInf;
  }
  return s;
}

}  // namespace barrier_detail
}  // namespace shellmaps
