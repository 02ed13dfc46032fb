// Tests of core/shell/face_of_tet.h: the prism ids when present, else the split's layout rule.
#include "core/shell/face_of_tet.h"

#include <gtest/gtest.h>

#include "core/mesh/procedural_meshes.h"
#include "core/shell/prism_split.h"

namespace shellmaps {
namespace {

TEST(FaceOfTet, LayoutRuleAgreesWithThePrismIdsOfTheSplit) {
  const TriMesh m = make_planar_patch(4, 3);
  const int n = m.num_vertices(), k = 3;
  Shell s;
  s.base_vertices = n;
  s.base_faces = m.num_faces();
  s.layers = k;
  Eigen::VectorXi prism_id, layer;
  s.T = split_prisms(m.F, n, k, &prism_id, &layer);
  ASSERT_EQ(s.T.rows(), 3 * k * m.num_faces());
  for (int t = 0; t < s.num_tets(); ++t) EXPECT_EQ(face_of_tet(s, t), prism_id[t]) << t;  // rule, no ids
  s.prism_id = prism_id.reverse();  // ids present: they are used as they are
  for (int t = 0; t < s.num_tets(); ++t) EXPECT_EQ(face_of_tet(s, t), s.prism_id[t]) << t;
}

}  // namespace
}  // namespace shellmaps
