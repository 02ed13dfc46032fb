// Pinned prism corners (spec §10).
#include "core/shell/pinned_corners.h"

#include <algorithm>

namespace shellmaps {

void pin_layer_points(const MatrixX3d& V, const std::vector<char>& pinned, int layers, MatrixX3d& layer_points) {
  const Eigen::Index n = V.rows();
  if (static_cast<Eigen::Index>(pinned.size()) != n || layer_points.rows() != layers * n) return;
  for (Eigen::Index i = 0; i < n; ++i)
    if (pinned[static_cast<size_t>(i)])
      for (int l = 0; l < layers; ++l) layer_points.row(l * n + i) = V.row(i);
}

void collapse_pinned_texture(const std::vector<char>& pinned, int base_vertices, const MatrixX4i& T,
                             MatrixX12d& corners) {
  if (static_cast<int>(pinned.size()) != base_vertices || corners.rows() != T.rows()) return;
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int q = 0; q < 4; ++q)
      if (pinned[static_cast<size_t>(T(t, q) % base_vertices)]) corners(t, 3 * q + 2) = 0.0;
}

bool is_pinned_tet(const Shell& shell, Eigen::Index t, bool texture_too) {
  const int n = shell.base_vertices;
  const bool tc = texture_too && shell.texture_corners.rows() == shell.T.rows();
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      const int ga = shell.T(t, a), gb = shell.T(t, b);
      if (ga == gb || ga % n != gb % n || shell.X.row(ga) != shell.X.row(gb)) continue;
      if (!texture_too) return true;
      return tc && shell.texture_corners.row(t).segment<3>(3 * a) == shell.texture_corners.row(t).segment<3>(3 * b);
    }
  return false;
}

std::vector<char> pinned_tet_mask(const Shell& shell, bool texture_too) {
  std::vector<char> mask(static_cast<size_t>(shell.num_tets()), 0);
  if (shell.base_vertices <= 0) return mask;
  for (Eigen::Index t = 0; t < shell.T.rows(); ++t) mask[static_cast<size_t>(t)] = is_pinned_tet(shell, t, texture_too);
  return mask;
}

std::vector<char> pinned_shell_vertices(const Shell& shell) {
  const int n = shell.base_vertices;
  std::vector<char> out(static_cast<size_t>(std::max(n, 0)), 0);
  if (n <= 0 || shell.X.rows() != static_cast<Eigen::Index>(shell.layers + 1) * n) return out;
  for (int i = 0; i < n; ++i) {
    bool all = shell.layers >= 1;
    for (int l = 1; l <= shell.layers && all; ++l) all = shell.X.row(static_cast<Eigen::Index>(l) * n + i) == shell.X.row(i);
    out[static_cast<size_t>(i)] = all;
  }
  return out;
}

}  // namespace shellmaps
