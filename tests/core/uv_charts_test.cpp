// Tests of core/mesh/uv_charts.h: charts join faces across edges whose corner UVs agree
// exactly on both sides; a chart's sign is that of its summed signed UV area.
#include "core/mesh/uv_charts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/mesh/mesh_checks.h"
#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

// Centroid x of face f.
double cx(const TriMesh& m, int f) { return (m.V(m.F(f, 0), 0) + m.V(m.F(f, 1), 0) + m.V(m.F(f, 2), 0)) / 3.0; }

TEST(UVCharts, PlanarPatchIsOneChart) {
  const TriMesh m = make_planar_patch(6, 4, 3.0, 2.0);
  const UVCharts c = compute_uv_charts(m);
  EXPECT_EQ(c.count, 1);
  EXPECT_EQ(c.seam_edges, 0);
  ASSERT_EQ(c.face_chart.size(), m.num_faces());
  EXPECT_EQ(c.face_chart.maxCoeff(), 0);
  EXPECT_EQ(c.chart_sign, (std::vector<int>{1}));
  // Closed form: every triangle is half a UV cell of (1/6) x (1/4).
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_NEAR(signed_uv_area(m, f), 0.5 / 24.0, 1e-15);
}

TEST(UVCharts, NoUVsNoCharts) {
  const TriMesh m = make_icosphere(1);
  const UVCharts c = compute_uv_charts(m);
  EXPECT_EQ(c.count, 0);
  EXPECT_EQ(c.face_chart.size(), 0);
  EXPECT_EQ(signed_uv_area(m, 0), 0.0);
  EXPECT_EQ(check_mesh(m).uv_charts, 0);
}

TEST(UVCharts, HandMadeSeamSplitsTwoCharts) {
  // Cut the patch along x = 0.5: the right half's UVs move by +1 in u.
  const int nx = 4, ny = 3;
  TriMesh m = make_planar_patch(nx, ny);
  for (int f = 0; f < m.num_faces(); ++f)
    if (cx(m, f) > 0.5)
      for (int k = 0; k < 3; ++k) m.UV(f, 2 * k) += 1.0;
  const UVCharts c = compute_uv_charts(m);
  EXPECT_EQ(c.count, 2);
  EXPECT_EQ(c.seam_edges, ny);  // the vertical edges on x = 0.5
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_EQ(c.face_chart[f], cx(m, f) > 0.5 ? 1 : 0) << f;
  EXPECT_EQ(c.chart_sign, (std::vector<int>{1, 1}));
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.uv_charts, 2);
  EXPECT_TRUE(r.mirrored_uv_faces.empty());
  EXPECT_EQ(r.genus, 0);  // the seam is in UV only: positions stay shared
}

TEST(UVCharts, MirroredChartHasNegativeSign) {
  const int nx = 4, ny = 2;
  TriMesh m = make_planar_patch(nx, ny);
  std::set<int> right;
  for (int f = 0; f < m.num_faces(); ++f)
    if (cx(m, f) > 0.5) {
      right.insert(f);
      for (int k = 0; k < 3; ++k) m.UV(f, 2 * k) = 3.0 - m.UV(f, 2 * k);  // mirror u, away from the left half
    }
  const UVCharts c = compute_uv_charts(m);
  ASSERT_EQ(c.count, 2);
  EXPECT_EQ(c.chart_sign, (std::vector<int>{1, -1}));
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(std::set<int>(r.mirrored_uv_faces.begin(), r.mirrored_uv_faces.end()), right);
  for (int f : right) EXPECT_NEAR(signed_uv_area(m, f), -0.5 / (nx * ny), 1e-15);
}

TEST(UVCharts, EqualityIsExact) {
  // One corner off by one ulp: the two edges of that face through it become seams, but
  // the face still joins its chart through its third edge.
  TriMesh m = make_planar_patch(4, 4);
  int f = -1;
  for (int g = 0; g < m.num_faces() && f < 0; ++g) {
    const int v = m.F(g, 0);
    const double x = m.V(v, 0), y = m.V(v, 1);
    if (x > 0 && x < 1 && y > 0 && y < 1) f = g;  // corner 0 at an interior vertex
  }
  ASSERT_GE(f, 0);
  m.UV(f, 0) = std::nextafter(m.UV(f, 0), 2.0);
  const UVCharts c = compute_uv_charts(m);
  EXPECT_EQ(c.count, 1);
  EXPECT_EQ(c.seam_edges, 2);
}

TEST(UVCharts, ComponentsWithTheSameUVsAreDifferentCharts) {
  TriMesh a = make_planar_patch(2, 2);
  TriMesh m;
  m.V.resize(2 * a.V.rows(), 3);
  m.V << a.V, (a.V.rowwise() + Eigen::RowVector3d(5, 0, 0));
  m.F.resize(2 * a.F.rows(), 3);
  m.F << a.F, (a.F.array() + a.num_vertices()).matrix();
  m.UV.resize(2 * a.UV.rows(), 6);
  m.UV << a.UV, a.UV;
  EXPECT_EQ(compute_uv_charts(m).count, 2);
}

TEST(UVCharts, CornerRotationChangesNothing) {
  // Rotating a face's corners (with their UVs) keeps its charts and its signed UV area.
  TriMesh m = make_planar_patch(3, 3);
  for (int f = 0; f < m.num_faces(); ++f)
    if (cx(m, f) > 0.6)
      for (int k = 0; k < 3; ++k) m.UV(f, 2 * k + 1) += 2.0;
  TriMesh r = m;
  for (int f = 0; f < m.num_faces(); ++f) {
    const int s = f % 3;
    for (int k = 0; k < 3; ++k) {
      r.F(f, k) = m.F(f, (k + s) % 3);
      r.UV(f, 2 * k) = m.UV(f, 2 * ((k + s) % 3));
      r.UV(f, 2 * k + 1) = m.UV(f, 2 * ((k + s) % 3) + 1);
    }
  }
  const UVCharts a = compute_uv_charts(m), b = compute_uv_charts(r);
  EXPECT_EQ(a.count, 2);
  EXPECT_EQ(b.count, a.count);
  EXPECT_EQ(b.seam_edges, a.seam_edges);
  EXPECT_EQ(b.face_chart, a.face_chart);
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_NEAR(signed_uv_area(r, f), signed_uv_area(m, f), 1e-15);
}

TEST(UVCharts, DegenerateUVFaceIsReported) {
  TriMesh m = make_planar_patch(2, 2);
  for (int k = 0; k < 3; ++k) {
    m.UV(3, 2 * k) = 0.25;
    m.UV(3, 2 * k + 1) = 0.75;
  }
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.degenerate_uv_faces, (std::vector<int>{3}));
  EXPECT_TRUE(r.mirrored_uv_faces.empty());
}

}  // namespace
}  // namespace shellmaps
