// One chart flattened by LSCM (core/texture/flat_chart.h): a planar patch flattens validly and
// isometrically up to scale (normalized L2 stretch 1), its sub-mesh numbering covers the patch,
// a closed sphere as one chart is not valid, and a mirrored copy of the patch flattens with positive area too.
#include "core/texture/flat_chart.h"

#include <numeric>

#include <gtest/gtest.h>

#include "core/mesh/procedural_meshes.h"

using namespace shellmaps;

TEST(FlatChart, APlanarPatchFlattensValidlyWithoutStretch) {
  const TriMesh m = make_planar_patch(6, 4, 2.0, 1.0);
  std::vector<int> faces(static_cast<size_t>(m.num_faces()));
  std::iota(faces.begin(), faces.end(), 0);
  for (bool mirror : {false, true}) {
    TriMesh p = m;
    if (mirror) p.V.col(0) *= -1.0, p.F.col(1).swap(p.F.col(2));  // a mirrored copy, faces still up
    const FlatChart c = flatten_chart(p, faces);
    ASSERT_TRUE(c.valid);
    EXPECT_NEAR(c.l2, 1.0, 1e-9);
    EXPECT_NEAR(c.area_3d, 2.0, 1e-12);
    EXPECT_GT(c.area_2d, 0.0);
    EXPECT_EQ(c.faces, faces);
    EXPECT_EQ(static_cast<int>(c.global_vertex.size()), m.num_vertices());
    EXPECT_EQ(c.uv.rows(), m.num_vertices());
    EXPECT_EQ(c.local_F.rows(), m.num_faces());
  }
}

TEST(FlatChart, AClosedSphereIsNoValidChart) {
  const TriMesh m = make_icosphere(1);
  std::vector<int> faces(static_cast<size_t>(m.num_faces()));
  std::iota(faces.begin(), faces.end(), 0);
  EXPECT_FALSE(flatten_chart(m, faces).valid);
}
