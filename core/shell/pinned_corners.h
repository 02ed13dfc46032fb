#pragma once
// Pinned prism corners (spec §10): a base vertex without a valid extrusion direction keeps
// height 0 in shell and texture space, so each prism layer with that corner has one tet with
// the zero edge (x, x') ("pinned tet"); it is left out of the positivity test and the stretch.
#include <vector>

#include "core/base/eigen_types.h"
#include "core/shell/shell.h"

namespace shellmaps {

// Layer points (k n x 3, row (l - 1) n + i) of every pinned vertex set to its base position V_i.
void pin_layer_points(const MatrixX3d& V, const std::vector<char>& pinned, int layers, MatrixX3d& layer_points);

// Texture corners (t x 12, (u, v, w) per tet corner) with w = 0 at every corner over a pinned vertex.
void collapse_pinned_texture(const std::vector<char>& pinned, int base_vertices, const MatrixX4i& T,
                             MatrixX12d& corners);

// True when tet t has two corners over one base vertex at exactly the same shell point (a zero
// vertical edge): the tet of a pinned prism corner. Known from the shell alone (a .vtu too).
// texture_too: and those two corners have the same texture coordinates (collapsed alike).
bool is_pinned_tet(const Shell& shell, Eigen::Index t, bool texture_too = false);

// Per tet: is_pinned_tet (all zero when none is).
std::vector<char> pinned_tet_mask(const Shell& shell, bool texture_too = false);

// Per base vertex: 1 where its offset points coincide with the base point on every layer.
std::vector<char> pinned_shell_vertices(const Shell& shell);

}  // namespace shellmaps
