// Tests of core/texture/field_cones.h (spec §10): on LSCM atlases of a bumpy sphere and a torus,
// the quarter turns the cross field gives the seams (and the cuts through its singularities
// inside charts) close around every vertex except the field's singularities, where they add up
// to the field's index mod 4 (recounted here from the turns alone); the seam constraints see as
// many cones; no edge inside a cut chart jumps; a torus gets no cone; a smoothing length whose
// fields fail gives none.
#include "core/texture/field_cones.h"

#include <gtest/gtest.h>

#include <set>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/uv_charts.h"
#include "core/texture/seam_constraints.h"
#include "core/texture/seamless_atlas.h"
#include "core/texture/seamless_solve.h"
#include "core/texture/texture_atlas.h"

namespace shellmaps {
namespace {

// Per vertex, the turns crossed counterclockwise around it (0 where no seam or cut passes).
std::vector<int> holonomy(const TriMesh& m, const SeamTurns& turns) {
  std::vector<int> h(static_cast<size_t>(m.num_vertices()), 0);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) {
      const int v = m.F(f, j), w = m.F(f, (j + 2) % 3);  // f's edge w -> v, crossed ccw about v
      for (int g = 0; g < m.num_faces(); ++g)
        for (int l = 0; l < 3; ++l) {
          if (g == f || m.F(g, l) != v || m.F(g, (l + 1) % 3) != w) continue;
          auto it = turns.turn.find({f, g});
          if (it != turns.turn.end()) h[static_cast<size_t>(v)] += it->second;
          else if ((it = turns.turn.find({g, f})) != turns.turn.end()) h[static_cast<size_t>(v)] -= it->second;
        }
    }
  for (int& x : h) x = ((x % 4) + 4) % 4;
  return h;
}

void expect_cones_at_singularities(TriMesh m, bool curvature, size_t singularities, const char* what) {
  ASSERT_TRUE(apply_texture_atlas(m).ok()) << what;
  CrossFieldOptions o;
  o.align_to_curvature = curvature;
  const CrossField field = smoothest_cross_field(m, o);
  ASSERT_TRUE(field.status.ok()) << what;
  EXPECT_EQ(field.singularities.size(), singularities) << what;
  const UVCharts charts = compute_uv_charts(m);
  const FieldCones c = field_cones(m, charts.face_chart, charts.count, field);
  EXPECT_EQ(c.inconsistent_edges, 0) << what;
  EXPECT_EQ(c.chart_rotation.size(), static_cast<size_t>(charts.count)) << what;
  const std::vector<int> h = holonomy(m, c.turns);
  std::set<int> cones;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (h[static_cast<size_t>(v)] != 0) {
      cones.insert(v);
      EXPECT_EQ(h[static_cast<size_t>(v)], ((field.index[v] % 4) + 4) % 4) << what << " vertex " << v;
    }
  EXPECT_EQ(cones, std::set<int>(field.singularities.begin(), field.singularities.end())) << what;
  EXPECT_EQ(seam_constraints(m, m.UV, &c.turns).cones, static_cast<int>(singularities)) << what;
}

TEST(FieldCones, TheSeamTurnsCloseExceptAtTheFieldsSingularities) {
  expect_cones_at_singularities(make_bumpy_sphere(2), false, 8, "bumpy sphere");
  expect_cones_at_singularities(make_torus(1.0, 0.4, 32, 16), true, 0, "torus");
}

TEST(FieldCones, ASmoothingWhoseFieldsFailGivesNoField) {
  // A coarse bumpy sphere at a tile of half its radius: at one of the smoothing lengths both
  // fields fail; cone_fields gave an empty field there, which field_cones read past its end.
  TriMesh m = make_bumpy_sphere(2);
  ASSERT_TRUE(apply_texture_atlas(m).ok());
  const SeamlessAtlas s = seamless_atlas(m, 0.5);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_GE(s.cone_attempts, 1);
  if (s.solved) EXPECT_EQ(flipped_uv_faces(s.uv), 0);
  else EXPECT_FALSE(s.warning.empty());
}

}  // namespace
}  // namespace shellmaps
