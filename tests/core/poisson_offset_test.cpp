// Tests of core/offset/poisson_offset.h (spec §3.4-§3.5): closed forms, invariances, an
// independent recomputation, and the icosphere cross-check.
#include "core/offset/poisson_offset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include "core/shell/detached_prisms.h"
#include "core/shell/prism_split.h"
#include "core/mesh/procedural_meshes.h"
#include "core/shell/tet_laplacian.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {
namespace {

constexpr PoissonReading kReadings[] = {PoissonReading::Energy, PoissonReading::PaperLsq};

double diag(const TriMesh& m) { return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm(); }

TEST(PoissonOffset, PlanarPatchGivesExactlyVPlusHN) {
  TriMesh mesh = make_planar_patch(6, 5, 2.0, 1.5);
  const int n = mesh.num_vertices();
  for (PoissonReading r : kReadings)
    for (int k : {1, 3}) {
      Eigen::VectorXd h(n);
      for (int i = 0; i < n; ++i) h[i] = 0.2 + 0.05 * (i % 3);  // variable heights stay integrable on a plane
      const PoissonOffsetResult res = poisson_offset(mesh, h, k, r);
      ASSERT_TRUE(res.status.ok()) << res.status.message;
      ASSERT_EQ(res.layer_points.rows(), k * n);
      for (int l = 1; l <= k; ++l)
        for (int i = 0; i < n; ++i) {
          const Eigen::Vector3d expect = mesh.V.row(i).transpose() + Eigen::Vector3d(0, 0, h[i] * l / k);
          EXPECT_LT((res.layer_points.row((l - 1) * n + i).transpose() - expect).norm(), 1e-9);
        }
    }
}

TEST(PoissonOffset, TheTwoReadingsAgreeOnAPlaneAndDifferOnASphere) {
  const TriMesh plane = make_planar_patch(4, 4);
  const Eigen::VectorXd hp = Eigen::VectorXd::Constant(plane.num_vertices(), 0.3);
  const auto a = poisson_offset(plane, hp, 2, PoissonReading::Energy);
  const auto b = poisson_offset(plane, hp, 2, PoissonReading::PaperLsq);
  ASSERT_TRUE(a.status.ok() && b.status.ok());
  EXPECT_LT((a.layer_points - b.layer_points).cwiseAbs().maxCoeff(), 1e-9);
  const TriMesh sphere = make_icosphere(2);
  const Eigen::VectorXd hs = Eigen::VectorXd::Constant(sphere.num_vertices(), 0.3);
  const auto c = poisson_offset(sphere, hs, 1, PoissonReading::Energy);
  const auto d = poisson_offset(sphere, hs, 1, PoissonReading::PaperLsq);
  ASSERT_TRUE(c.status.ok() && d.status.ok());
  EXPECT_GT((c.layer_points - d.layer_points).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(PoissonOffset, RigidMotionAndUniformScalingCommute) {
  const TriMesh mesh = make_torus(2.0, 0.7, 14, 9);
  const int n = mesh.num_vertices();
  Eigen::VectorXd h(n);
  for (int i = 0; i < n; ++i) h[i] = 0.15 + 0.03 * std::sin(0.7 * i);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.83, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::RowVector3d t(1.5, -2.0, 0.25);
  const double s = 3.7;
  TriMesh moved = mesh;
  moved.V = (s * (mesh.V * R.transpose())).rowwise() + t;
  for (PoissonReading r : kReadings) {
    const auto a = poisson_offset(mesh, h, 2, r);
    const auto b = poisson_offset(moved, s * h, 2, r);
    ASSERT_TRUE(a.status.ok() && b.status.ok());
    const MatrixX3d expect = (s * (a.layer_points * R.transpose())).rowwise() + t;
    const double scale = expect.cwiseAbs().maxCoeff();
    EXPECT_LT((b.layer_points - expect).cwiseAbs().maxCoeff(), 1e-9 * scale);
  }
}

// Independent recomputation: reference triplet assembly + Eigen's simplicial LDL^T on the
// dense-sliced unknown block.
MatrixX3d reference_energy_solve(const TriMesh& mesh, const Eigen::VectorXd& h, int k) {
  const int n = mesh.num_vertices();
  Eigen::VectorXi pid;
  const MatrixX4i T = split_prisms(mesh.F, n, k, &pid);
  const MatrixX12d P = detached_tet_corners(mesh, face_normals(mesh), h, k, T, pid);
  TetLaplacian tl;
  EXPECT_TRUE(assemble_tet_laplacian(T, P, (k + 1) * n, tl).ok());
  const Eigen::SparseMatrix<double> L = tl.L.cast<double>();
  Eigen::SparseMatrix<double> LUU = L.bottomRightCorner(k * n, k * n);
  Eigen::SparseMatrix<double> LUB = L.bottomLeftCorner(k * n, n);
  const Eigen::MatrixXd rhs = Eigen::MatrixXd(tl.b).bottomRows(k * n) - LUB * Eigen::MatrixXd(mesh.V);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(LUU);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  return ldlt.solve(rhs);
}

TEST(PoissonOffset, LayeredSolverMatchesAnIndependentSolveForOneAndSeveralLayers) {
  const TriMesh mesh = make_icosphere(2);
  const int n = mesh.num_vertices();
  Eigen::VectorXd h(n);
  for (int i = 0; i < n; ++i) h[i] = 0.2 + 0.05 * std::cos(1.3 * i);
  for (int k : {1, 3}) {
    const auto res = poisson_offset(mesh, h, k, PoissonReading::Energy);
    ASSERT_TRUE(res.status.ok());
    const MatrixX3d ref = reference_energy_solve(mesh, h, k);
    EXPECT_LT((res.layer_points - ref).cwiseAbs().maxCoeff(), 1e-10) << "k = " << k;
  }
}

TEST(PoissonOffset, TopLayerOfKLayersIsCloseToTheSingleLayerSolve) {
  // The detached prisms of k layers stack the k = 1 prism's tets in k slices; on a sphere
  // the top layer is not identical (different tets), but close: within a few % of h.
  const TriMesh mesh = make_icosphere(2);
  const int n = mesh.num_vertices();
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.2);
  const auto one = poisson_offset(mesh, h, 1);
  const auto four = poisson_offset(mesh, h, 4);
  ASSERT_TRUE(one.status.ok() && four.status.ok());
  EXPECT_LT((four.layer_points.bottomRows(n) - one.layer_points).rowwise().norm().maxCoeff(), 0.05 * 0.2);
}

struct SphereStats {
  double mean = 0, spread = 0, min_radius = 0;
};

SphereStats sphere_stats(const MatrixX3d& P) {
  const Eigen::VectorXd r = P.rowwise().norm();
  SphereStats s;
  s.mean = r.mean();
  s.spread = (r.maxCoeff() - r.minCoeff()) / s.mean;
  s.min_radius = r.minCoeff();
  return s;
}

TEST(PoissonOffset, IcosphereOffsetIsOutsideAndNearlySpherical) {
  const TriMesh mesh = make_icosphere(4);
  ASSERT_EQ(mesh.num_vertices(), 2562);
  const double d = diag(mesh);
  for (double frac : {0.10, 0.02}) {
    const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), frac * d);
    const auto res = poisson_offset(mesh, h, 1);
    ASSERT_TRUE(res.status.ok());
    const SphereStats s = sphere_stats(res.layer_points);
    // Every offset vertex outside the base (unit sphere, circumscribing its triangles).
    EXPECT_GT(s.min_radius, 1.0);
    EXPECT_LT(s.spread, 0.01);
    // The offset keeps a sizeable part of h, never more than h.
    EXPECT_GT(s.mean - 1.0, 0.5 * frac * d);
    EXPECT_LT(s.mean - 1.0, 1.0 * frac * d);
    // Spec §3.5 cross-check (Loop-subdivided icosphere; ours is midpoint-subdivided, so the
    // vertex distribution differs slightly): mean radius 1.3057 at 10%, 1.0689 at 2%.
    EXPECT_NEAR(s.mean, frac > 0.05 ? 1.3057 : 1.0689, 2e-3);
    std::printf("[ icosphere(4) h = %.0f%% diag = %.4f ] mean radius %.4f (%.3f h), spread %.3f%%\n", frac * 100,
                frac * d, s.mean, (s.mean - 1.0) / (frac * d), 100 * s.spread);
  }
}

TEST(PoissonOffset, BadArgumentsAreNamed) {
  const TriMesh mesh = make_planar_patch(2, 2);
  const int n = mesh.num_vertices();
  Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.1);
  EXPECT_EQ(poisson_offset(mesh, h, 0).status.code, StatusCode::InvalidArgument);
  for (double bad : {0.0, -0.5, std::nan("")}) {
    Eigen::VectorXd hb = h;
    hb[4] = bad;
    const Status s = poisson_offset(mesh, hb, 1).status;
    EXPECT_EQ(s.code, StatusCode::InvalidArgument);
    EXPECT_EQ(s.vertex, 4);
  }
  EXPECT_EQ(poisson_offset(mesh, Eigen::VectorXd::Constant(n - 1, 0.1), 1).status.code, StatusCode::InvalidArgument);
  Progress stop;
  stop.aborted = [] { return true; };
  EXPECT_EQ(poisson_offset(mesh, h, 1, PoissonReading::Energy, stop).status.code, StatusCode::Aborted);
}

}  // namespace
}  // namespace shellmaps
