#pragma once
// Carrying a tile's own per-corner UVs (u0 v0 u1 v1 u2 v2 per triangle, as the OBJ reader
// gives them) onto the triangles of its laid-out, subdivided and seam-mapped copies (spec §8),
// so that the mapped geometry keeps the texture coordinates its author gave it. Each output
// corner is a point that long-edge subdivision placed on its tile face (VertexOrigin: up to
// three tile vertices and weights); its UV is the same combination of that face's corner UVs.
#include "core/base/eigen_types.h"
#include "core/mesh/long_edge_subdivision.h"
#include "core/base/status.h"

namespace shellmaps {

// tile_F (m x 3) and tile_uv (m x 6): the tile's triangles and their corner UVs. out_F: the
// output triangles over output points; face_origin: per output triangle, its tile face;
// point_source: per output point, the row of `origin` it is an image of (identity when empty).
// Fails (InvalidArgument, naming the output triangle) on an index out of range or a corner whose
// origin is not on its tile face; `uv` is then empty.
Status transfer_corner_uvs(const MatrixX3i& tile_F, const MatrixX6d& tile_uv, const MatrixX3i& out_F,
                           const Eigen::VectorXi& face_origin, const VertexOrigin& origin,
                           const Eigen::VectorXi& point_source, MatrixX6d& uv);

}  // namespace shellmaps
