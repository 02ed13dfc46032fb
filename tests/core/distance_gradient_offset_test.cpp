// Tests of core/distance_gradient_offset.h: the planar closed form, the exact distance h
// on an icosphere (checked by the closest-point query) and agreement with the normal
// offset on convex meshes (flow lines from a convex vertex are straight normal rays),
// covariance, determinism over threads, progress/abort, and smoothness in concavities.
#include "core/distance_gradient_offset.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "core/closest_point.h"
#include "core/normal_offset.h"
#include "core/procedural_meshes.h"
#include "core/vertex_normals.h"

namespace shellmaps {
namespace {

// A sphere with radial bumps: concave valleys between convex hills (the test's own mesh).
TriMesh bumpy_sphere(int subdivisions, double amplitude, double frequency = 4) {
  TriMesh m = make_icosphere(subdivisions);
  for (int i = 0; i < m.num_vertices(); ++i) {
    const Eigen::Vector3d p = m.V.row(i).transpose();
    const double r = 1.0 + amplitude * std::sin(frequency * p.x()) * std::sin(frequency * p.y()) *
                                          std::sin(frequency * p.z());
    m.V.row(i) = (r * p).transpose();
  }
  return m;
}

double diagonal(const TriMesh& m) { return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm(); }

TEST(DistanceGradientOffset, PlanarPatchIsExactlyVPlusHN) {
  const TriMesh m = make_planar_patch(8, 5, 2.0, 1.25);
  const int n = m.num_vertices(), k = 3;
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.4);
  MatrixX3d P;
  ASSERT_TRUE(distance_gradient_offset(m, h, k, P).ok());
  ASSERT_EQ(P.rows(), k * n);
  for (int l = 1; l <= k; ++l)
    for (int i = 0; i < n; ++i) {
      const Eigen::RowVector3d expect = m.V.row(i) + Eigen::RowVector3d(0, 0, 0.4 * l / k);
      EXPECT_NEAR((P.row((l - 1) * n + i) - expect).norm(), 0.0, 1e-12) << l << " " << i;
    }
}

TEST(DistanceGradientOffset, IcosphereLayersAreAtTheirDistanceAndOutside) {
  const TriMesh m = make_icosphere(3);
  const int n = m.num_vertices(), k = 2;
  const double h = 0.1 * diagonal(m);
  MatrixX3d P;
  DistanceGradientReport rep;
  ASSERT_TRUE(distance_gradient_offset(m, Eigen::VectorXd::Constant(n, h), k, P, {}, &rep).ok());
  EXPECT_EQ(rep.unconverged, 0);
  EXPECT_NEAR(rep.min_reached, 1.0, 1e-9);
  const ClosestPointQuery q(m.V, m.F);
  for (int l = 1; l <= k; ++l)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d x = P.row((l - 1) * n + i).transpose();
      EXPECT_NEAR(std::sqrt(q.closest(x).squared_distance), h * l / k, 1e-9 * h) << l << " " << i;
      EXPECT_GT(x.norm(), 1.0) << i;  // outside the base (inscribed in the unit sphere)
    }
}

TEST(DistanceGradientOffset, EqualsTheNormalOffsetOnAConvexMesh) {
  // From a convex vertex the closest point of v + eps N is v itself (N lies in its normal
  // cone), so the flow line is the straight ray v + t N: the normal offset.
  const TriMesh m = make_icosphere(2, 2.0);
  const int n = m.num_vertices();
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.3);
  MatrixX3d P, Q;
  ASSERT_TRUE(distance_gradient_offset(m, h, 2, P).ok());
  ASSERT_TRUE(normal_offset(m, h, 2, Q).ok());
  EXPECT_LT((P - Q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(DistanceGradientOffset, VariableHeightIsReachedPerVertex) {
  const TriMesh m = bumpy_sphere(3, 0.1);
  const int n = m.num_vertices();
  Eigen::VectorXd h(n);
  for (int i = 0; i < n; ++i) h[i] = 0.02 + 0.05 * (1.0 + m.V(i, 0));
  MatrixX3d P;
  DistanceGradientReport rep;
  ASSERT_TRUE(distance_gradient_offset(m, h, 1, P, {}, &rep).ok());
  const ClosestPointQuery q(m.V, m.F);
  int off = 0;
  for (int i = 0; i < n; ++i)
    if (std::abs(std::sqrt(q.closest(P.row(i).transpose()).squared_distance) - h[i]) > 1e-9 * h[i]) ++off;
  EXPECT_EQ(off, rep.unconverged);
  EXPECT_LE(rep.unconverged, n / 100);
}

void expect_covariant(const TriMesh& m, double h) {
  const int n = m.num_vertices(), k = 2;
  const double s = 0.37;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(2.1, Eigen::Vector3d(-1, 0.5, 0.2).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(-3, 7, 0.5);
  TriMesh mt = m;
  for (int i = 0; i < n; ++i) mt.V.row(i) = (s * R * m.V.row(i).transpose() + t).transpose();
  MatrixX3d P, Pt;
  ASSERT_TRUE(distance_gradient_offset(m, Eigen::VectorXd::Constant(n, h), k, P).ok());
  ASSERT_TRUE(distance_gradient_offset(mt, Eigen::VectorXd::Constant(n, s * h), k, Pt).ok());
  const double scale = s * diagonal(m);
  double worst = 0;
  for (int r = 0; r < P.rows(); ++r)
    worst = std::max(worst, (s * R * P.row(r).transpose() + t - Pt.row(r).transpose()).norm());
  EXPECT_LT(worst, 1e-6 * scale);
}

TEST(DistanceGradientOffset, CommutesWithRigidMotionAndUniformScaling) {
  // A torus (saddles: flows cross medial sheets near the inner equator), its vertices
  // jittered so that no start point sits exactly on a sheet (an exact tie, which the
  // closest-point query breaks by face order, frame-dependently).
  TriMesh t = make_torus(1.0, 0.4, 24, 12);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (int i = 0; i < t.num_vertices(); ++i)
    for (int c = 0; c < 3; ++c) t.V(i, c) += u(rng);
  expect_covariant(t, 0.15);
  expect_covariant(make_icosphere(3), 0.3);
}

TEST(DistanceGradientOffset, DeterministicWhateverTheThreadCount) {
  const TriMesh m = bumpy_sphere(3, 0.12);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(m.num_vertices(), 0.2);
  MatrixX3d P1, P3;
  ASSERT_TRUE(distance_gradient_offset(m, h, 2, P1, {}, nullptr, 1).ok());
  ASSERT_TRUE(distance_gradient_offset(m, h, 2, P3, {}, nullptr, 3).ok());
  EXPECT_EQ((P1 - P3).cwiseAbs().maxCoeff(), 0.0);
}

TEST(DistanceGradientOffset, ReportsProgressAndHonoursAbort) {
  const TriMesh m = make_icosphere(3);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(m.num_vertices(), 0.1);
  std::vector<double> seen;
  Progress p;
  p.report = [&](double f, const std::string&) { seen.push_back(f); };
  MatrixX3d P;
  ASSERT_TRUE(distance_gradient_offset(m, h, 1, P, p).ok());
  ASSERT_GE(seen.size(), 3u);
  for (size_t j = 1; j < seen.size(); ++j) EXPECT_GE(seen[j], seen[j - 1]);
  EXPECT_EQ(seen.back(), 1.0);
  p.aborted = [] { return true; };
  const Status st = distance_gradient_offset(m, h, 1, P, p);
  EXPECT_EQ(st.code, StatusCode::Aborted);
  EXPECT_EQ(P.rows(), 0);
}

TEST(DistanceGradientOffset, RejectsBadHeightNamingTheVertex) {
  const TriMesh m = make_icosphere(1);
  Eigen::VectorXd h = Eigen::VectorXd::Constant(m.num_vertices(), 0.1);
  h[17] = -0.5;
  MatrixX3d P;
  const Status st = distance_gradient_offset(m, h, 1, P);
  EXPECT_EQ(st.code, StatusCode::InvalidArgument);
  EXPECT_EQ(st.vertex, 17);
  EXPECT_EQ(distance_gradient_offset(m, Eigen::VectorXd::Constant(m.num_vertices(), 0.1), 0, P).code,
            StatusCode::InvalidArgument);
}

TEST(DistanceGradientOffset, FoldsLessThanTheNormalOffsetInConcavities) {
  // In a valley narrower than h the normals of the two slopes cross, so the normal offset
  // folds over (offset faces whose normal turns against their base face's); the flow along
  // grad d follows the medial sheet instead and folds far less. Measure: folded faces.
  const TriMesh m = bumpy_sphere(4, 0.12, 8);
  const int n = m.num_vertices();
  const double h = 0.1 * diagonal(m);
  MatrixX3d P, Q;
  ASSERT_TRUE(distance_gradient_offset(m, Eigen::VectorXd::Constant(n, h), 1, P).ok());
  ASSERT_TRUE(normal_offset(m, Eigen::VectorXd::Constant(n, h), 1, Q).ok());
  auto folded = [&](const MatrixX3d& top) {
    TriMesh o = m;
    o.V = top;
    const MatrixX3d FB = face_normals(m), FO = face_normals(o);
    int count = 0;
    for (int f = 0; f < m.num_faces(); ++f) count += FB.row(f).dot(FO.row(f)) < 0 ? 1 : 0;
    return count;
  };
  const int fold_dg = folded(P), fold_normal = folded(Q);
  RecordProperty("folded_dg", fold_dg);
  RecordProperty("folded_normal", fold_normal);
  EXPECT_GT(fold_normal, m.num_faces() / 50);  // the case is hard enough to fold the baseline
  EXPECT_LT(fold_dg, 0.75 * fold_normal) << "dg " << fold_dg << " normal " << fold_normal;
}

}  // namespace
}  // namespace shellmaps
