// Tests of core/texture/texture_atlas.h: packed atlases checked independently of the code that
// built them: no two UV triangles overlap (exact predicates), every face positively
// oriented, UVs in [0, 1]^2, charts separated by the gutter, one texel density, chart
// stretch under the bound (recomputed per chart), and the reported figures recomputed.
#include "core/texture/texture_atlas.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/stretch/chart_stretch.h"
#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/stretch/tet_stretch.h"
#include "core/mesh/uv_charts.h"
#include "core/mesh/uv_overlaps.h"

namespace shellmaps {
namespace {

// The unit cube, 2 triangles per side, outward.
TriMesh make_cube12() {
  TriMesh m;
  m.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) m.V.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5;
  return m;
}

TriMesh with_uv_of(const TriMesh& m) {
  TriMesh t = m;
  t.UV = compute_texture_atlas(m).uv;
  return t;
}

TriMesh with_uv(const TriMesh& m, const MatrixX6d& uv) {
  TriMesh t = m;
  t.UV = uv;
  return t;
}

// Every property a packed atlas must have, checked from its UVs alone.
void expect_valid_atlas(const TriMesh& mesh, const TextureAtlas& a, const TextureAtlasOptions& o) {
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_EQ(a.uv.rows(), mesh.num_faces());
  const TriMesh t = with_uv(mesh, a.uv);
  EXPECT_GE(a.uv.minCoeff(), 0.0);
  EXPECT_LE(a.uv.maxCoeff(), 1.0);
  const UVOverlaps ov = find_uv_overlaps(t, 10);
  EXPECT_TRUE(ov.pairs.empty()) << "faces " << ov.pairs[0][0] << " and " << ov.pairs[0][1] << " overlap in UV";
  EXPECT_TRUE(ov.degenerate.empty());
  double sum_uv = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    EXPECT_GT(signed_uv_area(t, f), 0.0) << "face " << f << " is not positively oriented";
    sum_uv += signed_uv_area(t, f);
  }
  EXPECT_NEAR(a.packing_efficiency, sum_uv, 1e-9);
  EXPECT_GT(a.packing_efficiency, 0.0);
  EXPECT_LE(a.packing_efficiency, 1.0);
  // The charts seen in the UVs (seams) are the atlas' charts.
  const UVCharts uc = compute_uv_charts(t);
  EXPECT_EQ(uc.count, a.charts);
  std::map<int, int> relabel;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    auto it = relabel.emplace(a.face_chart[f], uc.face_chart[f]).first;
    EXPECT_EQ(it->second, uc.face_chart[f]) << f;
  }
  // Per chart: stretch under the bound (when splitting was not capped), one texel density,
  // axis-aligned bounds for the gutter test.
  std::vector<std::vector<int>> faces(static_cast<size_t>(a.charts));
  for (int f = 0; f < mesh.num_faces(); ++f) faces[a.face_chart[f]].push_back(f);
  std::vector<Eigen::Vector4d> box(static_cast<size_t>(a.charts));
  double density = -1;
  for (int c = 0; c < a.charts; ++c) {
    TriMesh sub;
    sub.V = mesh.V;
    sub.F.resize(static_cast<int>(faces[c].size()), 3);
    sub.UV.resize(static_cast<int>(faces[c].size()), 6);
    box[c] << 2, 2, -1, -1;
    for (size_t k = 0; k < faces[c].size(); ++k) {
      sub.F.row(static_cast<int>(k)) = mesh.F.row(faces[c][k]);
      sub.UV.row(static_cast<int>(k)) = a.uv.row(faces[c][k]);
      for (int j = 0; j < 3; ++j) {
        box[c][0] = std::min(box[c][0], a.uv(faces[c][k], 2 * j));
        box[c][1] = std::min(box[c][1], a.uv(faces[c][k], 2 * j + 1));
        box[c][2] = std::max(box[c][2], a.uv(faces[c][k], 2 * j));
        box[c][3] = std::max(box[c][3], a.uv(faces[c][k], 2 * j + 1));
      }
    }
    const ChartStretch s = compute_chart_stretch(sub);
    if (o.max_charts == 0) {
      EXPECT_LE(s.l2, o.max_stretch + 1e-9) << "chart " << c;
    }
    const double d = s.area_2d.sum() / s.area_3d.sum();
    if (density < 0) density = d;
    EXPECT_NEAR(d, density, 1e-9 * density) << "chart " << c;
  }
  for (int c = 0; c < a.charts; ++c)
    for (int e = c + 1; e < a.charts; ++e) {
      const double gap = std::max({box[e][0] - box[c][2], box[c][0] - box[e][2], box[e][1] - box[c][3], box[c][1] - box[e][3]});
      EXPECT_GE(gap, o.gutter * (1 - 1e-9)) << "charts " << c << " and " << e;
    }
  const ChartStretch all = compute_chart_stretch(t);
  EXPECT_NEAR(a.l2_stretch_2d, all.l2, 1e-12);
  EXPECT_NEAR(a.linf_stretch_2d, all.linf, 1e-12);
  EXPECT_GE(a.l2_stretch_2d, 1.0 - 1e-12);
  if (o.max_charts == 0) {
    EXPECT_LE(a.l2_stretch_2d, o.max_stretch + 1e-9);
  }
}

TEST(TextureAtlas, CubeGetsAtMostSixChartsWithStretchOne) {
  const TriMesh m = make_cube12();
  const TextureAtlasOptions o;
  const TextureAtlas a = compute_texture_atlas(m, o);
  expect_valid_atlas(m, a, o);
  EXPECT_LE(a.charts, 6);
  EXPECT_NEAR(a.l2_stretch_2d, 1.0, 1e-9);
  EXPECT_NEAR(a.linf_stretch_2d, 1.0, 1e-9);
  EXPECT_EQ(a.stretch_splits, 0);
}

TEST(TextureAtlas, SphereChartsMeetTheStretchBound) {
  const TriMesh m = make_icosphere(3);
  for (double bound : {1.05, 1.2}) {
    TextureAtlasOptions o;
    o.max_stretch = bound;
    const TextureAtlas a = compute_texture_atlas(m, o);
    expect_valid_atlas(m, a, o);
    EXPECT_LE(a.max_chart_l2, bound);
    EXPECT_GT(a.charts, 1);
  }
}

TEST(TextureAtlas, TighterBoundGivesMoreChartsAndLowerStretch) {
  const TriMesh m = make_icosphere(3);
  TextureAtlasOptions loose, tight;
  loose.max_normal_deviation_deg = tight.max_normal_deviation_deg = 90;  // large caps, stretched
  loose.max_stretch = 1.5;
  tight.max_stretch = 1.01;
  const TextureAtlas a = compute_texture_atlas(m, loose), b = compute_texture_atlas(m, tight);
  ASSERT_TRUE(a.status.ok() && b.status.ok());
  EXPECT_GT(b.charts, a.charts);
  EXPECT_LT(b.l2_stretch_2d, a.l2_stretch_2d);
}

TEST(TextureAtlas, MaxChartsCapsTheStretchSplits) {
  const TriMesh m = make_icosphere(3);
  TextureAtlasOptions o;
  o.max_stretch = 1.0;  // unreachable: only the cap stops the splitting
  o.max_normal_deviation_deg = 90;
  o.max_charts = 12;
  const TextureAtlas a = compute_texture_atlas(m, o);
  expect_valid_atlas(m, a, o);
  EXPECT_LE(a.charts, 12);
  EXPECT_GE(a.charts, 11);  // each split adds at least one chart; it stops only at the cap
  EXPECT_GT(a.stretch_splits, 0);
}

TEST(TextureAtlas, TorusBlobAndBumpySphereGetValidAtlases) {
  for (const TriMesh& m : {make_torus(1.0, 0.35, 40, 16), make_implicit_blob(16), make_bumpy_sphere(3)}) {
    const TextureAtlasOptions o;
    const TextureAtlas a = compute_texture_atlas(m, o);
    expect_valid_atlas(m, a, o);
  }
}

TEST(TextureAtlas, WithoutRotationAndGutterStillValid) {
  const TriMesh m = make_torus(1.0, 0.35, 24, 12);
  TextureAtlasOptions o;
  o.rotate_charts = false;
  o.gutter = 0.0;
  expect_valid_atlas(m, compute_texture_atlas(m, o), o);
}

TEST(TextureAtlas, PlanarPatchIsOneIsometricChart) {
  const TriMesh m = make_planar_patch(9, 4, 3.0, 1.0);
  const TextureAtlasOptions o;
  const TextureAtlas a = compute_texture_atlas(m, o);
  expect_valid_atlas(m, a, o);
  EXPECT_EQ(a.charts, 1);
  EXPECT_NEAR(a.l2_stretch_2d, 1.0, 1e-9);
  // A 3 x 1 rectangle in a square: efficiency 1/3 less the gutter.
  EXPECT_NEAR(a.packing_efficiency, 1.0 / 3.0, 0.02);
}

TEST(TextureAtlas, ApplyWritesTheUVs) {
  TriMesh m = make_icosphere(2);
  TextureAtlas a;
  ASSERT_TRUE(apply_texture_atlas(m, {}, &a).ok());
  ASSERT_TRUE(m.has_uv());
  EXPECT_EQ(m.UV, a.uv);
}

TEST(TextureAtlas, BadInputIsRefusedNamingTheProblem) {
  const TriMesh m = make_icosphere(1);
  TextureAtlasOptions o;
  o.max_stretch = 0.5;
  EXPECT_EQ(compute_texture_atlas(m, o).status.code, StatusCode::InvalidArgument);
  o = {};
  o.max_charts = -1;
  EXPECT_EQ(compute_texture_atlas(m, o).status.code, StatusCode::InvalidArgument);
  o = {};
  o.gutter = 0.5;
  EXPECT_EQ(compute_texture_atlas(m, o).status.code, StatusCode::InvalidArgument);
  TriMesh bad = m;
  bad.F(3, 1) = bad.F(3, 0);  // a repeated index
  const TextureAtlas a = compute_texture_atlas(bad);
  EXPECT_EQ(a.status.code, StatusCode::InvalidMesh);
  EXPECT_NE(a.status.message.find("face 3"), std::string::npos) << a.status.message;
  EXPECT_EQ(a.uv.rows(), 0);
}

TEST(TextureAtlas, TextureSpaceAtlasIsTheUVSpaceOfTheAtlas) {
  // A closed torus has no UVs and no single disk chart: 'atlas' gives it a UV texture space.
  const TriMesh m = make_torus(1.0, 0.35, 32, 12);
  TextureSpaceKind parsed;
  ASSERT_TRUE(parse_texture_space("atlas", parsed));
  EXPECT_EQ(parsed, TextureSpaceKind::Atlas);
  EXPECT_STREQ(to_string(TextureSpaceKind::Atlas), "atlas");
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.02;
  o.texture = TextureSpaceKind::Atlas;
  const ShellResult a = generate_shell(m, o);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  const TriMesh with_uv = with_uv_of(m);
  o.texture = TextureSpaceKind::UV;
  const ShellResult b = generate_shell(with_uv, o);
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  EXPECT_EQ(a.shell.texture_corners, b.shell.texture_corners);
  EXPECT_EQ(a.shell.texture_orientation, b.shell.texture_orientation);
  // Every texture tet is positively oriented: no inverted tet from the texture side.
  const TetStretch s = compute_tet_stretch(a.shell);
  EXPECT_EQ(stretch_sums(s).inverted, 0);
  // A non-manifold mesh is refused, naming the texture space.
  TriMesh bad = m;
  bad.F(5, 2) = bad.F(5, 1);
  o.texture = TextureSpaceKind::Atlas;
  const ShellResult c = generate_shell(bad, o);
  EXPECT_FALSE(c.status.ok());
}

}  // namespace
}  // namespace shellmaps
