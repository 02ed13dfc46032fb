// Tests of core/mapping/seam_mapping.h (spec §10): on a patch whose right half's UVs were moved away by
// a rigid motion (two charts, the shell map an isometry of each), a triangle strip laid across
// the seam in either chart's frame is torn (or, in the gap between the charts, lost) by the
// plain map, and mapped whole across the seam:
// no torn triangle, every corner lands exactly where the surface continues (the isometric
// image), so edge lengths do not jump at the seam; also for a mirrored chart. Where four charts
// meet at one vertex, a grid laid over that corner in one chart's frame continues isometrically
// into all four (points beyond the corner are carried around it chart by chart). On the atlas of
// a generated blob, a tiled spikes tile has no torn triangle and no stretched one at the seams.
#include "core/mapping/seam_mapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "core/generation/shell_generation.h"
#include "core/mapping/geometric_texture.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/face_rings.h"
#include "core/mesh/tile_meshes.h"
#include "core/shell/face_of_tet.h"
#include "support/two_chart_patch.h"

namespace shellmaps {
namespace {

TEST(SeamMapping, StripAcrossTheSeamIsMappedWholeAndIsometrically) {
  for (bool mirror : {false, true}) {
    const double angle = 0.7, h = 0.1;
    const Eigen::Vector2d shift(2.5, 1.5);
    ShellOptions o;
    o.method = OffsetMethod::Normal;
    o.height = h;
    o.texture = TextureSpaceKind::UV;
    const ShellResult r = generate_shell(test::two_chart_patch(6, angle, shift, mirror), o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ShellMap map;
    ASSERT_TRUE(map.build(r.shell).ok());
    // A grid of 7 x 13 points over x in [0.36, 0.66], y in [0.2, 0.8] at w = 0.4 H, triangulated,
    // once in chart 0's frame (UV = x, y) and once in chart 1's (the moved UVs).
    const int nx = 7, ny = 13;
    const double w = 0.4 * h;  // H = h: the motion keeps areas, sigma = 1
    MatrixX3d P(2 * nx * ny, 3), expected(2 * nx * ny, 3);
    MatrixX3i F(2 * 2 * (nx - 1) * (ny - 1), 3);
    int row = 0, tri = 0;
    for (int frame = 0; frame < 2; ++frame) {
      const int base = row;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i, ++row) {
          const Eigen::Vector2d p(0.36 + 0.05 * i, 0.2 + 0.05 * j);
          const Eigen::Vector2d q = frame == 0 ? p : test::move_uv(p, angle, shift, mirror);
          P.row(row) << q.x(), q.y(), w;
          expected.row(row) << p.x(), p.y(), w;
        }
      for (int j = 0; j + 1 < ny; ++j)
        for (int i = 0; i + 1 < nx; ++i) {
          const int a = base + j * nx + i, b = a + 1, c = a + nx + 1, d = a + nx;
          F.row(tri++) << a, b, c;
          F.row(tri++) << a, c, d;
        }
    }
    const MappedPoints plain = map.to_shell(P);
    ASSERT_TRUE(plain.status.ok());
    const SeamMappedTriangles s = map_across_seams(map, seam_transitions(r.shell), P, F, plain);
    ASSERT_TRUE(s.status.ok()) << s.status.message;
    // Straddling triangles (corners on both sides of x = 0.5) are what the plain map tears; those
    // wholly on the far side of the seam from their frame's chart lie between the charts (in
    // neither chart's UVs) and are lost.
    long long straddling = 0, beyond = 0;
    for (int f = 0; f < F.rows(); ++f) {
      int left = 0;
      for (int k = 0; k < 3; ++k) left += expected(F(f, k), 0) < 0.5;
      const bool frame0 = f < F.rows() / 2;
      straddling += left > 0 && left < 3;
      beyond += frame0 ? left == 0 : left == 3;
    }
    EXPECT_GT(straddling, 0);
    EXPECT_GT(beyond, 0);
    EXPECT_EQ(s.torn_before, straddling + beyond) << "mirror " << mirror;
    EXPECT_EQ(s.crossed, straddling + beyond);
    EXPECT_EQ(s.torn_after, 0);
    EXPECT_EQ(s.outside_triangles, 0);
    EXPECT_EQ(s.torn.sum(), 0);
    double worst = 0;
    for (int f = 0; f < s.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int out = s.F(f, k);
        ASSERT_GE(s.tet[out], 0);
        EXPECT_EQ(s.source[out], F(f, k));
        worst = std::max(worst, (s.points.row(out) - expected.row(F(f, k))).norm());
      }
    EXPECT_LT(worst, 1e-9) << "mirror " << mirror;
    // The plain map tears: some straddling triangle has an edge far longer than in texture space.
    double longest = 0;
    for (int f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        longest = std::max(longest, (plain.points.row(F(f, k)) - plain.points.row(F(f, (k + 1) % 3))).norm());
    EXPECT_GT(longest, 0.5);
  }
}

// The unit patch cut into four quadrant charts meeting at (0.5, 0.5), each quadrant's UVs moved
// by its own rigid motion (quadrant 0, lower left, kept).
TriMesh four_chart_patch(int nx, const double angle[4], const Eigen::Vector2d shift[4]) {
  TriMesh m = make_planar_patch(nx, nx);
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::RowVector3d c = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))) / 3.0;
    const int q = (c.x() > 0.5 ? 1 : 0) + (c.y() > 0.5 ? 2 : 0);
    if (q == 0) continue;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d uv = test::move_uv({m.UV(f, 2 * k), m.UV(f, 2 * k + 1)}, angle[q], shift[q], false);
      m.UV(f, 2 * k) = uv.x();
      m.UV(f, 2 * k + 1) = uv.y();
    }
  }
  return m;
}

TEST(SeamMapping, GridOverACornerWhereFourChartsMeetContinuesIntoAllFour) {
  const double angle[4] = {0.0, 0.9, -2.1, 2.6};
  const Eigen::Vector2d shift[4] = {{0, 0}, {3.0, 0.5}, {-1.0, 4.0}, {5.0, 5.0}};
  const double h = 0.1;
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = h;
  o.height_is_fraction = false;
  o.texture = TextureSpaceKind::UV;
  const ShellResult r = generate_shell(four_chart_patch(6, angle, shift), o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ShellMap map;
  ASSERT_TRUE(map.build(r.shell).ok());
  const SeamTransitions seams = seam_transitions(r.shell);
  ASSERT_EQ(seams.charts(), 4);
  // A 9 x 9 grid over [0.3, 0.7]^2 in quadrant 0's frame, skewed so that no point lies on a
  // seam: three quarters of it lie beyond chart 0, a quarter beyond its corner (0.5, 0.5).
  const int n = 9;
  MatrixX3d P(n * n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) P.row(j * n + i) << 0.3 + 0.05 * i + 0.003 * j, 0.3 + 0.05 * j + 0.002 * i, 0.4 * h;
  MatrixX3i F(2 * (n - 1) * (n - 1), 3);
  int tri = 0;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      F.row(tri++) << a, b, c;
      F.row(tri++) << a, c, d;
    }
  const MappedPoints plain = map.to_shell(P);
  const SeamMappedTriangles s = map_across_seams(map, seams, P, F, plain);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_GT(s.torn_before, F.rows() / 2);
  EXPECT_EQ(s.torn_after, 0);
  EXPECT_EQ(s.outside_triangles, 0);
  EXPECT_EQ(s.crossed, s.torn_before);
  // Every corner lands where the flat surface continues: at (x, y, w) itself (an isometry).
  std::vector<int> charts_hit(4, 0);
  double worst = 0;
  for (int f = 0; f < s.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int out = s.F(f, k);
      ASSERT_GE(s.tet[out], 0);
      ++charts_hit[static_cast<size_t>(seams.chart_of_tet[s.tet[out]])];
      worst = std::max(worst, (s.points.row(out) - P.row(F(f, k))).norm());
    }
  EXPECT_LT(worst, 1e-9);
  for (int c = 0; c < 4; ++c) EXPECT_GT(charts_hit[static_cast<size_t>(c)], 0) << "chart " << c;
}

// A normal-offset shell of `mesh` (height: ShellOptions::height) over its atlas, the built-in
// spikes tile laid over its texture domain in copies of `tile_size` (edges split to the median
// texture edge), that tiling's plain map and its map across the seams.
struct TiledAtlas {
  ShellResult r;
  GeometricTexture g;
  MappedPoints plain;
  SeamMappedTriangles s;
};

void tile_spikes_over_atlas(const TriMesh& mesh, double height, double tile_size, TiledAtlas& out) {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = height;
  o.texture = TextureSpaceKind::Atlas;
  out.r = generate_shell(mesh, o);
  ASSERT_TRUE(out.r.status.ok()) << out.r.status.message;
  ShellMap map;
  ASSERT_TRUE(map.build(out.r.shell, true, false).ok());
  const TriMesh spikes = make_spikes_tile();
  TilingOptions t;
  t.domain = texture_domain(out.r.shell.texture_corners);
  t.tile_size = tile_size;
  t.edge_tolerance = median_texture_edge(out.r.shell.texture_corners);
  out.g = tile_geometric_texture(spikes.V, spikes.F, t);
  ASSERT_TRUE(out.g.status.ok()) << out.g.status.message;
  out.plain = map.to_shell(out.g.V);
  out.s = map_across_seams(map, seam_transitions(out.r.shell), out.g.V, out.g.F, out.plain);
  ASSERT_TRUE(out.s.status.ok()) << out.s.status.message;
}

TEST(SeamMapping, TiledSpikesOnABlobAtlasHaveNoTornTriangle) {
  TiledAtlas a;
  ASSERT_NO_FATAL_FAILURE(tile_spikes_over_atlas(make_implicit_blob(), ShellOptions{}.height, 0.2, a));
  const GeometricTexture& g = a.g;
  const MappedPoints& plain = a.plain;
  const SeamMappedTriangles& s = a.s;
  EXPECT_GT(s.torn_before, 1000);
  EXPECT_EQ(s.torn_after, 0);
  EXPECT_GT(s.crossed, 1000);
  // Carried triangles with a corner in a chart are stretched no more than those inside one chart
  // (no corner is sent far away): per triangle, its longest shell-space edge over its longest
  // texture-space edge. (Those wholly between charts, carried by their neighbours' chart, are
  // stretched more near chart corners whose UV angles do not add up to a full turn.)
  double in_chart = 0, carried = 0;
  for (int f = 0; f < g.F.rows(); ++f) {
    if (s.torn[f]) continue;
    double shell_edge = 0, texture_edge = 0;
    int located = 0;
    for (int k = 0; k < 3; ++k) {
      shell_edge = std::max(shell_edge, (s.points.row(s.F(f, k)) - s.points.row(s.F(f, (k + 1) % 3))).norm());
      texture_edge = std::max(texture_edge, (g.V.row(g.F(f, k)) - g.V.row(g.F(f, (k + 1) % 3))).norm());
      located += plain.tet[g.F(f, k)] >= 0;
    }
    if (located == 0) continue;
    double& worst = s.F.row(f) != g.F.row(f) ? carried : in_chart;
    worst = std::max(worst, shell_edge / texture_edge);
  }
  EXPECT_GT(in_chart, 0);
  EXPECT_GT(carried, 0);
  EXPECT_LT(carried, 1.5 * in_chart);
}

TEST(SeamMapping, NoWholeTriangleSpansTheTorusKnotsHole) {
  // The atlas of a knotted tube has many charts packed side by side. Each corner of a tile
  // triangle deep in the gap between two charts is carried over the seam edge nearest to it in
  // UV, which is not always the seam the triangle crosses: corners of one triangle can land on
  // different strands of the knot. Such triangles, once reported whole, spanned the knot's hole
  // as slabs. Every triangle left whole must have its corners on base faces near each other:
  // within a few face rings (tile triangles are split to about the texture tets' size). The
  // others are torn, and counted (far_apart).
  const TriMesh knot = make_torus_knot(0.55, 120, 12);
  TiledAtlas a;
  ASSERT_NO_FATAL_FAILURE(tile_spikes_over_atlas(knot, 0.05, 0.08, a));
  const ShellResult& r = a.r;
  const GeometricTexture& g = a.g;
  const SeamMappedTriangles& s = a.s;
  EXPECT_GT(s.crossed, 1000);
  // Tile triangles are split to about the texture tets' size: a whole one's corners lie on base
  // faces a ring or two apart (across a seam too).
  std::vector<std::array<int, 3>> faces(static_cast<size_t>(knot.num_faces()));
  for (int f = 0; f < knot.num_faces(); ++f) faces[static_cast<size_t>(f)] = {knot.F(f, 0), knot.F(f, 1), knot.F(f, 2)};
  FaceRings rings(std::move(faces));
  long long far_apart = 0;
  for (int f = 0; f < g.F.rows(); ++f) {
    if (s.torn[f]) continue;
    const int a = face_of_tet(r.shell, s.tet[s.F(f, 0)]);
    for (int k = 1; k < 3; ++k) far_apart += !rings.within(a, face_of_tet(r.shell, s.tet[s.F(f, k)]), 4);
  }
  EXPECT_GT(s.far_apart, 0);  // the knot's atlas has such triangles: they were made torn
  EXPECT_EQ(far_apart, 0);
}

TEST(SeamMapping, BadTriangleIndexFails) {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.texture = TextureSpaceKind::UV;
  const ShellResult r = generate_shell(test::two_chart_patch(2, 0.0, {2.0, 0.0}, false), o);
  ASSERT_TRUE(r.status.ok());
  ShellMap map;
  ASSERT_TRUE(map.build(r.shell).ok());
  MatrixX3d P(3, 3);
  P << 0.1, 0.1, 0.05, 0.2, 0.1, 0.05, 0.1, 0.2, 0.05;
  MatrixX3i F(1, 3);
  F << 0, 1, 3;
  const SeamMappedTriangles s = map_across_seams(map, seam_transitions(r.shell), P, F, map.to_shell(P));
  EXPECT_FALSE(s.status.ok());
  EXPECT_NE(s.status.message.find("triangle 0"), std::string::npos) << s.status.message;
}

}  // namespace
}  // namespace shellmaps
