#pragma once
// Average distance between the base surface S and the offset surface S' (spec §9): for
// every vertex of S' its distance to S, and for every vertex of S its distance to S'; the
// mean of all 2n values. Exact point-triangle distances through core/geometry/closest_point.h.
#include "core/base/eigen_types.h"
#include "core/shell/shell.h"

namespace shellmaps {

struct AverageDistance {
  double mean = 0;          // mean of all 2n distances (spec §9), units of the positions
  double mean_to_base = 0;  // mean over S' vertices of their distance to S
  double mean_to_offset = 0;  // mean over S vertices of their distance to S'
  double max = 0;           // largest of the 2n distances
};

// S = (V, F), S' = (V_offset, F) (same connectivity; V_offset may have a different number
// of rows only if F indexes both). threads = 0: all cores. Empty input gives all 0.
AverageDistance average_distance(const MatrixX3d& V, const MatrixX3d& V_offset, const MatrixX3i& F,
                                 int threads = 0);

// The same between layer 0 (S) and layer k (S') of a shell over base faces F.
AverageDistance shell_average_distance(const Shell& shell, const MatrixX3i& F, int threads = 0);

}  // namespace shellmaps
