// Tests of core/offset/distance_gradient_offset.h: the planar closed form (the regularized
// distance of a plane is the plane's own), the exact distance h on an icosphere (checked by
// the closest-point query), nearly radial flow on a sphere, covariance, determinism over
// threads, progress/abort, and in concavities neither folds nor faces squeezed together.
#include "core/offset/distance_gradient_offset.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "core/geometry/closest_point.h"
#include "core/offset/normal_offset.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"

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

TEST(DistanceGradientOffset, PlanarPatchIsExactlyVPlusHNAwayFromItsRim) {
  // phi = G_sigma * d^2 = z^2 + const wherever the smoothing sees only the plane (farther
  // than 3 sigma + 2 cells from the rim), and its grid gradient is exact for a quadratic.
  const TriMesh m = make_planar_patch(24, 24, 6.0, 6.0);
  const int n = m.num_vertices(), k = 3;
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.4);
  MatrixX3d P;
  DistanceGradientReport rep;
  ASSERT_TRUE(distance_gradient_offset(m, h, k, P, {}, &rep).ok());
  ASSERT_EQ(P.rows(), k * n);
  EXPECT_NEAR(rep.sigma, 0.2, 1e-12);
  const double margin = 3 * rep.sigma + 2 * rep.cell;
  int checked = 0;
  for (int l = 1; l <= k; ++l)
    for (int i = 0; i < n; ++i) {
      const double x = m.V(i, 0), y = m.V(i, 1);
      if (std::min({x, y, 6.0 - x, 6.0 - y}) < margin) continue;
      const Eigen::RowVector3d expect = m.V.row(i) + Eigen::RowVector3d(0, 0, 0.4 * l / k);
      EXPECT_NEAR((P.row((l - 1) * n + i) - expect).norm(), 0.0, 1e-9) << l << " " << i;
      ++checked;
    }
  EXPECT_GT(checked, k * n / 4);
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

TEST(DistanceGradientOffset, NearlyRadialOnASphere) {
  // By symmetry the regularized flow from a sphere is radial; only the grid breaks the
  // symmetry, by much less than the height.
  const TriMesh m = make_icosphere(2, 2.0);
  const int n = m.num_vertices();
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.3);
  MatrixX3d P, Q;
  ASSERT_TRUE(distance_gradient_offset(m, h, 2, P).ok());
  ASSERT_TRUE(normal_offset(m, h, 2, Q).ok());
  const double worst = (P - Q).rowwise().norm().maxCoeff();
  RecordProperty("worst_over_h", std::to_string(worst / 0.3));
  EXPECT_LT(worst, 0.05 * 0.3);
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

// The offset of a moved and scaled copy is the moved and scaled offset: to 1e-4 h (rounding,
// carried along the flow) for a translation and a uniform scaling (the field's grid moves and scales with the mesh), to
// a small share of h for a rotation (the grid stays axis-aligned).
void expect_covariant(const TriMesh& m, double h, bool rotate, double tolerance_over_h) {
  const int n = m.num_vertices(), k = 2;
  const double s = 0.37;
  const Eigen::Matrix3d R = rotate ? Eigen::AngleAxisd(2.1, Eigen::Vector3d(-1, 0.5, 0.2).normalized()).toRotationMatrix()
                                   : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d t(-3, 7, 0.5);
  TriMesh mt = m;
  for (int i = 0; i < n; ++i) mt.V.row(i) = (s * R * m.V.row(i).transpose() + t).transpose();
  MatrixX3d P, Pt;
  ASSERT_TRUE(distance_gradient_offset(m, Eigen::VectorXd::Constant(n, h), k, P).ok());
  ASSERT_TRUE(distance_gradient_offset(mt, Eigen::VectorXd::Constant(n, s * h), k, Pt).ok());
  double worst = 0;
  for (int r = 0; r < P.rows(); ++r)
    worst = std::max(worst, (s * R * P.row(r).transpose() + t - Pt.row(r).transpose()).norm());
  EXPECT_LT(worst, tolerance_over_h * s * h) << (rotate ? "rotated" : "translated and scaled");
}

TEST(DistanceGradientOffset, CommutesWithMotionAndUniformScaling) {
  // A torus (saddles: flows cross medial sheets near the inner equator), its vertices
  // jittered so that no start point sits exactly on a sheet.
  TriMesh t = make_torus(1.0, 0.4, 24, 12);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (int i = 0; i < t.num_vertices(); ++i)
    for (int c = 0; c < 3; ++c) t.V(i, c) += u(rng);
  expect_covariant(make_icosphere(3), 0.3, false, 1e-4);
  expect_covariant(t, 0.15, true, 0.05);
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
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(m.num_vertices(), 0.3);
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
  EXPECT_LT(fold_dg, 0.25 * fold_normal) << "dg " << fold_dg << " normal " << fold_normal;
  // Flow lines that do not meet do not squeeze faces to nothing: the literal grad d flow
  // lands whole valleys on their medial sheet (offset faces of almost no area).
  TriMesh o = m;
  o.V = P;
  int squeezed = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    auto area = [&](const MatrixX3d& V) {
      return (V.row(m.F(f, 1)) - V.row(m.F(f, 0))).cross(V.row(m.F(f, 2)) - V.row(m.F(f, 0))).norm();
    };
    squeezed += area(P) < 0.05 * area(m.V) ? 1 : 0;
  }
  RecordProperty("squeezed_dg", squeezed);
  EXPECT_LT(squeezed, m.num_faces() / 100) << squeezed;
}

}  // namespace
}  // namespace shellmaps
