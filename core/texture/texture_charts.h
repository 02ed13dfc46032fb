#pragma once
// The texture charts of a shell, recovered from its tets alone: two base faces are in one
// chart when they share a base edge whose two corners have the same (u, v) in both faces'
// layer-0 texture corners (as core/mesh/uv_charts.h does for a mesh's per-corner UVs). Meant for
// UV texture spaces (uv, lscm, atlas); the detached prisms of the intrinsic space share a
// reference placement, so there faces may join where their corners coincide by chance.
// Used to tell a mapped triangle that stays in one chart from one that spans two.
// Spec §1 (texture space, seams) and §10 (seam transitions).
#include <array>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/shell/shell.h"

namespace shellmaps {

// Per base face: its three base vertices (ids < n) and their (u, v), read from the layer-0
// prism's tets (tet 3 f + j, spec §2). A malformed prism gets negative ids (no edge matches).
struct BaseFaceUVs {
  std::vector<std::array<int, 3>> verts;
  std::vector<std::array<Eigen::Vector2d, 3>> uv;
  // The (u, v) of base vertex v in face f (zero if v is not a corner of f).
  Eigen::Vector2d uv_of(int f, int v) const;
};
BaseFaceUVs base_face_uvs(const Shell& shell);

// Per base face: its chart, numbered 0.. in order of the lowest face of each chart. Empty
// when the shell has no texture corners.
Eigen::VectorXi texture_charts(const Shell& shell);

}  // namespace shellmaps
