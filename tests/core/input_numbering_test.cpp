// core/mesh/input_numbering.h: composing the drop of vertices, and messages rewritten to input ids
// (every element word mapped, counts and other meshes' ids left alone), against maps built by hand.
#include "core/mesh/input_numbering.h"

#include <gtest/gtest.h>

#include "core/mesh/mesh_cleanup.h"

namespace {

using shellmaps::InputNumbering;

TEST(input_numbering, DroppingVerticesComposesWithTheNumberingBefore) {
  // Vertices 0, 1 and 4 of 6 unused: kept 2, 3, 5 -> cleaned 0, 1, 2.
  shellmaps::TriMesh m;
  m.V.setZero(6, 3);
  m.F.resize(1, 3);
  m.F << 3, 5, 2;
  const Eigen::VectorXi old_to_new = shellmaps::remove_unreferenced_vertices(m);
  const InputNumbering once = shellmaps::after_dropping_vertices(InputNumbering{}, old_to_new);
  ASSERT_EQ(once.vertex.size(), 3);
  for (int v = 0; v < 6; ++v)
    if (old_to_new[v] >= 0) EXPECT_EQ(once.input_vertex(old_to_new[v]), v);
  // A second drop (cleaned vertex 1 unused) composes: cleaned 0, 1 -> input 2, 5.
  Eigen::VectorXi second(3);
  second << 0, -1, 1;
  const InputNumbering twice = shellmaps::after_dropping_vertices(once, second);
  ASSERT_EQ(twice.vertex.size(), 2);
  EXPECT_EQ(twice.input_vertex(0), 2);
  EXPECT_EQ(twice.input_vertex(1), 5);
  // Nothing dropped: the numbering is kept as it was (the identity stays empty).
  EXPECT_TRUE(shellmaps::after_dropping_vertices(InputNumbering{}, Eigen::VectorXi::LinSpaced(4, 0, 3)).identity());
}

TEST(input_numbering, MessagesNameInputIdsOfVerticesFacesAndEdges) {
  InputNumbering n;
  n.vertex.resize(4);
  n.vertex << 10, 11, 12, 13;
  n.face.resize(3);
  n.face << 0, 0, 7;
  EXPECT_EQ(shellmaps::in_input_numbering("vertex 2 joins more than one fan of faces", n),
            "vertex 12 joins more than one fan of faces");
  EXPECT_EQ(shellmaps::in_input_numbering("no valid shell exists at base vertex 3 (faces 1 and 2)", n),
            "no valid shell exists at base vertex 13 (faces 0 and 7)");
  EXPECT_EQ(shellmaps::in_input_numbering("edge (1, 3) is shared by 3 faces (non-manifold)", n),
            "edge (11, 13) is shared by 3 faces (non-manifold)");
  EXPECT_EQ(shellmaps::in_input_numbering("face 2 duplicates face 1", n), "face 7 duplicates face 0");
  EXPECT_EQ(shellmaps::in_input_numbering("vertices 0, 1 and 2 of faces 2, 1", n), "vertices 10, 11 and 12 of faces 7, 0");
  EXPECT_EQ(shellmaps::in_input_numbering("vertex 3, 2 faces around it", n), "vertex 13, 2 faces around it");
  // Counts, indices, other meshes' ids and ids past the map stay as they are.
  EXPECT_EQ(shellmaps::in_input_numbering("4 vertices, 3 faces; tile vertex 2, tile face 1, shell vertex (1, 2)", n),
            "4 vertices, 3 faces; tile vertex 2, tile face 1, shell vertex (1, 2)");
  EXPECT_EQ(shellmaps::in_input_numbering("face 2 uses vertex index 9, outside [0, 4); vertex 9", n),
            "face 7 uses vertex index 9, outside [0, 4); vertex 9");
  EXPECT_EQ(shellmaps::in_input_numbering("subvertex 2, vertex 2x", n), "subvertex 2, vertex 2x");
  EXPECT_EQ(shellmaps::in_input_numbering("vertex 2", InputNumbering{}), "vertex 2");
}

TEST(input_numbering, StatusFieldsFollowTheMessage) {
  InputNumbering n;
  n.vertex.resize(3);
  n.vertex << 5, 6, 7;
  shellmaps::Status s = shellmaps::Status::Error(shellmaps::StatusCode::InvalidMesh, "vertex 1 is bad");
  s.at_vertex(1).at_edge(0, 2).at_face(4);
  const shellmaps::Status t = shellmaps::in_input_numbering(s, n);
  EXPECT_EQ(t.message, "vertex 6 is bad");
  EXPECT_EQ(t.vertex, 6);
  EXPECT_EQ(t.edge[0], 5);
  EXPECT_EQ(t.edge[1], 7);
  EXPECT_EQ(t.face, 4);  // no face map: the same id
  EXPECT_EQ(t.code, s.code);
  EXPECT_TRUE(shellmaps::in_input_numbering(shellmaps::Status::Success(), n).ok());
}

}  // namespace
