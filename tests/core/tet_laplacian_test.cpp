// Tests of core/shell/tet_laplacian.h (spec §3.2-§3.3).
#include "core/shell/tet_laplacian.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/shell/detached_prisms.h"
#include "core/shell/prism_split.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {
namespace {

TEST(TetLaplacian, BasisGradientsAreDualToTheEdges) {
  Eigen::Vector3d p[4] = {{0.1, 0.2, -0.3}, {1.2, 0.1, 0.0}, {0.3, 0.9, 0.2}, {0.2, 0.4, 1.1}};
  Eigen::Vector3d g[4];
  double vol = 0;
  ASSERT_TRUE(tet_basis_gradients(p, g, vol));
  // lambda_j(p_i) = delta_ij and the lambdas are affine: g_j . (p_i - p_m) = delta_ji - delta_jm.
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(g[j].dot(p[i] - p[0]), (i == j) - (j == 0), 1e-12);
  EXPECT_NEAR(vol, std::abs((p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0])) / 6.0, 1e-14);
  Eigen::Vector3d flat[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_FALSE(tet_basis_gradients(flat, g, vol));
}

// The 6-point shell of one detached prism over a slanted triangle.
struct OnePrism {
  TriMesh mesh;
  Eigen::VectorXd h;
  MatrixX4i T;
  MatrixX12d P;
  MatrixX3d X;  // detached coordinates of the 6 points (one prism: no duplicates)
};

OnePrism one_prism() {
  OnePrism o;
  o.mesh.V.resize(3, 3);
  o.mesh.V << 0.1, 0.0, 0.2, 1.0, 0.3, -0.1, 0.2, 1.1, 0.4;
  o.mesh.F.resize(1, 3);
  o.mesh.F << 2, 0, 1;
  o.h = Eigen::Vector3d(0.3, 0.5, 0.4);
  Eigen::VectorXi pid;
  o.T = split_prisms(o.mesh.F, 3, 1, &pid);
  const MatrixX3d N = face_normals(o.mesh);
  o.P = detached_tet_corners(o.mesh, N, o.h, 1, o.T, pid);
  o.X.resize(6, 3);
  for (int l = 0; l < 2; ++l)
    for (int i = 0; i < 3; ++i) o.X.row(l * 3 + i) = detached_point(o.mesh, N.row(0).transpose(), o.h, 1, l, i).transpose();
  return o;
}

TEST(TetLaplacian, RowsSumToZeroAndLinearFunctionsAreReproduced) {
  const OnePrism o = one_prism();
  TetLaplacian tl;
  ASSERT_TRUE(assemble_tet_laplacian(o.T, o.P, 6, tl).ok());
  const Eigen::MatrixXd L = Eigen::MatrixXd(tl.L);
  EXPECT_LT((L * Eigen::VectorXd::Ones(6)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((L - L.transpose()).cwiseAbs().maxCoeff(), 1e-14);
  // Div grad x = Div e_x: L x = b for the detached coordinates (spec §3.3).
  EXPECT_LT((L * Eigen::MatrixXd(o.X) - Eigen::MatrixXd(tl.b)).cwiseAbs().maxCoeff(), 1e-12);
  // b sums to zero over the points (sum of the basis gradients of each tet vanishes).
  EXPECT_LT(tl.b.colwise().sum().cwiseAbs().maxCoeff(), 1e-13);
}

// A shell's reference L and b by triplets over its detached tets.
TetLaplacian reference(const TriMesh& mesh, const Eigen::VectorXd& h, int k) {
  Eigen::VectorXi pid;
  const MatrixX4i T = split_prisms(mesh.F, mesh.num_vertices(), k, &pid);
  const MatrixX12d P = detached_tet_corners(mesh, face_normals(mesh), h, k, T, pid);
  TetLaplacian tl;
  EXPECT_TRUE(assemble_tet_laplacian(T, P, (k + 1) * mesh.num_vertices(), tl).ok());
  return tl;
}

Eigen::VectorXd varying_height(int n) {
  Eigen::VectorXd h(n);
  for (int i = 0; i < n; ++i) h[i] = 0.1 + 0.02 * ((i * 7) % 5);
  return h;
}

TEST(TetLaplacian, ShellAssemblyMatchesTheTripletReference) {
  const TriMesh mesh = make_icosphere(1);
  const int n = mesh.num_vertices(), k = 2;
  const Eigen::VectorXd h = varying_height(n);
  const TetLaplacian ref = reference(mesh, h, k);
  ShellSystem sys;
  ASSERT_TRUE(assemble_shell_laplacian(mesh, h, k, ShellLaplacianPart::Full, sys).ok());
  const Eigen::MatrixXd Lr = Eigen::MatrixXd(ref.L), L = Eigen::MatrixXd(sys.M);
  ASSERT_EQ(L.rows(), (k + 1) * n);
  EXPECT_LT((L - Lr).cwiseAbs().maxCoeff(), 1e-12 * Lr.cwiseAbs().maxCoeff());
  EXPECT_LT((sys.rhs - ref.b).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((L * Eigen::VectorXd::Ones(L.rows())).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((L - L.transpose()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(TetLaplacian, EnergySystemIsTheUpperUnknownBlockWithBoundaryMovedRight) {
  const TriMesh mesh = make_torus(2.0, 0.7, 10, 7);
  const int n = mesh.num_vertices(), k = 3;
  const Eigen::VectorXd h = varying_height(n);
  const TetLaplacian ref = reference(mesh, h, k);
  const Eigen::MatrixXd Lr = Eigen::MatrixXd(ref.L);
  const Eigen::MatrixXd LUU = Lr.bottomRightCorner(k * n, k * n);
  const Eigen::MatrixXd LUB = Lr.bottomLeftCorner(k * n, n);
  const Eigen::MatrixXd rhs_ref = Eigen::MatrixXd(ref.b).bottomRows(k * n) - LUB * Eigen::MatrixXd(mesh.V);
  ShellSystem sys;
  ASSERT_TRUE(assemble_shell_laplacian(mesh, h, k, ShellLaplacianPart::EnergyUnknowns, sys).ok());
  const Eigen::MatrixXd M = Eigen::MatrixXd(sys.M);
  ASSERT_EQ(M.rows(), k * n);
  const Eigen::MatrixXd upper = LUU.triangularView<Eigen::Upper>();
  EXPECT_LT((M - upper).cwiseAbs().maxCoeff(), 1e-12 * LUU.cwiseAbs().maxCoeff());
  EXPECT_LT((Eigen::MatrixXd(sys.rhs) - rhs_ref).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TetLaplacian, UnknownBlockIsSymmetricPositiveDefinite) {
  const TriMesh mesh = make_icosphere(1);
  const int n = mesh.num_vertices(), k = 2;
  ShellSystem sys;
  ASSERT_TRUE(assemble_shell_laplacian(mesh, Eigen::VectorXd::Constant(n, 0.2), k,
                                       ShellLaplacianPart::EnergyUnknowns, sys).ok());
  const Eigen::MatrixXd U = Eigen::MatrixXd(sys.M);
  const Eigen::MatrixXd A = Eigen::MatrixXd(U.selfadjointView<Eigen::Upper>());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
  ASSERT_EQ(es.info(), Eigen::Success);
  EXPECT_GT(es.eigenvalues().minCoeff(), 1e-8 * es.eigenvalues().maxCoeff());
}

TEST(TetLaplacian, ThreadCountDoesNotChangeTheBits) {
  const TriMesh mesh = make_icosphere(3);
  const Eigen::VectorXd h = varying_height(mesh.num_vertices());
  ShellSystem a, b;
  ASSERT_TRUE(assemble_shell_laplacian(mesh, h, 2, ShellLaplacianPart::Full, a, 1).ok());
  ASSERT_TRUE(assemble_shell_laplacian(mesh, h, 2, ShellLaplacianPart::Full, b, 3).ok());
  ASSERT_EQ(a.M.nonZeros(), b.M.nonZeros());
  for (Eigen::Index e = 0; e < a.M.nonZeros(); ++e) ASSERT_EQ(a.M.valuePtr()[e], b.M.valuePtr()[e]);
  EXPECT_TRUE((a.rhs.array() == b.rhs.array()).all());
}

TEST(TetLaplacian, DegenerateTetIsReportedByIndex) {
  MatrixX4i T(1, 4);
  T << 0, 1, 2, 3;
  MatrixX12d P(1, 12);
  P << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  TetLaplacian tl;
  const Status s = assemble_tet_laplacian(T, P, 4, tl);
  EXPECT_EQ(s.code, StatusCode::InvalidMesh);
  EXPECT_EQ(s.face, 0);
}

}  // namespace
}  // namespace shellmaps
