// The barrier offset's energy and Newton system (core/offset/barrier/barrier_problem.h): the
// gradient against central differences of the energy, the assembled Hessian (upper triangle)
// against central differences of the gradient where every per-tet projection is the identity
// (all singular values above 1: every mode's eigenvalue positive), positive semidefinite
// elsewhere, and the same values whatever the thread count; on one and two layers.
#include "core/offset/barrier/barrier_problem.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"
#include "core/shell/prism_split.h"

using namespace shellmaps;
using barrier_detail::BarrierProblem;
using barrier_detail::Density;

namespace {

constexpr double kH = 0.1;

// The icosphere offset along its vertex normals by kH in `layers` layers.
struct SphereShell {
  TriMesh mesh = make_icosphere(1);
  Shell shell;
  explicit SphereShell(int layers) {
    const int n = mesh.num_vertices();
    shell.base_vertices = n;
    shell.base_faces = mesh.num_faces();
    shell.layers = layers;
    shell.X.resize(static_cast<Eigen::Index>(layers + 1) * n, 3);
    for (int l = 0; l <= layers; ++l)
      shell.X.middleRows(static_cast<Eigen::Index>(l) * n, n) = mesh.V + (kH * l / layers) * mesh.V.rowwise().normalized();
    shell.T = split_prisms(mesh.F, n, layers, &shell.prism_id, &shell.layer);
  }
};

// The symmetric matrix whose upper triangle H stores (every stored entry must be in it, or
// in a diagonal 3x3 block).
Eigen::MatrixXd full_from_upper(const SparseMatrixL& H) {
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(H.rows(), H.cols());
  for (Eigen::Index c = 0; c < H.outerSize(); ++c)
    for (SparseMatrixL::InnerIterator it(H, c); it; ++it) {
      EXPECT_TRUE(it.row() <= it.col() || it.row() / 3 == it.col() / 3) << it.row() << " " << it.col();
      if (it.row() <= it.col()) F(it.row(), it.col()) = F(it.col(), it.row()) = it.value();
    }
  return F;
}

// Offset points moved by a random amount (relative to kH) from the shell's, seeded.
MatrixX3d perturbed(const Shell& s, double amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  MatrixX3d X = s.X;
  for (Eigen::Index r = s.base_vertices; r < X.rows(); ++r)
    for (int c = 0; c < 3; ++c) X(r, c) += amount * kH * u(rng);
  return X;
}

void expect_derivatives(BarrierEnergy energy, int layers) {
  SphereShell s(layers);
  const int n = s.mesh.num_vertices();
  const Eigen::Index nu = static_cast<Eigen::Index>(layers) * n;
  BarrierProblem p(s.shell, Density{energy, 0.02}, 1);
  // Reference heights 0.6 kH and the shell scaled by 1.5 about the centre: every singular value
  // of J lies well above 1, where every mode of the analytic eigensystem has a positive
  // eigenvalue, so the projected Hessian is the Hessian.
  ASSERT_TRUE(p.set_reference(s.mesh, face_normals(s.mesh), Eigen::VectorXd::Constant(n, 0.6 * kH)).ok());
  MatrixX3d X = 1.5 * perturbed(s.shell, 0.05, 1);
  X.topRows(n) = 1.5 * s.shell.X.topRows(n);
  Eigen::MatrixXd G, G1;
  p.newton_system(X, G);
  p.gradient(X, G1);
  EXPECT_LE((G - G1).norm(), 1e-12 * G.norm());
  const Eigen::MatrixXd H = full_from_upper(p.hessian());
  ASSERT_EQ(H.rows(), 3 * nu);
  const double eps = 1e-6;
  double worst_g = 0, worst_h = 0;
  for (Eigen::Index u = 0; u < nu; u += 3)  // every third unknown, all its coordinates
    for (int c = 0; c < 3; ++c) {
      MatrixX3d Xp = X, Xm = X;
      Xp(n + u, c) += eps;
      Xm(n + u, c) -= eps;
      const double fd = (p.energy(Xp) - p.energy(Xm)) / (2 * eps);
      worst_g = std::max(worst_g, std::abs(fd - G(u, c)) / (1 + std::abs(G(u, c))));
      Eigen::MatrixXd Gp, Gm;
      p.gradient(Xp, Gp);
      p.gradient(Xm, Gm);
      for (Eigen::Index v = 0; v < nu; ++v)
        for (int d = 0; d < 3; ++d) {
          const double fdh = (Gp(v, d) - Gm(v, d)) / (2 * eps);
          worst_h = std::max(worst_h, std::abs(fdh - H(3 * v + d, 3 * u + c)) / (1 + H.diagonal().cwiseAbs().maxCoeff()));
        }
    }
  EXPECT_LT(worst_g, 1e-6);
  EXPECT_LT(worst_h, 1e-6);
}

}  // namespace

TEST(BarrierProblem, NewtonSystemIsTheGradientAndHessianWhereNothingIsProjected) {
  expect_derivatives(BarrierEnergy::SymmetricDirichlet, 1);
  expect_derivatives(BarrierEnergy::ArapInverse, 1);
  expect_derivatives(BarrierEnergy::ArapInverse, 2);
}

TEST(BarrierProblem, ProjectedHessianIsPositiveSemidefiniteAndThreadIndependent) {
  // A strongly perturbed two-layer shell (singular values on both sides of 1, so modes are
  // clamped): the assembled H has no negative eigenvalue beyond rounding, and the values do
  // not depend on the thread count.
  for (BarrierEnergy e : {BarrierEnergy::ArapInverse, BarrierEnergy::Conformal, BarrierEnergy::Stretch}) {
    SphereShell s(2);
    const int n = s.mesh.num_vertices();
    const MatrixX3d X = perturbed(s.shell, 0.15, 2);
    BarrierProblem p1(s.shell, Density{e, 0.02}, 1), p2(s.shell, Density{e, 0.02}, 2);
    ASSERT_TRUE(p1.set_reference(s.mesh, face_normals(s.mesh), Eigen::VectorXd::Constant(n, kH)).ok());
    ASSERT_TRUE(p2.set_reference(s.mesh, face_normals(s.mesh), Eigen::VectorXd::Constant(n, kH)).ok());
    ASSERT_TRUE(std::isfinite(p1.energy(X)));
    Eigen::MatrixXd G1, G2;
    p1.newton_system(X, G1);
    p2.newton_system(X, G2);
    EXPECT_EQ(G1, G2);
    const SparseMatrixL& H1 = p1.hessian();
    const SparseMatrixL& H2 = p2.hessian();
    ASSERT_EQ(H1.nonZeros(), H2.nonZeros());
    for (Eigen::Index k = 0; k < H1.nonZeros(); ++k) ASSERT_EQ(H1.valuePtr()[k], H2.valuePtr()[k]);
    const Eigen::MatrixXd H = full_from_upper(H1);
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues();
    EXPECT_GE(ev.minCoeff(), -1e-10 * ev.maxCoeff());
    EXPECT_GT(ev.maxCoeff(), 0);
  }
}

TEST(BarrierProblem, MaxStepIsTheSmallestTetRootAndHonoursItsLimit) {
  // Random directions of several sizes: the bound equals the minimum over tets of the smallest
  // positive root of det(Q + a dQ) (solved for every tet here, without the pruning), whatever
  // the thread count; with a limit above it, the same; below it, a value above the limit.
  SphereShell s(2);
  const int n = s.mesh.num_vertices();
  BarrierProblem p1(s.shell, Density{BarrierEnergy::ArapInverse, 0.02}, 1), p2(s.shell, Density{BarrierEnergy::ArapInverse, 0.02}, 3);
  ASSERT_TRUE(p1.set_reference(s.mesh, face_normals(s.mesh), Eigen::VectorXd::Constant(n, kH)).ok());
  ASSERT_TRUE(p2.set_reference(s.mesh, face_normals(s.mesh), Eigen::VectorXd::Constant(n, kH)).ok());
  const MatrixX3d& X = s.shell.X;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double size : {0.01, 0.3, 3.0}) {
    MatrixX3d dX = MatrixX3d::Zero(X.rows(), 3);
    for (Eigen::Index r = n; r < X.rows(); ++r)
      for (int c = 0; c < 3; ++c) dX(r, c) = size * kH * u(rng);
    double brute = barrier_detail::kInf;
    for (Eigen::Index t = 0; t < s.shell.T.rows(); ++t) {
      Eigen::Vector3d A[3], B[3];
      for (int j = 0; j < 3; ++j) {
        A[j] = (X.row(s.shell.T(t, j + 1)) - X.row(s.shell.T(t, 0))).transpose();
        B[j] = (dX.row(s.shell.T(t, j + 1)) - dX.row(s.shell.T(t, 0))).transpose();
      }
      double c[4];
      det_cubic(A, B, c);
      brute = std::min(brute, smallest_positive_cubic_root(c));
    }
    ASSERT_LT(brute, barrier_detail::kInf) << size;
    EXPECT_EQ(p1.max_step(X, dX), brute) << size;
    EXPECT_EQ(p2.max_step(X, dX), brute) << size;
    EXPECT_EQ(p1.max_step(X, dX, 2 * brute), brute) << size;
    EXPECT_GT(p1.max_step(X, dX, 0.5 * brute), 0.5 * brute) << size;
  }
}
