// Tests of core/shell/prism_split.h (spec §2): orientation, consistent diagonals, conformity.
#include "core/shell/prism_split.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "core/shell/detached_prisms.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {
namespace {

// Detached position of a prism corner over a triangle with the given corner positions.
Eigen::Vector3d corner_pos(const std::map<int, Eigen::Vector3d>& pos, const std::map<int, double>& h,
                           const Eigen::Vector3d& n, const PrismCorner& c) {
  return pos.at(c.vertex) + c.up * h.at(c.vertex) * n;
}

TEST(PrismSplit, EveryPermutationGivesPositiveTetsOverAPrism) {
  std::array<int, 3> ids = {3, 7, 5};
  std::sort(ids.begin(), ids.end());
  do {
    // Triangle in face order ids[0], ids[1], ids[2], counter-clockwise about +z.
    std::map<int, Eigen::Vector3d> pos = {{ids[0], {0, 0, 0}}, {ids[1], {1.3, 0.1, 0}}, {ids[2], {0.2, 0.9, 0}}};
    std::map<int, double> h = {{ids[0], 0.7}, {ids[1], 0.3}, {ids[2], 1.1}};
    const Eigen::Vector3d n(0, 0, 1);
    const auto tets = split_prism(ids[0], ids[1], ids[2]);
    for (const auto& t : tets) {
      const double v = tet_signed_volume(corner_pos(pos, h, n, t[0]), corner_pos(pos, h, n, t[1]),
                                         corner_pos(pos, h, n, t[2]), corner_pos(pos, h, n, t[3]));
      EXPECT_GT(v, 1e-6);
    }
    // Total volume = the prism's: area * mean height (a linear top over a flat base).
    double total = 0;
    for (const auto& t : tets)
      total += tet_signed_volume(corner_pos(pos, h, n, t[0]), corner_pos(pos, h, n, t[1]),
                                 corner_pos(pos, h, n, t[2]), corner_pos(pos, h, n, t[3]));
    const double area = 0.5 * (pos[ids[1]] - pos[ids[0]]).cross(pos[ids[2]] - pos[ids[0]]).norm();
    EXPECT_NEAR(total, area * (0.7 + 0.3 + 1.1) / 3.0, 1e-12);
  } while (std::next_permutation(ids.begin(), ids.end()));
}

TEST(PrismSplit, SideQuadsUseTheLowerIdsLowerToHigherIdsUpperDiagonal) {
  const auto tets = split_prism(9, 2, 4);
  std::set<std::pair<std::pair<int, int>, std::pair<int, int>>> edges;
  for (const auto& t : tets)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        if (a != b) edges.insert({{t[a].vertex, t[a].up}, {t[b].vertex, t[b].up}});
  for (auto [i, j] : {std::pair{2, 4}, std::pair{2, 9}, std::pair{4, 9}}) {
    EXPECT_TRUE(edges.count({{i, 0}, {j, 1}})) << i << "-" << j << "'";
    EXPECT_FALSE(edges.count({{j, 0}, {i, 1}})) << j << "-" << i << "'";
  }
}

// Every triangle of the tets, counted.
std::map<std::array<int, 3>, int> tet_faces(const MatrixX4i& T) {
  std::map<std::array<int, 3>, int> count;
  static const int f[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (const auto& fi : f) {
      std::array<int, 3> tri = {T(t, fi[0]), T(t, fi[1]), T(t, fi[2])};
      std::sort(tri.begin(), tri.end());
      ++count[tri];
    }
  return count;
}

void expect_conforming(const TriMesh& mesh, int k) {
  const int n = mesh.num_vertices(), nf = mesh.num_faces();
  Eigen::VectorXi pid, lay;
  const MatrixX4i T = split_prisms(mesh.F, n, k, &pid, &lay);
  ASSERT_EQ(T.rows(), 3 * k * nf);
  // Expected boundary: base faces, top faces, and two triangles per boundary edge and layer.
  std::map<std::pair<int, int>, int> edge_use;
  for (int f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) ++edge_use[std::minmax(mesh.F(f, c), mesh.F(f, (c + 1) % 3))];
  std::set<std::array<int, 3>> expected;
  for (int f = 0; f < nf; ++f)
    for (int l : {0, k}) {
      std::array<int, 3> tri = {l * n + mesh.F(f, 0), l * n + mesh.F(f, 1), l * n + mesh.F(f, 2)};
      std::sort(tri.begin(), tri.end());
      expected.insert(tri);
    }
  int boundary_edges = 0;
  for (const auto& [e, c] : edge_use)
    if (c == 1) {
      ++boundary_edges;
      const int i = e.first, j = e.second;  // i < j: diagonal i lower - j upper
      for (int l = 0; l < k; ++l) {
        std::array<int, 3> t1 = {l * n + i, l * n + j, (l + 1) * n + j};
        std::array<int, 3> t2 = {l * n + i, (l + 1) * n + i, (l + 1) * n + j};
        std::sort(t1.begin(), t1.end());
        std::sort(t2.begin(), t2.end());
        expected.insert(t1);
        expected.insert(t2);
      }
    }
  std::set<std::array<int, 3>> boundary;
  for (const auto& [tri, c] : tet_faces(T)) {
    ASSERT_LE(c, 2) << "triangle shared by " << c << " tets";
    if (c == 1) boundary.insert(tri);
  }
  EXPECT_EQ(boundary, expected);
  EXPECT_EQ(static_cast<int>(boundary.size()), 2 * nf + 2 * k * boundary_edges);
  // Layout: tet 3 (l F + f) + j, prism_id f, layer l, ids in the two layers of the prism.
  for (int l = 0; l < k; ++l)
    for (int f = 0; f < nf; ++f)
      for (int j = 0; j < 3; ++j) {
        const int t = 3 * (l * nf + f) + j;
        EXPECT_EQ(pid[t], f);
        EXPECT_EQ(lay[t], l);
        for (int q = 0; q < 4; ++q) {
          const int g = T(t, q);
          EXPECT_TRUE(g / n == l || g / n == l + 1);
          const int i = g % n;
          EXPECT_TRUE(i == mesh.F(f, 0) || i == mesh.F(f, 1) || i == mesh.F(f, 2));
        }
      }
  // Reference (detached) volume positive for every tet, for a varying height.
  Eigen::VectorXd h(n);
  for (int i = 0; i < n; ++i) h[i] = 0.05 + 0.01 * (i % 7);
  const MatrixX12d P = detached_tet_corners(mesh, face_normals(mesh), h, k, T, pid);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const double v = tet_signed_volume(P.block<1, 3>(t, 0).transpose(), P.block<1, 3>(t, 3).transpose(),
                                       P.block<1, 3>(t, 6).transpose(), P.block<1, 3>(t, 9).transpose());
    ASSERT_GT(v, 0) << "tet " << t;
  }
}

TEST(PrismSplit, ClosedIcosphereConforms) { expect_conforming(make_icosphere(2), 1); }
TEST(PrismSplit, ThreeLayerTorusConforms) { expect_conforming(make_torus(2.0, 0.6, 12, 8), 3); }
TEST(PrismSplit, OpenPlanarPatchConformsWithSideWalls) { expect_conforming(make_planar_patch(5, 4), 2); }

}  // namespace
}  // namespace shellmaps
