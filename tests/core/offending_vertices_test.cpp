// Tests of core/validity/offending_vertices.h against distances in the vertex graph.
#include "core/validity/offending_vertices.h"

#include <gtest/gtest.h>

#include <queue>
#include <vector>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

// Per vertex: the smallest number of face steps from a vertex of a seed face (0 on the seed).
std::vector<int> face_ring_distance(const TriMesh& m, const std::vector<int>& seeds) {
  const int n = m.num_vertices();
  std::vector<std::vector<int>> adj(n);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (a != b) adj[m.F(f, a)].push_back(m.F(f, b));
  std::vector<int> d(n, -1);
  std::queue<int> q;
  for (int f : seeds)
    for (int c = 0; c < 3; ++c)
      if (d[m.F(f, c)] < 0) {
        d[m.F(f, c)] = 0;
        q.push(m.F(f, c));
      }
  while (!q.empty()) {
    const int v = q.front();
    q.pop();
    for (int w : adj[v])
      if (d[w] < 0) {
        d[w] = d[v] + 1;
        q.push(w);
      }
  }
  return d;
}

TEST(OffendingVertices, RingsAreFaceNeighbourhoodsOfTheOffendingFacesOfEveryOffsetLayer) {
  const TriMesh m = make_planar_patch(9, 7);
  ShellIntersections found;
  found.offending_faces = {{0, 1, 2}, {17}, {60}};  // layer 0 (the base) is not read
  const std::vector<int> d = face_ring_distance(m, {17, 60});
  for (int ring = 0; ring <= 3; ++ring) {
    const std::vector<char> mark = offending_vertices(m, found, ring);
    ASSERT_EQ(static_cast<int>(mark.size()), m.num_vertices());
    for (int v = 0; v < m.num_vertices(); ++v) EXPECT_EQ(mark[v] != 0, d[v] >= 0 && d[v] <= ring) << ring << " " << v;
  }
}

TEST(OffendingVertices, NoFindingsMarkNothing) {
  const TriMesh m = make_planar_patch(4, 4);
  ShellIntersections found;
  found.offending_faces = {{3}, {}};
  for (char c : offending_vertices(m, found, 2)) EXPECT_EQ(c, 0);
}

}  // namespace
}  // namespace shellmaps
