#pragma once
// How far the seams of a UV layout are from being symmetries of the tiling (spec §10, a
// seamless atlas): the tiling by squares of side S anchored at u = v = 0 is kept by
// z -> i^k z + S (m + i n) (rotations by 90 degrees, translations by whole tiles). A seam
// edge with corners u_A0, u_A1 on one side and u_B0, u_B1 on the other is matched by the
// nearest such symmetry (k from the angle between the two copies of the edge, (m, n) rounded
// from the mean translation); its residual is the larger of |u_Bj - i^k u_Aj - S (m + i n)|
// over its two ends, in tile units (0: the tile pattern continues across the seam).
#include <vector>

#include "core/base/eigen_types.h"

namespace shellmaps {

// One seam edge (a base edge whose two faces disagree in UV at one of its ends).
struct SeamEdgeUV {
  int face_a = -1, face_b = -1;     // the faces on either side
  int v0 = -1, v1 = -1;             // its base vertices
  Eigen::Vector2d a0, a1, b0, b1;   // the UVs of v0, v1 in face_a and face_b
};

// The seam edges of per-corner UVs (F n x 3 over vertices, UV n x 6 as TriMesh::UV), each
// once; edges with one face or more than two are not seams.
std::vector<SeamEdgeUV> seam_edges_of(const MatrixX3i& F, const MatrixX6d& UV);

struct SeamResidual {
  int seam_edges = 0;
  double max = 0, mean = 0;  // over the seam edges, in tile units
  std::vector<double> per_edge;
};

// The residual of every seam edge of (F, UV) against the tiling by squares of side tile > 0.
SeamResidual seam_residual(const MatrixX3i& F, const MatrixX6d& UV, double tile);

// The residual of one seam edge (see above), and its rotation k (0..3).
double seam_edge_residual(const SeamEdgeUV& e, double tile, int* k = nullptr);

}  // namespace shellmaps
