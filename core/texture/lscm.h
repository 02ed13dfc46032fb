#pragma once
// Least-squares conformal map (Lévy et al. 2002) of a disk-topology triangle mesh to a single
// UV chart: the texture space 'lscm' (spec §1) for meshes without UVs, e.g. camelhead_11k.off.
#include <array>

#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct LSCMResult {
  Status status;
  Eigen::MatrixXd vertex_uv;     // n x 2 (u, v) per vertex (unreferenced vertices: 0, 0)
  MatrixX6d uv;                  // per-corner UVs (F x 6), the layout of TriMesh::UV
  std::array<int, 2> pinned{-1, -1};  // the two boundary vertices held at (0, 0) and (d, 0)
  int flipped_faces = 0;         // faces with negative UV area after orienting the chart
};

// Minimizes the conformal energy sum_t A_t |R90 grad u - grad v|^2 over piecewise-linear (u, v)
// with two boundary vertices pinned (the two farthest apart along the boundary, in 3D), so the
// map is unique; units of V (the pins are their 3D distance d apart). The chart is oriented so
// the total UV area is positive. Fails (InvalidMesh) naming the problem when the mesh is not a
// single manifold, oriented disk (closed, several components or boundary loops, genus > 0).
LSCMResult lscm(const TriMesh& mesh);

}  // namespace shellmaps
