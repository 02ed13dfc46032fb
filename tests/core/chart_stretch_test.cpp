// Tests of core/stretch/chart_stretch.h (Sander et al. 2001 2D stretch): closed forms for scaled
// isometries and anisotropic scalings, invariance under rigid motions, an independent
// recomputation by the SVD of the Jacobian, and +inf for flipped UV triangles.
#include "core/stretch/chart_stretch.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

// Sets UV of every corner to A * (x, y) + t, where (x, y) are the corner's position.
void set_affine_uv(TriMesh& m, const Eigen::Matrix2d& A, const Eigen::Vector2d& t) {
  m.UV.resize(m.num_faces(), 6);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector2d p(m.V(m.F(f, c), 0), m.V(m.F(f, c), 1));
      const Eigen::Vector2d uv = A * p + t;
      m.UV(f, 2 * c) = uv[0];
      m.UV(f, 2 * c + 1) = uv[1];
    }
}

Eigen::Matrix2d rot(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

TEST(ChartStretch, ScaledRotatedIsometryIsOne) {
  TriMesh m = make_planar_patch(7, 5, 2.0, 1.5);
  const double k = 0.37;
  set_affine_uv(m, k * rot(0.8), Eigen::Vector2d(3.0, -1.0));
  const ChartStretch s = compute_chart_stretch(m);
  ASSERT_EQ(s.face_l2.size(), m.num_faces());
  EXPECT_EQ(s.flipped, 0);
  for (int f = 0; f < m.num_faces(); ++f) {
    EXPECT_NEAR(s.face_l2[f], 1.0 / k, 1e-12) << f;
    EXPECT_NEAR(s.face_linf[f], 1.0 / k, 1e-12) << f;
  }
  EXPECT_NEAR(s.l2_raw, 1.0 / k, 1e-12);
  EXPECT_NEAR(s.l2, 1.0, 1e-12);
  EXPECT_NEAR(s.linf, 1.0, 1e-12);
}

TEST(ChartStretch, RigidMotionOfTheSurfaceChangesNothing) {
  TriMesh m = make_planar_patch(6, 6);
  Eigen::Matrix2d A;
  A << 1.3, 0.4, -0.2, 0.7;  // a generic (sheared) map
  set_affine_uv(m, A, Eigen::Vector2d(0.1, 0.2));
  const ChartStretch before = compute_chart_stretch(m);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (int i = 0; i < m.num_vertices(); ++i)
    m.V.row(i) = (R * m.V.row(i).transpose() + Eigen::Vector3d(5, -2, 1)).transpose();
  const ChartStretch after = compute_chart_stretch(m);
  EXPECT_NEAR(after.l2, before.l2, 1e-12);
  EXPECT_NEAR(after.linf, before.linf, 1e-12);
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_NEAR(after.face_l2[f], before.face_l2[f], 1e-12);
}

TEST(ChartStretch, AnisotropicScalingHasItsClosedForm) {
  TriMesh m = make_planar_patch(5, 4);
  const double k1 = 2.0, k2 = 0.5, theta = 0.3;
  // uv = R(theta) diag(k1, k2) (x, y): the surface-from-uv map has singular values 1/k1, 1/k2.
  set_affine_uv(m, rot(theta) * Eigen::Vector2d(k1, k2).asDiagonal(), Eigen::Vector2d::Zero());
  const ChartStretch s = compute_chart_stretch(m);
  const double l2 = std::sqrt((1 / (k1 * k1) + 1 / (k2 * k2)) / 2), linf = std::max(1 / k1, 1 / k2);
  for (int f = 0; f < m.num_faces(); ++f) {
    EXPECT_NEAR(s.face_l2[f], l2, 1e-12);
    EXPECT_NEAR(s.face_linf[f], linf, 1e-12);
  }
  const double norm = std::sqrt(k1 * k2);  // sqrt(sum A2 / sum A3)
  EXPECT_NEAR(s.l2, l2 * norm, 1e-12);
  EXPECT_NEAR(s.linf, linf * norm, 1e-12);
  EXPECT_GT(s.l2, 1.0);
}

TEST(ChartStretch, MatchesTheSingularValuesOfTheJacobian) {
  // Random UVs on a sphere (kept positively oriented): Gamma and gamma by Eigen's SVD of
  // the 3x2 Jacobian [S_s S_t], computed here from the inverse of the UV edge matrix.
  TriMesh m = make_icosphere(2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  m.UV.resize(m.num_faces(), 6);
  for (int f = 0; f < m.num_faces(); ++f) {
    for (int j = 0; j < 6; ++j) m.UV(f, j) = U(rng);
    const double a = (m.UV(f, 2) - m.UV(f, 0)) * (m.UV(f, 5) - m.UV(f, 1)) -
                     (m.UV(f, 4) - m.UV(f, 0)) * (m.UV(f, 3) - m.UV(f, 1));
    if (a < 0) std::swap(m.UV(f, 2), m.UV(f, 4)), std::swap(m.UV(f, 3), m.UV(f, 5));
  }
  const ChartStretch s = compute_chart_stretch(m);
  double s3 = 0, s2 = 0, acc = 0, mx = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    Eigen::Matrix<double, 3, 2> Q;
    Eigen::Matrix2d P;
    for (int c = 0; c < 2; ++c) {
      Q.col(c) = (m.V.row(m.F(f, c + 1)) - m.V.row(m.F(f, 0))).transpose();
      P.col(c) << m.UV(f, 2 * (c + 1)) - m.UV(f, 0), m.UV(f, 2 * (c + 1) + 1) - m.UV(f, 1);
    }
    const Eigen::Matrix<double, 3, 2> J = Q * P.inverse();
    const Eigen::Vector2d g = Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>>(J).singularValues();
    const double l2 = std::sqrt((g[0] * g[0] + g[1] * g[1]) / 2);
    EXPECT_NEAR(s.face_l2[f], l2, 1e-9 * l2) << f;
    EXPECT_NEAR(s.face_linf[f], g[0], 1e-9 * g[0]) << f;
    const double a3 = 0.5 * Q.col(0).cross(Q.col(1)).norm();
    s3 += a3;
    s2 += 0.5 * P.determinant();
    acc += a3 * l2 * l2;
    mx = std::max(mx, g[0]);
  }
  EXPECT_NEAR(s.l2, std::sqrt(acc / s3) * std::sqrt(s2 / s3), 1e-9 * s.l2);
  EXPECT_NEAR(s.linf, mx * std::sqrt(s2 / s3), 1e-9 * s.linf);
  EXPECT_GE(s.l2, 1.0);  // the lower bound of the normalization
}

TEST(ChartStretch, FlippedTriangleIsInfinite) {
  TriMesh m = make_planar_patch(3, 3);
  std::swap(m.UV(4, 2), m.UV(4, 4));
  std::swap(m.UV(4, 3), m.UV(4, 5));
  const ChartStretch s = compute_chart_stretch(m);
  EXPECT_EQ(s.flipped, 1);
  EXPECT_TRUE(std::isinf(s.face_l2[4]));
  EXPECT_TRUE(std::isinf(s.l2));
  EXPECT_TRUE(std::isfinite(s.face_l2[3]));
}

TEST(ChartStretch, NoUVsGivesEmptyArrays) {
  const ChartStretch s = compute_chart_stretch(make_icosphere(1));
  EXPECT_EQ(s.face_l2.size(), 0);
  EXPECT_EQ(s.l2, 0.0);
}

}  // namespace
}  // namespace shellmaps
