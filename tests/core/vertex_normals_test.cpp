// Tests of core/mesh/vertex_normals.h: closed forms (plane, cube corner, sphere), the
// tessellation independence of angle weights, and covariance under rigid motion.
#include "core/mesh/vertex_normals.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

TriMesh unit_cube() {
  TriMesh m;
  m.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) m.V.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  // Outward, two triangles per side.
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 1, 2, 3,  // z = 0
      4, 5, 6, 5, 7, 6,     // z = 1
      0, 1, 4, 1, 5, 4,     // y = 0
      2, 6, 3, 3, 6, 7,     // y = 1
      0, 4, 2, 2, 4, 6,     // x = 0
      1, 3, 5, 3, 7, 5;     // x = 1
  return m;
}

TEST(VertexNormals, PlanarPatchIsExactlyPlusZ) {
  const TriMesh m = make_planar_patch(5, 4, 2.0, 3.0);
  const MatrixX3d N = angle_weighted_normals(m);
  const MatrixX3d FN = face_normals(m);
  for (int i = 0; i < m.num_vertices(); ++i) EXPECT_EQ(N.row(i), Eigen::RowVector3d(0, 0, 1)) << i;
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_EQ(FN.row(f), Eigen::RowVector3d(0, 0, 1)) << f;
  EXPECT_NEAR(face_areas(m).sum(), 6.0, 1e-12);
  EXPECT_NEAR(face_areas(m)[0], 6.0 / m.num_faces(), 1e-12);
}

TEST(VertexNormals, CubeCornerIsTheDiagonal) {
  // Every corner of a cube sees three faces; its triangles' angles there sum to pi/2 per
  // side whatever the diagonal, so the angle-weighted normal is the corner's diagonal.
  const TriMesh m = unit_cube();
  const MatrixX3d N = angle_weighted_normals(m);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d expect =
        (Eigen::Vector3d(m.V.row(i).transpose()) - Eigen::Vector3d(0.5, 0.5, 0.5)).normalized();
    EXPECT_NEAR((N.row(i).transpose() - expect).norm(), 0.0, 1e-12) << "vertex " << i;
  }
}

TEST(VertexNormals, IcosphereNormalsAreNearlyRadial) {
  const TriMesh m = make_icosphere(3);
  const MatrixX3d N = angle_weighted_normals(m);
  for (int i = 0; i < m.num_vertices(); ++i) {
    EXPECT_NEAR(N.row(i).norm(), 1.0, 1e-12);
    EXPECT_GT(N.row(i).dot(m.V.row(i).normalized()), 0.999) << i;
  }
}

TEST(VertexNormals, SplittingAFaceKeepsTheNormalsOfItsCorners) {
  // Angle weights are independent of how a fan is tessellated: splitting a face at its
  // centroid into three leaves the corner angles of the original vertices unchanged.
  const TriMesh m = make_icosphere(1);
  TriMesh s = m;
  const int f = 7, c = m.num_vertices();
  s.V.conservativeResize(c + 1, 3);
  s.V.row(c) = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))) / 3.0;
  s.F.conservativeResize(m.num_faces() + 2, 3);
  const int a = m.F(f, 0), b = m.F(f, 1), d = m.F(f, 2);
  s.F.row(f) << a, b, c;
  s.F.row(m.num_faces()) << b, d, c;
  s.F.row(m.num_faces() + 1) << d, a, c;
  const MatrixX3d N0 = angle_weighted_normals(m), N1 = angle_weighted_normals(s);
  for (int i = 0; i < m.num_vertices(); ++i) EXPECT_NEAR((N0.row(i) - N1.row(i)).norm(), 0.0, 1e-12) << i;
  EXPECT_NEAR(face_areas(s).sum(), face_areas(m).sum(), 1e-12);
}

TEST(VertexNormals, RotateWithTheMeshAndIgnoreTranslationAndScale) {
  TriMesh m = make_torus(2.0, 0.7, 12, 8);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  TriMesh t = m;
  for (int i = 0; i < m.num_vertices(); ++i)
    t.V.row(i) = (2.5 * R * m.V.row(i).transpose() + Eigen::Vector3d(1, -4, 9)).transpose();
  const MatrixX3d N0 = angle_weighted_normals(m), N1 = angle_weighted_normals(t);
  for (int i = 0; i < m.num_vertices(); ++i)
    EXPECT_NEAR((R * N0.row(i).transpose() - N1.row(i).transpose()).norm(), 0.0, 1e-12) << i;
  EXPECT_NEAR(face_areas(t).sum(), 6.25 * face_areas(m).sum(), 1e-9 * face_areas(t).sum());
}

TEST(VertexNormals, UnusedVertexAndDegenerateFaceGetZero) {
  TriMesh m = make_planar_patch(1, 1);
  m.V.conservativeResize(m.num_vertices() + 1, 3);
  m.V.row(m.num_vertices() - 1) << 5, 5, 5;
  EXPECT_EQ(angle_weighted_normals(m).row(m.num_vertices() - 1).norm(), 0.0);
  TriMesh d;
  d.V.resize(3, 3);
  d.V << 0, 0, 0, 1, 0, 0, 2, 0, 0;  // collinear
  d.F.resize(1, 3);
  d.F << 0, 1, 2;
  EXPECT_EQ(face_normals(d).row(0).norm(), 0.0);
  EXPECT_EQ(face_areas(d)[0], 0.0);
}

}  // namespace
}  // namespace shellmaps
