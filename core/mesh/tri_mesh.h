#pragma once
// The base surface S over plain arrays (spec §1): shared positions V (n x 3),
// oriented triangles F (m x 3, right-hand-rule normal), and optional per-corner
// texture coordinates UV (m x 6: u,v of corners 0,1,2) so that UV seams survive
// while positions stay shared.
#include "core/base/eigen_types.h"

namespace shellmaps {

struct TriMesh {
  MatrixX3d V;
  MatrixX3i F;
  MatrixX6d UV;  // 0 rows when the mesh has no texture coordinates

  int num_vertices() const { return static_cast<int>(V.rows()); }
  int num_faces() const { return static_cast<int>(F.rows()); }
  bool has_uv() const { return UV.rows() > 0 && UV.rows() == F.rows(); }
};

}  // namespace shellmaps
