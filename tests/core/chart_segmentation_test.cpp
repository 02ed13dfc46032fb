// Tests of core/texture/chart_segmentation.h: charts cover the mesh, are edge-connected
// topological disks (recounted here: V - E + F = 1 and one boundary cycle), a cube's
// charts are its planar sides, and bad input is refused naming the problem.
#include "core/texture/chart_segmentation.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

// The cube [0, 1]^3 with n x n squares per side (2 n^2 triangles), shared vertices, outward.
TriMesh make_cube(int n) {
  std::map<std::tuple<int, int, int>, int> ids;
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  auto vid = [&](const Eigen::Vector3i& p) {
    auto key = std::make_tuple(p[0], p[1], p[2]);
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    V.push_back(p.cast<double>() / n);
    return ids[key] = static_cast<int>(V.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;  // (u, w, axis) is right-handed
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          Eigen::Vector3i p[4];
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            p[k][axis] = side * n;
            p[k][u] = i + di[k];
            p[k][w] = j + dj[k];
          }
          int q[4];
          for (int k = 0; k < 4; ++k) q[k] = vid(p[k]);
          if (side == 1) {
            F.emplace_back(q[0], q[1], q[2]);
            F.emplace_back(q[0], q[2], q[3]);
          } else {
            F.emplace_back(q[0], q[2], q[1]);
            F.emplace_back(q[0], q[3], q[2]);
          }
        }
    }
  TriMesh m;
  m.V.resize(static_cast<int>(V.size()), 3);
  for (size_t i = 0; i < V.size(); ++i) m.V.row(static_cast<int>(i)) = V[i];
  m.F.resize(static_cast<int>(F.size()), 3);
  for (size_t i = 0; i < F.size(); ++i) m.F.row(static_cast<int>(i)) = F[i];
  return m;
}

Eigen::Vector3d unit_normal(const TriMesh& m, int f) {
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  return (b - a).cross(c - a).normalized();
}

std::vector<std::vector<int>> chart_faces(const ChartSegmentation& s) {
  std::vector<std::vector<int>> out(static_cast<size_t>(s.count));
  for (int f = 0; f < s.face_chart.size(); ++f) out[s.face_chart[f]].push_back(f);
  return out;
}

// Recounts disk topology by hand: Euler characteristic V - E + F == 1, the boundary
// edges form exactly one simple cycle, and the faces are connected through edges.
void expect_disk(const TriMesh& m, const std::vector<int>& faces, int chart) {
  std::set<int> verts;
  std::map<std::pair<int, int>, int> edge_count;  // undirected
  for (int f : faces)
    for (int c = 0; c < 3; ++c) {
      const int a = m.F(f, c), b = m.F(f, (c + 1) % 3);
      verts.insert(a);
      ++edge_count[{std::min(a, b), std::max(a, b)}];
    }
  const int chi = static_cast<int>(verts.size()) - static_cast<int>(edge_count.size()) + static_cast<int>(faces.size());
  EXPECT_EQ(chi, 1) << "chart " << chart;
  std::map<int, std::vector<int>> bnd;  // boundary vertex -> boundary neighbours
  int nb = 0;
  for (const auto& [e, k] : edge_count)
    if (k == 1) {
      bnd[e.first].push_back(e.second);
      bnd[e.second].push_back(e.first);
      ++nb;
    }
  ASSERT_GT(nb, 0) << "chart " << chart << " has no boundary";
  for (const auto& [v, nbrs] : bnd) ASSERT_EQ(nbrs.size(), 2u) << "chart " << chart << " pinched at vertex " << v;
  // Walk the cycle from one boundary vertex: it must visit every boundary edge.
  int start = bnd.begin()->first, prev = -1, cur = start, steps = 0;
  do {
    const auto& nbrs = bnd[cur];
    const int next = nbrs[0] != prev ? nbrs[0] : nbrs[1];
    prev = cur;
    cur = next;
    ++steps;
  } while (cur != start && steps <= nb);
  EXPECT_EQ(steps, nb) << "chart " << chart << " has more than one boundary loop";
  // Edge-connected: flood through edges shared by two faces of the chart.
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f : faces)
    for (int c = 0; c < 3; ++c) {
      const int a = m.F(f, c), b = m.F(f, (c + 1) % 3);
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::set<int> seen{faces[0]};
  std::vector<int> stack{faces[0]};
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int c = 0; c < 3; ++c) {
      const int a = m.F(f, c), b = m.F(f, (c + 1) % 3);
      for (int g : edge_faces[{std::min(a, b), std::max(a, b)}])
        if (seen.insert(g).second) stack.push_back(g);
    }
  }
  EXPECT_EQ(seen.size(), faces.size()) << "chart " << chart << " is not edge-connected";
}

void expect_all_disks(const TriMesh& m, const ChartSegmentation& s) {
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  ASSERT_EQ(s.face_chart.size(), m.num_faces());
  EXPECT_GE(s.face_chart.minCoeff(), 0);
  EXPECT_LT(s.face_chart.maxCoeff(), s.count);
  const auto charts = chart_faces(s);
  for (int c = 0; c < s.count; ++c) {
    ASSERT_FALSE(charts[c].empty()) << "chart " << c << " is empty";
    expect_disk(m, charts[c], c);
    EXPECT_TRUE(chart_is_disk(m, charts[c])) << c;
  }
}

TEST(ChartSegmentation, CubeOf12TrianglesGetsItsSixPlanarSides) {
  const TriMesh m = make_cube(1);
  ASSERT_EQ(m.num_faces(), 12);
  const ChartSegmentation s = segment_charts(m);
  expect_all_disks(m, s);
  EXPECT_LE(s.count, 6);
  for (const auto& faces : chart_faces(s))
    for (int f : faces) EXPECT_NEAR((unit_normal(m, f) - unit_normal(m, faces[0])).norm(), 0.0, 1e-12) << f;
}

TEST(ChartSegmentation, SubdividedCubeGetsPlanarCharts) {
  const TriMesh m = make_cube(5);
  for (double deg : {10.0, 50.0, 80.0}) {
    ChartSegmentationOptions o;
    o.max_normal_deviation_deg = deg;
    const ChartSegmentation s = segment_charts(m, o);
    expect_all_disks(m, s);
    EXPECT_LE(s.count, 6) << deg;
    for (const auto& faces : chart_faces(s))
      for (int f : faces) EXPECT_NEAR((unit_normal(m, f) - unit_normal(m, faces[0])).norm(), 0.0, 1e-12) << f;
  }
}

TEST(ChartSegmentation, IcosphereTorusBlobChartsAreDisks) {
  for (const TriMesh& m : {make_icosphere(3), make_torus(1.0, 0.35, 48, 16), make_implicit_blob(20)}) {
    const ChartSegmentation s = segment_charts(m);
    expect_all_disks(m, s);
    EXPECT_GT(s.count, 1);
    EXPECT_LT(s.count, m.num_faces() / 10);
  }
}

TEST(ChartSegmentation, NarrowerThresholdGivesMoreChartsCloseToTheirMeanNormal) {
  // A smaller threshold gives more charts on a sphere (the caps shrink).
  const TriMesh m = make_icosphere(3);
  ChartSegmentationOptions narrow, wide;
  narrow.max_normal_deviation_deg = 20;
  wide.max_normal_deviation_deg = 60;
  const ChartSegmentation a = segment_charts(m, narrow), b = segment_charts(m, wide);
  expect_all_disks(m, a);
  expect_all_disks(m, b);
  EXPECT_GT(a.count, b.count);
  // Every face is near its chart's mean normal: grown within 20 degrees of the running mean,
  // crumbs merged within 1.5 x 20 = 30 degrees; 35 allows for the drift of the mean.
  for (const auto& faces : chart_faces(a)) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int f : faces) mean += unit_normal(m, f);
    for (int f : faces) EXPECT_GT(unit_normal(m, f).dot(mean.normalized()), std::cos(35.0 * M_PI / 180)) << f;
  }
}

TEST(ChartSegmentation, NonDiskRegionsAreSplitIntoDisks) {
  // With a 180 degree threshold the whole torus (genus 1) and sphere (closed) grow as one
  // region each: only the disk splitting makes them charts.
  ChartSegmentationOptions all;
  all.max_normal_deviation_deg = 180;
  for (const TriMesh& m : {make_torus(1.0, 0.35, 24, 12), make_icosphere(2)}) {
    const ChartSegmentation s = segment_charts(m, all);
    expect_all_disks(m, s);
    EXPECT_GE(s.count, 2);
    EXPECT_GE(s.disk_splits, 1);
  }
}

TEST(ChartSegmentation, OpenPatchIsOneChart) {
  const TriMesh m = make_planar_patch(8, 5);
  const ChartSegmentation s = segment_charts(m);
  expect_all_disks(m, s);
  EXPECT_EQ(s.count, 1);
}

TEST(ChartSegmentation, SplitChartPartitionsIntoTwoConnectedParts) {
  const TriMesh m = make_planar_patch(10, 3);
  std::vector<int> all(static_cast<size_t>(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f) all[f] = f;
  const auto parts = split_chart(m, face_adjacency(m), all);
  ASSERT_EQ(parts.size(), 2u);
  ASSERT_FALSE(parts[0].empty());
  ASSERT_FALSE(parts[1].empty());
  EXPECT_EQ(parts[0].size() + parts[1].size(), all.size());
  std::set<int> u(parts[0].begin(), parts[0].end());
  u.insert(parts[1].begin(), parts[1].end());
  EXPECT_EQ(u.size(), all.size());
  for (int k = 0; k < 2; ++k) expect_disk(m, parts[k], k);
  // The seeds are at the two ends of the long strip: each half holds one end.
  auto min_x = [&](const std::vector<int>& p) {
    double x = 1e9;
    for (int f : p) x = std::min(x, m.V(m.F(f, 0), 0));
    return x;
  };
  EXPECT_NE(min_x(parts[0]) == 0.0, min_x(parts[1]) == 0.0);
}

TEST(ChartSegmentation, FaceAdjacencyIsSymmetric) {
  const TriMesh m = make_torus(1.0, 0.3, 12, 8);
  const MatrixX3i adj = face_adjacency(m);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int g = adj(f, c);
      ASSERT_GE(g, 0);  // closed
      EXPECT_TRUE(adj(g, 0) == f || adj(g, 1) == f || adj(g, 2) == f);
    }
}

TEST(ChartSegmentation, BadInputIsRefusedNamingTheProblem) {
  ChartSegmentationOptions bad;
  bad.max_normal_deviation_deg = 0;
  const ChartSegmentation a = segment_charts(make_icosphere(1), bad);
  EXPECT_EQ(a.status.code, StatusCode::InvalidArgument);
  EXPECT_NE(a.status.message.find("deviation"), std::string::npos);
  EXPECT_EQ(segment_charts(TriMesh{}).status.code, StatusCode::InvalidMesh);
  // A third face on an edge of the cube: non-manifold, named.
  TriMesh m = make_cube(1);
  m.V.conservativeResize(m.V.rows() + 1, 3);
  m.V.row(m.V.rows() - 1) = Eigen::RowVector3d(0.5, 0.5, 3.0);
  m.F.conservativeResize(m.F.rows() + 1, 3);
  m.F.row(m.F.rows() - 1) = Eigen::RowVector3i(m.F(0, 0), m.F(0, 1), static_cast<int>(m.V.rows()) - 1);
  const ChartSegmentation c = segment_charts(m);
  EXPECT_EQ(c.status.code, StatusCode::InvalidMesh);
  EXPECT_NE(c.status.message.find("edge"), std::string::npos) << c.status.message;
  EXPECT_EQ(c.face_chart.size(), 0);
}

}  // namespace
}  // namespace shellmaps
