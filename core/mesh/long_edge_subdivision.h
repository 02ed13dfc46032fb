#pragma once
// Subdivision of a triangle mesh until no edge is longer than a tolerance (spec §8: a
// geometric texture's edges are split to the local tet size so that its mapped triangles
// follow the tets they cross). Red-green refinement: every long edge is split at its midpoint
// (shared edges once, so the mesh stays conforming), triangles with 1, 2 or 3 split edges are
// cut into 2, 3 or 4 with their orientation kept; repeated until no edge is too long.
#include "core/base/eigen_types.h"
#include "core/base/status.h"

namespace shellmaps {

// Per output vertex: a convex combination of up to 3 input vertices (unused slots: id -1,
// weight 0), so that point data can be interpolated; `nearest` is the input vertex of largest weight.
struct VertexOrigin {
  MatrixX3i ids;
  RowMatrix<double, 3> weights;
  Eigen::VectorXi nearest;
};

struct SubdividedMesh {
  Status status;
  MatrixX3d V;
  MatrixX3i F;
  VertexOrigin origin;  // per row of V, in terms of the input vertices
  Eigen::VectorXi face_origin;  // per row of F: the input face it is part of
  int rounds = 0;       // refinement rounds made
};

// Splits the edges of (V, F) longer than `tolerance` (units of V) until none is. Input vertices
// keep their rows (0..n-1). tolerance <= 0 or not finite: InvalidArgument. More than
// `max_triangles` output triangles: InvalidArgument (the tolerance is too small for the mesh).
// A face index out of range: InvalidArgument naming the face.
SubdividedMesh subdivide_long_edges(const MatrixX3d& V, const MatrixX3i& F, double tolerance,
                                    long long max_triangles = 20000000);

}  // namespace shellmaps
