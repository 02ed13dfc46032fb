#pragma once
// Texture corners of the shell tets (spec §1): the (u, v, w) of every tet corner in the
// tet's point order, either intrinsic (the detached right prism of the tet's face, spec §3.1)
// or from the per-corner UVs with w = (l / k) H, H = h sigma, sigma = sqrt(sum A_uv / sum A_3d).
#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "core/texture/texture_space_kind.h"

namespace shellmaps {

struct TextureCorners {
  MatrixX12d corners;           // per tet: u v w of its 4 corners in its point order
  Eigen::VectorXi orientation;  // per tet: +1, or -1 for a tet of a mirrored UV chart
};

// sigma = sqrt(sum_t |A_uv(t)| / sum_t A_3d(t)) (spec §1), the UV-to-surface scale
// (1/length). Returns 0 when the mesh has no UVs or no area.
double uv_scale(const TriMesh& mesh);

// Texture corners of the shell tets T (global ids l n + i, prism_id = face) of a k-layer
// shell with absolute per-vertex heights h and global height `height` (both units of V).
// Intrinsic: corner (l, i) of face t is p_i^t(l) = v_i + (l/k) h_i n_t, orientation +1.
// UV: (u, v) of face t's corner at vertex i and w = l H / k, H = height * uv_scale(mesh);
// orientation = the sign of the face's UV chart (core/mesh/uv_charts.h). LSCM: the UVs of lscm(mesh)
// (core/texture/lscm.h), then as UV. Fails (InvalidArgument) for UV without per-corner UVs, with zero UV
// area, or with degenerate UV triangles (named, first one in Status::face); LSCM fails as lscm().
// Atlas: the UVs of compute_texture_atlas(mesh) with default options, then as UV.
Status texture_corners(const TriMesh& mesh, const Eigen::VectorXd& h, double height, int layers,
                       TextureSpaceKind kind, const MatrixX4i& T, const Eigen::VectorXi& prism_id, TextureCorners& out);

// The per-corner UVs (m x 6) that texture space LSCM or Atlas gives `mesh`: those of lscm(mesh) or
// of compute_texture_atlas(mesh) with default options, which texture_corners uses. They depend on
// the base mesh only, so a caller building several shells of one mesh can make them once and pass
// the mesh with them as 'uv'. Fails as lscm / compute_texture_atlas, the message prefixed with
// "texture space 'lscm': " / "'atlas': "; InvalidArgument for any other kind.
Status base_texture_uv(const TriMesh& mesh, TextureSpaceKind kind, MatrixX6d& uv);

}  // namespace shellmaps
