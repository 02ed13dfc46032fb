// Tests of core/texture/texture_charts.h: the charts recovered from a shell's texture corners are
// the mesh's UV charts (core/mesh/uv_charts.h) for every layer count.
#include "core/texture/texture_charts.h"

#include <gtest/gtest.h>

#include <map>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/mesh/uv_charts.h"

namespace shellmaps {
namespace {

double cx(const TriMesh& m, int f) { return (m.V(m.F(f, 0), 0) + m.V(m.F(f, 1), 0) + m.V(m.F(f, 2), 0)) / 3.0; }

// True when a and b are the same partition (labels may differ).
bool same_partition(const Eigen::VectorXi& a, const Eigen::VectorXi& b) {
  if (a.size() != b.size()) return false;
  std::map<int, int> ab, ba;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    ab.emplace(a[i], b[i]);
    if (ab[a[i]] != b[i]) return false;
    ba.emplace(b[i], a[i]);
    if (ba[b[i]] != a[i]) return false;
  }
  return true;
}

Shell shell_of(const TriMesh& m, TextureSpaceKind texture, int layers) {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.05;
  o.layers = layers;
  o.texture = texture;
  const ShellResult r = generate_shell(m, o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

TEST(TextureCharts, SeamedPatchGivesTheMeshUVCharts) {
  // A planar patch cut in UV along x = 0.5 and x = 0.75 (three charts, positions shared).
  TriMesh m = make_planar_patch(8, 3);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) m.UV(f, 2 * k) += (cx(m, f) > 0.5 ? 1.0 : 0.0) + (cx(m, f) > 0.75 ? 1.0 : 0.0);
  const UVCharts uv = compute_uv_charts(m);
  ASSERT_EQ(uv.count, 3);
  for (int layers : {1, 3}) {
    const Eigen::VectorXi c = texture_charts(shell_of(m, TextureSpaceKind::UV, layers));
    ASSERT_EQ(c.size(), m.num_faces());
    EXPECT_EQ(c.maxCoeff() + 1, 3) << layers;
    EXPECT_TRUE(same_partition(c, uv.face_chart)) << layers;
    EXPECT_EQ(c[0], 0);  // numbered from the lowest face of each chart
  }
}

TEST(TextureCharts, NoTextureCornersNoCharts) {
  Shell s = shell_of(make_icosphere(1), TextureSpaceKind::Intrinsic, 1);
  s.texture_corners.resize(0, 12);
  EXPECT_EQ(texture_charts(s).size(), 0);
}

}  // namespace
}  // namespace shellmaps
