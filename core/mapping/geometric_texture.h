#pragma once
// Geometric textures (spec §8): a tile, a mesh in its own units over [0,1]^2 x [0,1], laid out
// in texture space — repeated over the UV domain with a tile size, or placed once over it —
// with w scaled to the shell's texture height, then its long edges subdivided to the local
// tet size (core/mesh/long_edge_subdivision.h). Each output vertex remembers where it came from
// (tile vertex and copy) so point data can be carried over.
#include "core/base/eigen_types.h"
#include "core/mesh/long_edge_subdivision.h"
#include "core/base/status.h"

namespace shellmaps {

// A box of texture space: the UV domain in (u, v) and the height range [w_lo, w_hi] = [0, H].
struct TextureDomain {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Ones();
};

struct TilingOptions {
  TextureDomain domain;
  // UV length of one tile side: copies at [i S, (i+1) S] x [j S, (j+1) S] for every (i, j)
  // meeting the domain (anchored at u = v = 0). 0: one copy, [0,1]^2 stretched over the domain.
  double tile_size = 0;
  // Texture-space length no edge may exceed after subdivision (spec §8); 0: no subdivision.
  double edge_tolerance = 0;
  long long max_copies = 1000000;
  long long max_triangles = 20000000;
};

struct GeometricTexture {
  Status status;
  MatrixX3d V;        // texture-space points
  MatrixX3i F;        // triangles (empty for a point-only tile)
  VertexOrigin origin;     // per output vertex, in terms of tile vertices (ids into the tile's V)
  Eigen::VectorXi copy;    // per output vertex: its copy, i + copies_u * j (row-major over v)
  Eigen::VectorXi face_origin;  // per output triangle: the tile face it is part of
  int copies_u = 0, copies_v = 0;
  long long copies() const { return static_cast<long long>(copies_u) * copies_v; }
};

// The bounding box of texture corners (t x 12): the UV domain and the w range of a shell.
TextureDomain texture_domain(const MatrixX12d& texture_corners);

// The median over the texture tets (t x 12) of each tet's shortest edge: the local tet size
// (the base triangles' size rather than the shell height), a default edge tolerance. 0 if no tets.
double median_texture_edge(const MatrixX12d& texture_corners);

// Lays the tile (V, F) out over options.domain and subdivides (see TilingOptions). Fails
// (InvalidArgument) on a negative or non-finite tile size, an empty or flat domain, more than
// max_copies copies, a face index out of range (named), or what subdivide_long_edges refuses.
GeometricTexture tile_geometric_texture(const MatrixX3d& V, const MatrixX3i& F, const TilingOptions& options);

}  // namespace shellmaps
