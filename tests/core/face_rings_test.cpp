// Tests of core/mesh/face_rings.h: on an icosphere, within(a, b, r) agrees with ring distances
// computed independently (repeated relaxation over every pair of faces that share a vertex),
// for every pair from a few start faces and every r up to past the diameter, reusing one object
// across searches; a face with a negative (malformed) id joins nothing, and faces out of range
// are never within reach.
#include "core/mesh/face_rings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

std::vector<std::array<int, 3>> faces_of(const TriMesh& m) {
  std::vector<std::array<int, 3>> f(static_cast<size_t>(m.num_faces()));
  for (int i = 0; i < m.num_faces(); ++i) f[static_cast<size_t>(i)] = {m.F(i, 0), m.F(i, 1), m.F(i, 2)};
  return f;
}

bool share_a_vertex(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  for (int u : a)
    for (int v : b)
      if (u >= 0 && u == v) return true;
  return false;
}

// Ring distances from `from` to every face (-1: unreachable), by relaxing all pairs until stable.
std::vector<int> distances_by_relaxation(const std::vector<std::array<int, 3>>& faces, int from) {
  const int nf = static_cast<int>(faces.size());
  std::vector<int> d(static_cast<size_t>(nf), -1);
  d[static_cast<size_t>(from)] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b)
        if (d[static_cast<size_t>(a)] >= 0 && share_a_vertex(faces[static_cast<size_t>(a)], faces[static_cast<size_t>(b)]) &&
            (d[static_cast<size_t>(b)] < 0 || d[static_cast<size_t>(b)] > d[static_cast<size_t>(a)] + 1)) {
          d[static_cast<size_t>(b)] = d[static_cast<size_t>(a)] + 1;
          changed = true;
        }
  }
  return d;
}

TEST(FaceRings, AgreesWithRingDistancesByRelaxation) {
  const std::vector<std::array<int, 3>> faces = faces_of(make_icosphere(2));
  FaceRings rings(faces);
  for (int from : {0, 17, 211}) {
    const std::vector<int> d = distances_by_relaxation(faces, from);
    int diameter = 0;
    for (size_t b = 0; b < faces.size(); ++b) {
      ASSERT_GE(d[b], 0);
      diameter = std::max(diameter, d[b]);
    }
    EXPECT_GE(diameter, 4);
    for (int r = 0; r <= diameter + 1; ++r)
      for (size_t b = 0; b < faces.size(); ++b)
        ASSERT_EQ(rings.within(from, static_cast<int>(b), r), d[b] <= r) << from << " -> " << b << " within " << r;
  }
}

TEST(FaceRings, MalformedAndOutOfRangeFacesAreNeverNear) {
  // Two triangles sharing edge 1-2, and a malformed one whose only real corner is 0.
  std::vector<std::array<int, 3>> faces = {{0, 1, 2}, {2, 1, 3}, {-1, -2, 4}};
  FaceRings rings(faces);
  EXPECT_TRUE(rings.within(0, 0, 0));
  EXPECT_FALSE(rings.within(0, 1, 0));
  EXPECT_TRUE(rings.within(0, 1, 1));
  EXPECT_FALSE(rings.within(0, 2, 10));  // vertex 4 is in no other face
  EXPECT_FALSE(rings.within(0, 3, 10));
  EXPECT_FALSE(rings.within(-1, 0, 10));
}

}  // namespace
}  // namespace shellmaps
