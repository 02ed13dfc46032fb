#pragma once
// The consistent split of a prism into three tetrahedra (spec §2, Porumbescu et al. 2005).
// The base face's vertex ids are sorted a < b < c; primes mark the layer above. The tets
// are (a, b, c, c'), (a, b, b', c'), (a, a', b', c'), so every side quad (i, j), i < j, is
// cut along the diagonal from i's lower to j's upper vertex and neighbouring prisms agree.
#include <array>

#include "core/base/eigen_types.h"

namespace shellmaps {

// One corner of a prism tet: base vertex id and which layer of the prism (0 lower, 1 upper).
struct PrismCorner {
  int vertex = -1;
  int up = 0;
};
using PrismTet = std::array<PrismCorner, 4>;

// The three tets of the prism over face (f0, f1, f2) (corners in the face's right-hand
// order), in the spec §2 order. Orientation: with the sorted order (a, b, c), tets 0 and 2
// have positive volume in any prism whose upper corners lie above the base plane along the
// face normal (a detached right prism) and tet 1 negative; when the sorted order turns the
// other way than the face all three signs flip. Every tet of negative sign gets its first
// two corners swapped, so that all three have positive reference volume (spec §2 "orient
// each tet"). Pure combinatorics: no coordinates are read. Assumes three distinct ids.
std::array<PrismTet, 3> split_prism(int f0, int f1, int f2);

// All tets of a k-layer shell over faces F of a mesh of n vertices (spec §2): 3 k F rows,
// tet 3 (l F + f) + j is tet j of split_prism(F.row(f)) between layers l and l + 1, with
// global shell-vertex ids l' n + i (spec §1). prism_id / layer (if non-null) get f and l.
MatrixX4i split_prisms(const MatrixX3i& F, int n, int layers, Eigen::VectorXi* prism_id = nullptr,
                       Eigen::VectorXi* layer = nullptr);

}  // namespace shellmaps
