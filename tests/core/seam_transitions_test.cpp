// Tests of core/mapping/seam_transitions.h (spec §10): on a patch whose right half's UVs were moved by
// a rigid motion (optionally mirrored), every seam edge of the left chart carries any point by
// exactly that motion and the right chart's edges by its inverse; the outer boundary has no
// transition; a cylinder cut once is one chart meeting itself, its transitions translations
// by the whole period.
#include "core/mapping/seam_transitions.h"

#include <gtest/gtest.h>

#include <random>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "support/cut_cylinder.h"
#include "support/two_chart_patch.h"

namespace shellmaps {
namespace {

Shell uv_shell(const TriMesh& m) {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.texture = TextureSpaceKind::UV;
  const ShellResult r = generate_shell(m, o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

TEST(SeamTransitions, TwoChartsAreRelatedByTheMotionOfTheirUVs) {
  for (bool mirror : {false, true}) {
    const double angle = 1.1;
    const Eigen::Vector2d shift(3.0, -1.0);
    const SeamTransitions st = seam_transitions(uv_shell(test::two_chart_patch(6, angle, shift, mirror)));
    ASSERT_EQ(st.charts(), 2) << "mirror " << mirror;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 2.0);
    int seams = 0, boundary = 0;
    for (int c = 0; c < 2; ++c)
      for (const SeamEdge& e : st.edges[c]) {
        if (e.to_chart < 0) {
          ++boundary;
          continue;
        }
        ++seams;
        EXPECT_EQ(e.to_chart, 1 - c);
        EXPECT_EQ(e.mirror, mirror);
        for (int k = 0; k < 5; ++k) {
          const Eigen::Vector2d p(u(rng), u(rng));
          // Chart 0 holds the unmoved UVs: 0 -> 1 is the motion, 1 -> 0 its inverse.
          const Eigen::Vector2d expected = c == 0 ? test::move_uv(p, angle, shift, mirror) : p;
          const Eigen::Vector2d got = c == 0 ? e.apply(p) : e.apply(test::move_uv(p, angle, shift, mirror));
          EXPECT_NEAR((got - expected).norm(), 0.0, 1e-9) << "chart " << c << " mirror " << mirror;
        }
      }
    EXPECT_EQ(seams, 2 * 6);         // the 6 edges on x = 0.5, seen from both sides
    EXPECT_EQ(boundary, 4 * 6);      // the outer boundary
  }
}

TEST(SeamTransitions, CylinderCutOnceIsOneChartMeetingItselfByTranslations) {
  const int nu = 12, nv = 3;
  const TriMesh m = test::cut_cylinder(nu, nv);
  const SeamTransitions st = seam_transitions(uv_shell(m));
  ASSERT_EQ(st.charts(), 1);
  int seams = 0;
  for (const SeamEdge& e : st.edges[0]) {
    if (e.to_chart < 0) continue;
    ++seams;
    EXPECT_EQ(e.to_chart, 0);
    EXPECT_FALSE(e.mirror);
    EXPECT_NEAR(std::abs(e.factor - std::complex<double>(1, 0)), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(std::abs(e.offset.real()) - 1.0), 0.0, 1e-12);  // by a whole period
    EXPECT_NEAR(e.offset.imag(), 0.0, 1e-12);
    // Across the cut: a point just beyond u = 1 comes back just beyond u = 0, and vice versa.
    const double side = e.a.x() > 0.5 ? 1.0 : 0.0;
    EXPECT_NEAR(e.apply({side + (side > 0 ? 0.01 : -0.01), 0.4}).x(), side > 0 ? 0.01 : 0.99, 1e-12);
  }
  EXPECT_EQ(seams, 2 * nv);
}

}  // namespace
}  // namespace shellmaps
