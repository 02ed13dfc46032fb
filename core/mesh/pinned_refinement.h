#pragma once
// Refinement around pinned vertices (spec §10): every edge with a pinned end is split, close to
// the pinned end (pin_fraction of its length; at the midpoint between two pinned ends), so that
// no face keeps more than one pinned corner, the new vertices near the pin take the thin part
// of the pinch and the old 1-ring, one edge away, keeps its thickness.
#include <vector>

#include "core/base/eigen_types.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct PinnedRefinement {
  TriMesh mesh;                   // input vertices keep their ids; edge midpoints are appended
  int refined_faces = 0;          // input faces that were split (those with a pinned corner)
  Eigen::VectorXi face_parent;    // per refined face: the input face it lies in
  RowMatrix<int, 2> midpoint_edge;  // per appended vertex (id n + r): the input edge (a, b), a < b, it splits
  Eigen::VectorXd split_weight;     // per appended vertex: w of its point (1 - w) V_a + w V_b
};

// The default split position: this fraction of the edge from its pinned end.
constexpr double kPinSplitFraction = 0.5;

// Splits the faces of `mesh` around `pinned` (vertex ids): a face with one pinned corner p
// becomes the corner triangle at p plus the remaining quad cut along its shorter diagonal; a
// face with two or three becomes four (red split). Per-corner UVs are interpolated per face,
// so seams are kept. Faces without a pinned corner are copied unchanged (same winding).
PinnedRefinement refine_around_pinned(const TriMesh& mesh, const std::vector<int>& pinned,
                                      double pin_fraction = kPinSplitFraction);

// A per-vertex field of the input carried to the refined mesh (split points: interpolated along their edge).
Eigen::VectorXd refine_vertex_field(const PinnedRefinement& r, const Eigen::VectorXd& field);

}  // namespace shellmaps
