// Tests of core/mesh/loop_subdivision.h: counts, topology, Loop's weights in closed form,
// affine invariance, boundary rules and UV interpolation.
#include "core/mesh/loop_subdivision.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/mesh_checks.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/uv_charts.h"

namespace shellmaps {
namespace {

TEST(LoopSubdivision, CountsAndTopology) {
  const TriMesh meshes[] = {make_icosphere(1), make_torus(1.0, 0.4, 10, 6), make_planar_patch(3, 2),
                            make_u_channel(0.2, 1.0, 1.0, 4, 3, 3)};
  for (const TriMesh& m : meshes) {
    const MeshReport before = check_mesh(m);
    TriMesh cur = m;
    for (int level = 1; level <= 2; ++level) {
      const MeshReport r0 = check_mesh(cur);
      Status s;
      const TriMesh next = loop_subdivide(cur, 1, &s);
      ASSERT_TRUE(s.ok()) << s.message;
      EXPECT_EQ(next.num_vertices(), r0.vertices + r0.edges);
      EXPECT_EQ(next.num_faces(), 4 * r0.faces);
      const MeshReport r = check_mesh(next);
      EXPECT_EQ(r.euler_characteristic, before.euler_characteristic);
      EXPECT_EQ(r.genus, before.genus);
      EXPECT_EQ(r.boundary_loops, before.boundary_loops);
      EXPECT_EQ(r.boundary_edges, 2 * r0.boundary_edges);
      EXPECT_TRUE(r.oriented);
      EXPECT_TRUE(r.manifold());
      EXPECT_TRUE(validate_for_shell(next).ok());
      if (r.closed()) {
        EXPECT_GT(r.signed_volume, 0.0);
      }
      cur = next;
    }
    const TriMesh two = loop_subdivide(m, 2);
    EXPECT_EQ(two.V, cur.V);
    EXPECT_EQ(two.F, cur.F);
  }
}

TEST(LoopSubdivision, IcosphereLimitStaysNearTheSphere) {
  // Loop subdivision shrinks a convex mesh a little, never grows it.
  const TriMesh m = loop_subdivide(make_icosphere(2), 3);
  const Eigen::ArrayXd radius = m.V.rowwise().norm().array();
  EXPECT_LE(radius.maxCoeff(), 1.0 + 1e-12);
  EXPECT_GE(radius.minCoeff(), 0.97);
  EXPECT_LT(radius.maxCoeff() - radius.minCoeff(), 0.01);
  EXPECT_EQ(m.num_vertices(), 10 * (1 << (2 * 5)) + 2);  // same counts as the icosphere of 5 levels
}

TEST(LoopSubdivision, WeightsInClosedForm) {
  // Lift one regular (valence 6) interior vertex of a flat patch to z = 1: its new height
  // is 1 - 6 beta(6) = 5/8, the midpoints of its edges get 3/8, the edges it faces 1/8.
  TriMesh m = make_planar_patch(4, 4);
  const int centre = 2 * 5 + 2;  // (i, j) = (2, 2)
  m.V(centre, 2) = 1.0;
  const MeshReport r = check_mesh(m);
  const TriMesh s = loop_subdivide(m, 1);
  EXPECT_NEAR(s.V(centre, 2), 5.0 / 8.0, 1e-15);
  int near = 0, far = 0;
  for (int e = m.num_vertices(); e < s.num_vertices(); ++e) {
    const double z = s.V(e, 2);
    if (std::abs(z - 3.0 / 8.0) < 1e-15) ++near;
    else if (std::abs(z - 1.0 / 8.0) < 1e-15) ++far;
    else EXPECT_EQ(z, 0.0) << e;
  }
  EXPECT_EQ(near, 6);
  EXPECT_EQ(far, 6);
  // Every other old vertex: the neighbours of the centre get beta(6) = 1/16.
  int ring = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (v != centre && s.V(v, 2) != 0.0) {
      EXPECT_NEAR(s.V(v, 2), 1.0 / 16.0, 1e-15) << v;
      ++ring;
    }
  EXPECT_EQ(ring, 6);
  EXPECT_EQ(r.vertices + r.edges, s.num_vertices());
}

TEST(LoopSubdivision, IrregularVertexUsesLoopsBeta) {
  // The icosahedron's vertices have valence 5: beta = (5/8 - (3/8 + cos(72deg)/4)^2) / 5.
  const TriMesh m = make_icosphere(0);
  const TriMesh s = loop_subdivide(m, 1);
  const double c = 3.0 / 8.0 + 0.25 * std::cos(2 * M_PI / 5);
  const double beta = (5.0 / 8.0 - c * c) / 5.0;
  // The neighbours of v sum to a multiple of v by symmetry: sum = (sum . v) v.
  for (int v = 0; v < m.num_vertices(); ++v) {
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    for (int w = 0; w < m.num_vertices(); ++w)
      if (w != v && (m.V.row(w) - m.V.row(v)).norm() < 1.1) sum += m.V.row(w);
    const Eigen::RowVector3d expect = (1 - 5 * beta) * m.V.row(v) + beta * sum;
    EXPECT_NEAR((s.V.row(v) - expect).norm(), 0.0, 1e-14) << v;
  }
}

TEST(LoopSubdivision, AffineInvariance) {
  const TriMesh m = make_torus(1.0, 0.35, 9, 7);
  Eigen::Matrix3d A;
  A << 1.2, 0.3, -0.1, 0.0, 0.8, 0.4, 0.2, -0.5, 1.1;
  const Eigen::RowVector3d t(0.5, -2.0, 3.0);
  TriMesh moved = m;
  moved.V = (m.V * A.transpose()).rowwise() + t;
  const TriMesh a = loop_subdivide(moved, 2);
  TriMesh b = loop_subdivide(m, 2);
  b.V = (b.V * A.transpose()).rowwise() + t;
  EXPECT_EQ(a.F, b.F);
  EXPECT_LT((a.V - b.V).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(LoopSubdivision, StraightBoundaryStaysStraight) {
  // The boundary rules only use boundary neighbours: the square's sides stay on it.
  const TriMesh s = loop_subdivide(make_planar_patch(3, 3), 2);
  const MeshReport r = check_mesh(s);
  EXPECT_EQ(r.boundary_edges, 4 * 3 * 4);
  EXPECT_NEAR(s.V.col(2).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  EXPECT_NEAR(s.V.col(0).minCoeff(), 0.0, 1e-15);
  EXPECT_NEAR(s.V.col(0).maxCoeff(), 1.0, 1e-15);
  // Corner (0, 0) has boundary neighbours (1/3, 0) and (0, 1/3): 3/4 (0, 0) + 1/8 (1/3, 1/3).
  const TriMesh one = loop_subdivide(make_planar_patch(3, 3), 1);
  EXPECT_NEAR(one.V(0, 0), 1.0 / 24.0, 1e-15);
  EXPECT_NEAR(one.V(0, 1), 1.0 / 24.0, 1e-15);
}

TEST(LoopSubdivision, UVsAreInterpolatedPerCorner) {
  // A seam in UV (right half shifted) survives subdivision: same charts, same UV area.
  TriMesh m = make_planar_patch(4, 2);
  for (int f = 0; f < m.num_faces(); ++f) {
    const double cx = (m.V(m.F(f, 0), 0) + m.V(m.F(f, 1), 0) + m.V(m.F(f, 2), 0)) / 3;
    if (cx > 0.5)
      for (int k = 0; k < 3; ++k) m.UV(f, 2 * k) += 1.0;
  }
  const TriMesh s = loop_subdivide(m, 2);
  ASSERT_TRUE(s.has_uv());
  const UVCharts a = compute_uv_charts(m), b = compute_uv_charts(s);
  EXPECT_EQ(b.count, a.count);
  EXPECT_EQ(b.seam_edges, 4 * a.seam_edges);
  double area_a = 0, area_b = 0;
  for (int f = 0; f < m.num_faces(); ++f) area_a += signed_uv_area(m, f);
  for (int f = 0; f < s.num_faces(); ++f) area_b += signed_uv_area(s, f);
  EXPECT_NEAR(area_b, area_a, 1e-14);
  // Children of face f: corner UVs of the old vertex corners are the parent's.
  // Grandchild 16 f (child 0 of child 0) keeps f's corner 0; its other corners sit at a
  // quarter of f's UV edges.
  for (int f = 0; f < m.num_faces(); ++f) {
    const int g = 16 * f;
    EXPECT_EQ(s.UV(g, 0), m.UV(f, 0));
    EXPECT_EQ(s.UV(g, 1), m.UV(f, 1));
    EXPECT_NEAR(s.UV(g, 2), 0.75 * m.UV(f, 0) + 0.25 * m.UV(f, 2), 1e-15);
    EXPECT_NEAR(s.UV(g, 5), 0.75 * m.UV(f, 1) + 0.25 * m.UV(f, 5), 1e-15);
  }
}

TEST(LoopSubdivision, RefusesNonManifoldInput) {
  TriMesh m = make_planar_patch(1, 1);  // faces (0,1,3) and (0,3,2)
  m.V.conservativeResize(5, 3);
  m.V.row(4) << 0.5, 0.5, 1.0;
  m.F.conservativeResize(3, 3);
  m.F.row(2) << 0, 3, 4;  // a third face on edge (0, 3)
  Status s;
  const TriMesh out = loop_subdivide(m, 1, &s);
  EXPECT_EQ(s.code, StatusCode::InvalidMesh);
  EXPECT_EQ(s.edge, (std::array<int, 2>{0, 3}));
  EXPECT_NE(s.message.find("edge (0, 3)"), std::string::npos);
  EXPECT_EQ(out.F, m.F);
  m.F(2, 2) = 11;
  loop_subdivide(m, 1, &s);
  EXPECT_EQ(s.face, 2);
  loop_subdivide(make_icosphere(0), -1, &s);
  EXPECT_EQ(s.code, StatusCode::InvalidArgument);
  const TriMesh same = loop_subdivide(make_icosphere(1), 0, &s);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(same.V, make_icosphere(1).V);
}

}  // namespace
}  // namespace shellmaps
