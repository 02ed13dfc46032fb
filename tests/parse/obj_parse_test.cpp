// parse_obj: corner forms, negative indices, per-corner UVs with seams, bad input by line.
#include "readers/parse/obj_parse.h"

#include <gtest/gtest.h>

#include "readers/parse/mesh_writers.h"

namespace shellmaps {
namespace {

TEST(obj_parse, ReadsEveryCornerForm) {
  const char* forms[] = {
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n",
      "o thing\ng group\ns 1\nusemtl m\nv 0 0 0 1\nv 1 0 0 1\nv 0 1 0 1\nl 1 2\nf 1 2 3\n",
  };
  for (const char* t : forms) {
    TriMesh m;
    const Status s = parse_obj(t, m);
    ASSERT_TRUE(s.ok()) << t << s.message;
    ASSERT_EQ(m.num_faces(), 1);
    EXPECT_EQ(m.F(0, 0), 0);
    EXPECT_EQ(m.F(0, 1), 1);
    EXPECT_EQ(m.F(0, 2), 2);
    EXPECT_FALSE(m.has_uv());
  }
}

TEST(obj_parse, KeepsPerCornerUVsAndSharedPositions) {
  // Two triangles sharing the edge (2, 3) in position but not in UV: a seam.
  const char* t =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
      "vt 0 0\nvt 0.5 0\nvt 0 0.5\nvt 0.6 0.6\nvt 1 0.6\nvt 0.6 1\n"
      "f 1/1/1 2/2/1 3/3/1\n"
      "f 2/5 4/6 3/4\n";
  TriMesh m;
  ASSERT_TRUE(parse_obj(t, m).ok());
  EXPECT_EQ(m.num_vertices(), 4);  // one vertex per v line, none split
  ASSERT_TRUE(m.has_uv());
  EXPECT_EQ(m.UV(0, 2), 0.5);   // face 0, corner 1 (vertex 2) has vt 2
  EXPECT_EQ(m.UV(1, 0), 1.0);   // face 1, corner 0 (vertex 2) has vt 5: a different UV
  EXPECT_EQ(m.UV(1, 5), 0.6);
  EXPECT_EQ(m.F(1, 0), m.F(0, 1));  // ... on the same vertex
  // Negative vt indices count back from the latest vt.
  TriMesh n;
  ASSERT_TRUE(parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf -3/-3 -2/-2 -1/-1\n", n).ok());
  EXPECT_EQ(n.UV(0, 2), 1.0);
  EXPECT_EQ(n.UV(0, 5), 1.0);
}

TEST(obj_parse, RoundTripsSeamMeshThroughWriteObj) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0.1;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 1, 3, 2;
  m.UV.resize(2, 6);
  m.UV << 0, 0, 0.5, 0, 0, 0.5, 1.0 / 3, 0.6, 1, 0.6, 0.6, 1;
  const std::string text = write_obj(m);
  TriMesh back;
  ASSERT_TRUE(parse_obj(text, back).ok());
  EXPECT_TRUE(back.V == m.V);
  EXPECT_TRUE(back.F == m.F);
  ASSERT_TRUE(back.has_uv());
  EXPECT_TRUE(back.UV == m.UV);
  // 6 distinct corner UVs -> 6 vt lines (shared corners are written once).
  size_t vts = 0;
  for (size_t p = text.find("\nvt "); p != std::string::npos; p = text.find("\nvt ", p + 1)) ++vts;
  EXPECT_EQ(vts, 6u);
}

TEST(obj_parse, TriangulatesQuadsAsAFan) {
  TriMesh m;
  std::vector<std::string> warnings;
  ASSERT_TRUE(parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", m, &warnings).ok());
  ASSERT_EQ(m.num_faces(), 2);
  EXPECT_EQ(m.F(1, 0), 0);
  EXPECT_EQ(m.F(1, 1), 2);
  EXPECT_EQ(m.F(1, 2), 3);
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(obj_parse, DropsUVsWhenSomeFacesHaveNone) {
  TriMesh m;
  std::vector<std::string> warnings;
  ASSERT_TRUE(parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 2 4 3\n", m, &warnings).ok());
  EXPECT_FALSE(m.has_uv());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("line 7"), std::string::npos) << warnings[0];
}

struct Bad {
  std::string text;
  std::string expect;
};

TEST(obj_parse, RejectsBadInputNamingTheLine) {
  // A NUL inside line 2 (the whole literal, without its terminating NUL).
  static const char kBinary[] = "v 0 0 0\nv 1\0 0 0\n";
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::vector<Bad> cases = {
      {"", "no vertices and no faces"},
      {tri, "no faces"},
      {"v 0 0\n", "line 1: vertex 0 has fewer than 3 coordinates"},
      {"v 0 0 x\n", "cannot read 'x'"},
      {"v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n", "line 3: vertex 2 has a non-finite coordinate"},
      {tri + "vt nan 0\n", "texture coordinate 0 is not finite"},
      {tri + "f 1 2 4\n", "line 4: face index 4 out of range (3 vertices)"},
      {tri + "f 0 1 2\n", "face index 0 out of range"},
      {tri + "f -4 1 2\n", "face index -4 out of range"},
      {tri + "f 1 2 2\n", "line 4: face 0 repeats vertex 2"},
      {tri + "f 1 2\n", "at least 3"},
      {tri + "f 1/x 2 3\n", "cannot read '1/x'"},
      {tri + "vt 0 0\nf 1/1 2/1 3/2\n", "line 5: texture index 2 out of range"},
      {tri + "vt 0 0\nf 1/1 2/1 3\n", "mixes corners"},
      {tri + "f 99999999999999999999 1 2\n", "cannot read"},
      {std::string(kBinary, sizeof kBinary - 1), "line 2: binary data"},
  };
  for (const Bad& c : cases) {
    TriMesh m;
    const Status s = parse_obj(c.text, m);
    EXPECT_FALSE(s.ok()) << c.text;
    EXPECT_NE(s.message.find(c.expect), std::string::npos) << c.text << "\n got: " << s.message;
    EXPECT_EQ(m.num_vertices() + m.num_faces(), 0) << c.text;
  }
}

TEST(obj_parse, StatusNamesVertexAndFace) {
  TriMesh m;
  EXPECT_EQ(parse_obj("v 0 0 0\nv nan 0 0\n", m).vertex, 1);
  EXPECT_EQ(parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 3 9\n", m).face, 1);
}

}  // namespace
}  // namespace shellmaps
