// Tests of core/mapping/seam_mapping.h (spec §10): on a patch whose right half's UVs were moved away by
// a rigid motion (two charts, the shell map an isometry of each), a triangle strip laid across
// the seam in either chart's frame is torn (or, in the gap between the charts, lost) by the
// plain map, and mapped whole across the seam:
// no torn triangle, every corner lands exactly where the surface continues (the isometric
// image), so edge lengths do not jump at the seam; also for a mirrored chart.
#include "core/mapping/seam_mapping.h"

#include <gtest/gtest.h>

#include "core/generation/shell_generation.h"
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
