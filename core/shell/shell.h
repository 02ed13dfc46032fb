#pragma once
// A shell of k layers over a base mesh of n vertices and F faces (spec §1, §2).
// Points are layer-major: shell vertex (l, i) is row l*n + i of X, layer 0 is the
// base surface, layer k the offset surface S'. Tets are layer-major too:
// tet 3*(l*F + f) + j is the j-th tet (spec §2 order) of prism (f, l).
// texture_corners holds the (u, v, w) of each tet's 4 corners in the tet's point order.
// Tets are oriented so that their detached (intrinsic) reference volume is positive.
#include <string>

#include "core/base/eigen_types.h"

namespace shellmaps {

struct Shell {
  int base_vertices = 0;  // n
  int base_faces = 0;     // F
  int layers = 1;         // k
  double height = 0.0;    // requested global height h (absolute units)
  MatrixX3d X;            // (k+1) n x 3 shell points
  MatrixX4i T;            // 3 k F x 4 tets, global shell-vertex ids
  MatrixX12d texture_corners;  // 3 k F x 12, may be empty until a texture space is chosen
  Eigen::VectorXi prism_id;    // per tet: base face f
  Eigen::VectorXi layer;       // per tet: layer l of its prism (0..k-1)
  // Per tet: +1, or -1 where the texture tet comes from a mirrored UV chart (its texture
  // volume is negative by construction; inversion is judged against this sign). Empty = all +1.
  Eigen::VectorXi texture_orientation;

  int num_points() const { return static_cast<int>(X.rows()); }
  int num_tets() const { return static_cast<int>(T.rows()); }
  // Row of shell vertex (l, i).
  int point_id(int l, int i) const { return l * base_vertices + i; }
};

}  // namespace shellmaps
