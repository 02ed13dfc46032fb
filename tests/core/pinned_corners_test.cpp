// Pinned prism corners (spec §10): one tet per layer of each prism corner at a vertex of height
// 0 is a pinned tet, recognized from the shell alone; detection and stretch leave exactly those out.
#include "core/shell/pinned_corners.h"

#include <gtest/gtest.h>

#include "core/offset/extrusion_directions.h"
#include "core/mesh/procedural_meshes.h"
#include "core/validity/shell_intersections.h"
#include "core/stretch/tet_stretch.h"
#include "core/texture/texture_space.h"
#include "core/mesh/vertex_normals.h"

using namespace shellmaps;

TEST(PinnedCorners, OneTetPerLayerOfEachPinnedCornerIsLeftOut) {
  const TriMesh mesh = make_icosphere(2);
  const int n = mesh.num_vertices(), k = 2, p = 7;
  const ExtrusionDirections ed = extrusion_directions(mesh);
  ASSERT_TRUE(ed.status.ok());
  Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.05), s = Eigen::VectorXd::Ones(n);
  s[p] = 0;  // vertex p at height 0 in every layer
  Shell shell = extruded_shell(mesh, ed.d, h, k, s);
  std::vector<char> pinned(n, 0);
  pinned[p] = 1;
  // The same points as pin_layer_points gives from the full extrusion.
  MatrixX3d layers = extruded_shell(mesh, ed.d, h, k, Eigen::VectorXd::Ones(n)).X.bottomRows(k * n);
  pin_layer_points(mesh.V, pinned, k, layers);
  EXPECT_EQ(layers, shell.X.bottomRows(k * n));
  int valence = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) valence += (mesh.F.row(f).array() == p).any();
  const std::vector<char> mask = pinned_tet_mask(shell);
  int count = 0;
  for (int t = 0; t < shell.num_tets(); ++t) {
    bool has_edge = false;  // corners (l, p) and (l + 1, p) both in tet t
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) has_edge = has_edge || (shell.T(t, a) % n == p && shell.T(t, b) % n == p && a != b);
    EXPECT_EQ(mask[t] != 0, has_edge) << t;
    count += mask[t];
  }
  EXPECT_EQ(count, valence * k);
  EXPECT_EQ(pinned_shell_vertices(shell), pinned);
  const ShellIntersections det = detect_shell_intersections(shell);
  EXPECT_TRUE(det.valid());
  EXPECT_EQ(static_cast<int>(det.pinned_tets.size()), count);
  // Intrinsic texture corners at h_p = 0 collapse alike: the stretch leaves those tets out.
  Eigen::VectorXd th = h;
  th[p] = 0;
  TextureCorners tc;
  ASSERT_TRUE(texture_corners(mesh, th, 0.05, k, TextureSpaceKind::Intrinsic, shell.T, shell.prism_id, tc).ok());
  shell.texture_corners = tc.corners;
  const TetStretch st = compute_tet_stretch(shell);
  ASSERT_EQ(st.pinned.size(), mask.size());
  const GlobalStretch g = finalize_stretch(stretch_sums(st));
  EXPECT_EQ(g.inverted, 0);
  EXPECT_TRUE(std::isfinite(g.l2) && g.l2 >= 1.0) << g.l2;
  // UV texture: w = 0 at every corner over p; a texture left uncollapsed is not a pinned tet.
  MatrixX12d uvw = MatrixX12d::Ones(shell.num_tets(), 12);
  collapse_pinned_texture(pinned, n, shell.T, uvw);
  for (int t = 0; t < shell.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) EXPECT_EQ(uvw(t, 3 * q + 2), shell.T(t, q) % n == p ? 0.0 : 1.0);
  Shell raw = shell;
  raw.texture_corners.col(2).array() += 1.0;  // corner 0 moved in texture space only
  int kept = 0;
  for (int t = 0; t < raw.num_tets(); ++t) kept += mask[t] && !is_pinned_tet(raw, t, true) && is_pinned_tet(raw, t);
  EXPECT_GT(kept, 0);
}
