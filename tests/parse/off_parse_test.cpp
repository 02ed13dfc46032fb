// parse_off: header variants, comments, polygons, and every kind of bad input named by line.
#include "readers/parse/off_parse.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "readers/parse/mesh_writers.h"

namespace shellmaps {
namespace {

const char* kTet =
    "OFF\n"
    "# a tetrahedron\n"
    "4 4 6\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

TEST(off_parse, ReadsATetrahedron) {
  TriMesh m;
  const Status s = parse_off(kTet, m);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(m.num_vertices(), 4);
  ASSERT_EQ(m.num_faces(), 4);
  EXPECT_EQ(m.V(3, 2), 1.0);
  EXPECT_EQ(m.F(2, 0), 1);
  EXPECT_EQ(m.F(2, 2), 3);
  EXPECT_FALSE(m.has_uv());
}

TEST(off_parse, HeaderVariantsCommentsAndCRLF) {
  const char* texts[] = {
      "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 0.5 0.5 0.5\n",
      "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n",
      "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "OFF\r\n# c\r\n\r\n3 1 0\r\n0 0 0\r\n1 0 0 # trailing comment\r\n0 1 0\r\n3 0 1 2\r\n",
      "  OFF\n\n  3   1\n+0 0 0\n1e0 0 0\n0 1.0 -0\n3 0 1 2\n",
      "STCNOFF\n3 1 0\n0 0 0 0 0 1 1 1 1 1 0 0\n1 0 0 0 0 1 1 1 1 1 1 0\n0 1 0 0 0 1 1 1 1 1 0 1\n3 0 1 2\n",
  };
  for (const char* t : texts) {
    TriMesh m;
    const Status s = parse_off(t, m);
    ASSERT_TRUE(s.ok()) << t << "\n" << s.message;
    EXPECT_EQ(m.num_vertices(), 3);
    ASSERT_EQ(m.num_faces(), 1);
    EXPECT_EQ(m.V(1, 0), 1.0);
    EXPECT_EQ(m.V(2, 1), 1.0);
    EXPECT_EQ(m.F(0, 2), 2);
  }
}

TEST(off_parse, FanTriangulatesPolygonsKeepingOrientation) {
  // A regular hexagon in z = 0, listed counter-clockwise: 4 triangles, all with +z normal.
  std::string t = "OFF\n6 1 0\n";
  for (int i = 0; i < 6; ++i) t += std::to_string(std::cos(i * M_PI / 3)) + " " + std::to_string(std::sin(i * M_PI / 3)) + " 0\n";
  t += "6 0 1 2 3 4 5\n";
  TriMesh m;
  std::vector<std::string> warnings;
  ASSERT_TRUE(parse_off(t, m, &warnings).ok());
  ASSERT_EQ(m.num_faces(), 4);
  EXPECT_EQ(warnings.size(), 1u);
  double area = 0;
  for (int f = 0; f < 4; ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const double z = (b - a).cross(c - a).z();
    EXPECT_GT(z, 0) << f;
    area += z / 2;
  }
  EXPECT_NEAR(area, 3 * std::sqrt(3.0) / 2, 1e-5);  // area of the unit hexagon
}

TEST(off_parse, RoundTripsThroughWriteOff) {
  // Random coordinates, including values that need all 17 digits.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  TriMesh m;
  m.V.resize(50, 3);
  for (int i = 0; i < 50; ++i)
    for (int c = 0; c < 3; ++c) m.V(i, c) = u(rng) / 3.0;
  m.F.resize(40, 3);
  for (int f = 0; f < 40; ++f) m.F.row(f) << f, f + 1 + (f % 3), 49 - (f % 7);
  TriMesh back;
  ASSERT_TRUE(parse_off(write_off(m), back).ok());
  EXPECT_TRUE(back.V == m.V);
  EXPECT_TRUE(back.F == m.F);
}

struct Bad {
  std::string text;
  std::string expect;
};

TEST(off_parse, RejectsBadInputNamingTheLine) {
  // A NUL inside line 4 (the whole literal, without its terminating NUL).
  static const char kBinary[] = "OFF\n3 1 0\n0 0 0\n1 0\0 0\n0 1 0\n3 0 1 2\n";
  const std::vector<Bad> cases = {
      {"", "empty file"},
      {"\n# nothing\n", "empty file"},
      {"PLY\n3 1 0\n", "line 1: expected an OFF header"},
      {"4OFF\n3 1 0\n", "3-dimensional"},
      {"OFF BINARY\n", "binary OFF"},
      {"OFF\n", "counts"},
      {"OFF\nx 1 0\n", "line 2: bad vertex count"},
      {"OFF\n3 -1 0\n", "bad face count"},
      {"OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces"},
      {"OFF\n99999999 99999999 0\n0 0 0\n", "more than a"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n", "file ends after 2 of 3 vertices"},
      {"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "line 4: vertex 1 has fewer than 3 coordinates"},
      {"OFF\n3 1 0\n0 0 0\n1 0 zz\n0 1 0\n3 0 1 2\n", "line 4: vertex 1: cannot read 'zz'"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n", "line 5: vertex 2 has a non-finite coordinate"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", "file ends after 0 of 1 faces"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "line 6: face index 3 out of range (3 vertices)"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "face index -1 out of range"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n", "line 6: face 0 repeats vertex 1"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "at least 3"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "lists 3 of its 4 corners"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n999999999 0 1 2\n", "more than the line holds"},
      {std::string(kBinary, sizeof kBinary - 1), "line 4: binary data"},
  };
  for (const Bad& c : cases) {
    TriMesh m;
    const Status s = parse_off(c.text, m);
    EXPECT_FALSE(s.ok()) << c.text;
    EXPECT_NE(s.message.find(c.expect), std::string::npos) << c.text << "\n got: " << s.message;
    EXPECT_EQ(m.num_vertices() + m.num_faces(), 0) << c.text;
  }
}

TEST(off_parse, NonFiniteStatusNamesTheVertex) {
  TriMesh m;
  const Status s = parse_off("OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", m);
  EXPECT_EQ(s.vertex, 1);
  const Status r = parse_off("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 5\n", m);
  EXPECT_EQ(r.face, 1);
}

TEST(off_parse, SurvivesEveryTruncationOfAValidFile) {
  // Every prefix of a valid file either parses or fails cleanly (no crash, empty mesh).
  const std::string full = kTet;
  for (size_t n = 0; n < full.size(); ++n) {
    TriMesh m;
    const Status s = parse_off(std::string_view(full).substr(0, n), m);
    if (!s.ok()) EXPECT_EQ(m.num_faces(), 0) << n;
    else EXPECT_EQ(m.num_faces(), 4) << n;  // only when the cut falls after the last index
  }
}

}  // namespace
}  // namespace shellmaps
