#pragma once
// 2D texture stretch of a parameterization (Sander, Snyder, Gortler, Hoppe 2001, section 3):
// per triangle the L2 and Linf stretch of the map from UV to the surface, and per atlas the
// area-weighted L2 and the maximum Linf, normalized so that a uniformly scaled isometry is 1.
// Spec §7 (texture-space optimization; Sander et al. 2001).
#include "core/base/eigen_types.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct ChartStretch {
  Eigen::VectorXd face_l2;    // per face: sqrt((Gamma^2 + gamma^2) / 2), +inf when the UV area <= 0
  Eigen::VectorXd face_linf;  // per face: Gamma (largest singular value of d(surface)/d(uv)), +inf when UV area <= 0
  Eigen::VectorXd area_3d, area_2d;  // per face: surface area, signed UV area
  double l2_raw = 0;     // sqrt(sum A3 L2^2 / sum A3)
  double linf_raw = 0;   // max Linf
  double l2 = 0;         // normalized: l2_raw * sqrt(sum A2 / sum A3) (>= 1; 1 for a scaled isometry)
  double linf = 0;       // normalized: linf_raw * sqrt(sum A2 / sum A3)
  int flipped = 0;       // faces with UV area <= 0 (their stretch is +inf, and so is the atlas')
};

// Sander 2001 stretch of the per-corner UVs of the mesh (mesh.UV, m x 6) over its positions.
// For UV triangle (s_i, t_i) -> q_i, S_s = dq/ds and S_t = dq/dt; with a = S_s.S_s, b = S_s.S_t,
// c = S_t.S_t, Gamma^2, gamma^2 = ((a + c) +- sqrt((a - c)^2 + 4 b^2)) / 2. Without UVs every
// array is empty and the sums 0. Faces of zero 3D area count in nothing but the flipped test.
ChartStretch compute_chart_stretch(const TriMesh& mesh);

}  // namespace shellmaps
