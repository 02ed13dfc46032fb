// The flip-free line search (core/offset/barrier/flip_free_line_search.h): the step it accepts
// lies under the flip-free bound, passes the Armijo test recomputed here, leaves every tet
// positively oriented (signed volumes recomputed), stays under the height ceiling (spec §10),
// and an ascent direction finds no step.
#include "core/offset/barrier/flip_free_line_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"
#include "core/shell/height_ceiling.h"
#include "core/shell/prism_split.h"

using namespace shellmaps;
using barrier_detail::BarrierProblem;
using barrier_detail::CeilingConstraint;
using barrier_detail::Density;
using barrier_detail::kInf;
using barrier_detail::LineSearchStep;

namespace {

constexpr double kH = 0.1;

// The icosphere offset along its vertex normals by kH: a valid one-layer shell.
struct SphereShell {
  TriMesh mesh = make_icosphere(2);
  Shell shell;
  SphereShell() {
    const int n = mesh.num_vertices();
    shell.base_vertices = n;
    shell.base_faces = mesh.num_faces();
    shell.layers = 1;
    shell.X.resize(2 * n, 3);
    shell.X.topRows(n) = mesh.V;
    shell.X.bottomRows(n) = mesh.V + kH * mesh.V.rowwise().normalized();  // unit sphere: the normal is V
    shell.T = split_prisms(mesh.F, n, 1, &shell.prism_id, &shell.layer);
  }
};

double min_signed_volume(const Shell& s, const MatrixX3d& X) {
  double m = std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < s.T.rows(); ++t) {
    Eigen::Matrix3d M;
    for (int j = 0; j < 3; ++j) M.col(j) = (X.row(s.T(t, j + 1)) - X.row(s.T(t, 0))).transpose();
    m = std::min(m, M.determinant() / 6);
  }
  return m;
}

// The gradient of the problem at X over the unknowns, and the step -scale G over all points.
MatrixX3d descent(BarrierProblem& p, const MatrixX3d& X, int n, double scale, Eigen::MatrixXd& G) {
  p.gradient(X, G);
  MatrixX3d dX = MatrixX3d::Zero(X.rows(), 3);
  dX.bottomRows(n) = -scale * G;
  return dX;
}

}  // namespace

TEST(FlipFreeLineSearch, AcceptsAnArmijoStepUnderTheFlipFreeBound) {
  SphereShell s;
  const int n = s.mesh.num_vertices();
  ASSERT_GT(min_signed_volume(s.shell, s.shell.X), 0);
  BarrierProblem p(s.shell, Density{BarrierEnergy::SymmetricDirichlet, 0.02}, 1);
  ASSERT_TRUE(p.set_reference(s.mesh, face_normals(s.mesh), Eigen::VectorXd::Constant(n, 0.5 * kH)).ok());
  const MatrixX3d& X = s.shell.X;
  Eigen::MatrixXd G;
  MatrixX3d dX = descent(p, X, n, 1.0, G);
  dX *= 10 * kH / dX.rowwise().norm().maxCoeff();  // the full step moves a point by 10 h: it flips tets
  const double slope = (G.array() * dX.bottomRows(n).array()).sum();
  ASSERT_LT(slope, 0);
  ASSERT_LE(min_signed_volume(s.shell, X + dX), 0);
  const double E = p.energy(X);
  const Eigen::VectorXd infinite = Eigen::VectorXd::Constant(n, kInf);
  const CeilingConstraint none{s.mesh.V, infinite, false};
  const LineSearchStep st = barrier_detail::flip_free_line_search(p, X, E, dX, G, slope, none);
  EXPECT_EQ(st.bound, p.max_step(X, dX));
  EXPECT_LT(st.bound, 1);
  ASSERT_TRUE(std::isfinite(st.energy));
  EXPECT_LE(st.length, std::min(1.0, 0.9 * st.bound));
  EXPECT_GT(st.length, 0);
  EXPECT_LT((st.X - (X + st.length * dX)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(st.energy, p.energy(st.X));
  EXPECT_LE(st.energy, E + 1e-4 * st.length * slope);
  EXPECT_GT(min_signed_volume(s.shell, st.X), 0);
}

TEST(FlipFreeLineSearch, AnAscentDirectionFindsNoStep) {
  SphereShell s;
  const int n = s.mesh.num_vertices();
  BarrierProblem p(s.shell, Density{BarrierEnergy::SymmetricDirichlet, 0.02}, 1);
  ASSERT_TRUE(p.set_reference(s.mesh, face_normals(s.mesh), Eigen::VectorXd::Constant(n, 0.5 * kH)).ok());
  Eigen::MatrixXd G;
  const MatrixX3d dX = -descent(p, s.shell.X, n, 0.01, G);  // along +G
  const double slope = (G.array() * dX.bottomRows(n).array()).sum();
  ASSERT_GT(slope, 0);
  const Eigen::VectorXd infinite = Eigen::VectorXd::Constant(n, kInf);
  const CeilingConstraint none{s.mesh.V, infinite, false};
  const LineSearchStep st = barrier_detail::flip_free_line_search(p, s.shell.X, p.energy(s.shell.X), dX, G, slope, none);
  EXPECT_EQ(st.energy, kInf);
}

TEST(FlipFreeLineSearch, TrialPointsStayUnderTheHeightCeiling) {
  // Targets at 3 h pull the offset outward; with the ceiling at ratio 1 (radius h, where the
  // start already lies) the accepted point stays within h of the base, and passes the Armijo
  // test along the projected segment. Without the ceiling the same search goes beyond h.
  SphereShell s;
  const int n = s.mesh.num_vertices();
  BarrierProblem p(s.shell, Density{BarrierEnergy::SymmetricDirichlet, 0.02}, 1);
  ASSERT_TRUE(p.set_reference(s.mesh, face_normals(s.mesh), Eigen::VectorXd::Constant(n, 3 * kH)).ok());
  const MatrixX3d& X = s.shell.X;
  Eigen::MatrixXd G;
  MatrixX3d dX = descent(p, X, n, 1.0, G);
  dX *= kH / dX.rowwise().norm().maxCoeff();
  const double slope = (G.array() * dX.bottomRows(n).array()).sum();
  ASSERT_LT(slope, 0);
  const double E = p.energy(X);
  auto farthest = [&](const MatrixX3d& P) { return (P.bottomRows(n) - s.mesh.V).rowwise().norm().maxCoeff(); };

  const Eigen::VectorXd infinite = Eigen::VectorXd::Constant(n, kInf);
  const CeilingConstraint none{s.mesh.V, infinite, false};
  const LineSearchStep free = barrier_detail::flip_free_line_search(p, X, E, dX, G, slope, none);
  ASSERT_TRUE(std::isfinite(free.energy));
  EXPECT_GT(farthest(free.X), kH * (1 + 1e-6));

  const Eigen::VectorXd radii = ceiling_radii(Eigen::VectorXd::Constant(n, kH), 1, 1.0);
  const CeilingConstraint at_h{s.mesh.V, radii, true};
  const LineSearchStep capped = barrier_detail::flip_free_line_search(p, X, E, dX, G, slope, at_h);
  ASSERT_TRUE(std::isfinite(capped.energy));
  EXPECT_LE(farthest(capped.X), kH * (1 + 1e-12));
  const double predicted = (G.array() * (capped.X - X).bottomRows(n).array()).sum();
  EXPECT_LT(predicted, 0);
  EXPECT_LE(capped.energy, E + 1e-4 * predicted);
  EXPECT_GT(min_signed_volume(s.shell, capped.X), 0);
}
