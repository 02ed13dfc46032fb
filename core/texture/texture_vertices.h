#pragma once
// The texture vertices of a layered texture space (spec §1: w_l = (l / k) H on layer l; spec §7
// moves them): the groups of tet corners with one (chart, layer, base vertex), charts joined
// across base edges whose two layer-0 corners agree in (u, v) exactly, and which of them lie on
// a chart boundary (held still). Used by core/texture/texture_optimizer.h.
#include <array>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/shell/shell.h"

namespace shellmaps {

struct TetCorner {
  int tet, q;  // corner q (0..3) of tet `tet`
};

struct TextureVertices {
  Status status;
  std::vector<std::vector<TetCorner>> corners;  // per movable texture vertex: the tet corners it is
  std::vector<int> layer;                       // per movable texture vertex: its layer l >= 1
  std::vector<std::array<double, 2>> uv;        // per movable texture vertex: its (u, v)
  std::vector<double> radius;     // per movable texture vertex: radius x its mean UV distance to the other corners of its layer in its tets
  int charts = 0;                 // UV charts found from the layer-0 corners
  int fixed_boundary = 0;         // upper-layer texture vertices kept because they lie on a chart boundary
};

// Fails (InvalidArgument, naming the tet) when a tet has an out-of-range point id or a corner off
// its layer's plane w = w_l (the texture space is not layered, e.g. intrinsic). Needs
// shell.texture_corners (t x 12) and consistent base counts (checked by the caller).
Status check_layered_texture(const Shell& shell);

// The movable texture vertices of layer k (all_layers: of layers 1..k) from the corners TC of
// `shell` (t x 12), with their search radius in units of their mean incident UV edge length. A chart meeting itself along a seam holds its seam vertices. Fails
// (InvalidArgument, naming the tets and the vertex) when the corners of one texture vertex disagree.
TextureVertices find_texture_vertices(const Shell& shell, const MatrixX12d& TC, bool all_layers, double radius);

}  // namespace shellmaps
