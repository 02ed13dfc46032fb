// Extrusion directions and the largest uniform valid thickness (issue 9): the QP optimum
// checked against a dense brute-force search over unit directions, closed forms on a cone
// vertex, infeasible vertices reported, cubic roots against direct evaluation, and the
// thickness certified by exact orient3d and tight (slightly thicker inverts a tet).
#include "core/offset/extrusion_directions.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"

using namespace shellmaps;

namespace {

// A fan of m triangles around apex 0 at height z over a unit circle (a cone vertex when z > 0).
TriMesh make_fan(int m, double z) {
  TriMesh mesh;
  mesh.V.resize(m + 1, 3);
  mesh.V.row(0) << 0, 0, z;
  for (int j = 0; j < m; ++j) mesh.V.row(j + 1) << std::cos(2 * M_PI * j / m), std::sin(2 * M_PI * j / m), 0;
  mesh.F.resize(m, 3);
  for (int j = 0; j < m; ++j) mesh.F.row(j) << 0, 1 + j, 1 + (j + 1) % m;
  return mesh;
}

std::vector<int> faces_of(const TriMesh& mesh, int v) {
  std::vector<int> f;
  for (int t = 0; t < mesh.num_faces(); ++t)
    if (mesh.F(t, 0) == v || mesh.F(t, 1) == v || mesh.F(t, 2) == v) f.push_back(t);
  return f;
}

}  // namespace

TEST(ExtrusionDirections, ConeApexIsTheAxisWithTheClosedFormDot) {
  const double z = 0.7;
  const TriMesh mesh = make_fan(7, z);
  const ExtrusionDirections ed = extrusion_directions(mesh);
  ASSERT_TRUE(ed.status.ok()) << ed.status.message;
  // By symmetry the best direction at the apex is +z; every face normal makes the same angle.
  EXPECT_NEAR(ed.d(0, 2), 1.0, 1e-9);
  const MatrixX3d fn = face_normals(mesh);
  EXPECT_NEAR(ed.min_dot[0], fn(0, 2), 1e-9);
}

TEST(ExtrusionDirections, MatchesBruteForceOverTheSphere) {
  // Random bumpy vertices: compare min_t d . n_t with the best of many random unit directions.
  const TriMesh mesh = make_bumpy_sphere(2, 0.5, 4.0);
  const ExtrusionDirections ed = extrusion_directions(mesh);
  ASSERT_TRUE(ed.status.ok()) << ed.status.message;
  const MatrixX3d fn = face_normals(mesh);
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> dirs(20000);
  for (auto& d : dirs) d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  for (int v = 0; v < mesh.num_vertices(); v += 7) {
    const std::vector<int> fs = faces_of(mesh, v);
    double brute = -2;
    for (const auto& d : dirs) {
      double m = 2;
      for (int f : fs) m = std::min(m, fn.row(f).dot(d));
      brute = std::max(brute, m);
    }
    double mine = 2;
    for (int f : fs) mine = std::min(mine, fn.row(f).dot(ed.d.row(v)));
    EXPECT_NEAR(mine, ed.min_dot[v], 1e-12);
    EXPECT_GE(mine, brute - 1e-12) << "vertex " << v;  // no sampled direction does better
    EXPECT_NEAR(ed.d.row(v).norm(), 1.0, 1e-12);
  }
}

TEST(ExtrusionDirections, ReportsAVertexWithoutDirection) {
  // A fan folded over itself: two opposite faces around vertex 0 with opposite normals.
  TriMesh mesh;
  mesh.V.resize(5, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0;
  mesh.F.resize(2, 3);
  mesh.F << 0, 1, 2, 0, 4, 1;  // normals +z and ... (0,4,1): (0,-1,0)x(1,0,0) = +z
  ExtrusionDirections ok = extrusion_directions(mesh);
  EXPECT_TRUE(ok.status.ok());
  mesh.F << 0, 1, 2, 0, 1, 4;  // normal of (0,1,4): (1,0,0)x(0,-1,0) = -z against +z
  ExtrusionDirections bad = extrusion_directions(mesh);
  EXPECT_FALSE(bad.status.ok());
  ASSERT_FALSE(bad.infeasible.empty());
  EXPECT_EQ(bad.infeasible.front(), 0);
  EXPECT_EQ(bad.status.vertex, 0);
}

TEST(ExtrusionDirections, CubicRootAgreesWithEvaluation) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int it = 0; it < 2000; ++it) {
    double c[4] = {std::abs(u(rng)) + 1e-3, u(rng), u(rng), u(rng)};
    if (it % 5 == 0) c[3] = 0;
    const double r = smallest_positive_cubic_root(c);
    auto p = [&](double a) { return c[0] + a * (c[1] + a * (c[2] + a * c[3])); };
    // p stays positive on a fine grid below the root, and changes sign just above it.
    const double top = std::isfinite(r) ? r : 50.0;
    for (int j = 0; j < 200; ++j) {
      EXPECT_GT(p(top * j / 200.0), 0) << it;
    }
    if (std::isfinite(r)) {
      EXPECT_LE(p(r * (1 + 1e-9) + 1e-12), 1e-9 * (std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]) + c[0]));
    }
  }
}

TEST(ExtrusionDirections, UniformThicknessIsCertifiedAndTight) {
  // The bumpy sphere's deep dents bound the uniform extrusion well below a large h.
  const TriMesh mesh = make_bumpy_sphere(2, 0.5, 4.0);
  const ExtrusionDirections ed = extrusion_directions(mesh);
  ASSERT_TRUE(ed.status.ok());
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 2.0);
  for (int k : {1, 2}) {
    const UniformThickness ut = max_uniform_thickness(mesh, ed.d, h, k);
    ASSERT_GT(ut.fraction, 0);
    ASSERT_LT(ut.root_bound, 1.0);  // the test is meant to bind
    EXPECT_TRUE(all_tets_positive(extruded_shell(mesh, ed.d, h, k, Eigen::VectorXd::Constant(mesh.num_vertices(), ut.fraction))));
    // Slightly beyond the cubic's first root some tet is inverted (exactly).
    EXPECT_FALSE(all_tets_positive(
        extruded_shell(mesh, ed.d, h, k, Eigen::VectorXd::Constant(mesh.num_vertices(), ut.root_bound * 1.001))));
    EXPECT_GE(ut.fraction, 0.99 * ut.root_bound);
  }
  // A convex mesh is never bounded: the full height is valid.
  const TriMesh sphere = make_icosphere(2);
  const ExtrusionDirections es = extrusion_directions(sphere);
  const UniformThickness us = max_uniform_thickness(sphere, es.d, Eigen::VectorXd::Constant(sphere.num_vertices(), 0.5), 1);
  EXPECT_EQ(us.fraction, 1.0);
}

TEST(ExtrusionDirections, NonpositiveTetsListsExactlyTheInvertedOnes) {
  const TriMesh mesh = make_icosphere(2);
  const int n = mesh.num_vertices();
  const ExtrusionDirections ed = extrusion_directions(mesh);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.2);
  Shell sh = extruded_shell(mesh, ed.d, h, 1, Eigen::VectorXd::Ones(n));
  EXPECT_TRUE(nonpositive_tets(sh).empty());
  // Push offset vertex 7 far below the base: some of its tets invert, no tet without it does.
  sh.X.row(n + 7) = mesh.V.row(7) - 0.5 * ed.d.row(7);
  const std::vector<int> bad = nonpositive_tets(sh);
  ASSERT_FALSE(bad.empty());
  EXPECT_FALSE(all_tets_positive(sh));
  for (size_t j = 1; j < bad.size(); ++j) EXPECT_LT(bad[j - 1], bad[j]);
  for (int t : bad) {
    bool has = false;
    for (int q = 0; q < 4; ++q) has = has || sh.T(t, q) == n + 7;
    EXPECT_TRUE(has) << "tet " << t;
  }
}

TEST(ExtrusionDirections, ThickestExtrusionIsPositiveAndThickerThanUniform) {
  // Deep dents bind the uniform thickness far below the full height; per vertex most of the
  // surface can go much thicker.
  const TriMesh mesh = make_bumpy_sphere(2, 0.5, 4.0);
  const int n = mesh.num_vertices();
  const ExtrusionDirections ed = extrusion_directions(mesh);
  ASSERT_TRUE(ed.status.ok());
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 2.0);
  for (int k : {1, 2}) {
    const UniformThickness ut = max_uniform_thickness(mesh, ed.d, h, k);
    ASSERT_LT(ut.fraction, 1.0);
    const double ratio = 1.5;
    const Eigen::VectorXd s = thickest_extrusion(mesh, ed.d, h, k, ut.vertex_root, ratio);
    ASSERT_EQ(s.size(), n);
    EXPECT_GT(s.minCoeff(), 0);
    EXPECT_LE(s.maxCoeff(), 1.0);
    for (int i = 0; i < n; ++i) EXPECT_LE(s[i], std::min(1.0, ut.vertex_root[i]));
    const Shell sh = extruded_shell(mesh, ed.d, h, k, s);
    EXPECT_TRUE(all_tets_positive(sh));
    EXPECT_TRUE(nonpositive_tets(sh).empty());
    EXPECT_GT(s.mean(), 1.1 * ut.fraction);
  }
  // A convex mesh keeps the full height everywhere.
  const TriMesh sphere = make_icosphere(2);
  const ExtrusionDirections es = extrusion_directions(sphere);
  const Eigen::VectorXd hs = Eigen::VectorXd::Constant(sphere.num_vertices(), 0.5);
  const UniformThickness us = max_uniform_thickness(sphere, es.d, hs, 1);
  EXPECT_EQ(thickest_extrusion(sphere, es.d, hs, 1, us.vertex_root).minCoeff(), 1.0);
}

TEST(ExtrusionDirections, NearlyFlatFansHaveADirection) {
  // Fans whose normals lie within ~0.002 degrees of each other (a vertex of a finely subdivided
  // smooth surface): a valid direction exists (the mean normal is one) and must be found, at
  // least as good as the mean normal. (Active sets of 1-3 faces alone miss about 1 in 20 of
  // these, 20 of these 400: the optimum's planes meet at a grazing angle.)
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 400; ++trial) {
    const int m = 5 + trial % 5;
    TriMesh mesh = make_fan(m, 0.0);
    for (int j = 1; j <= m; ++j) {
      mesh.V.row(j) *= 1 + 0.3 * u(rng);
      mesh.V(j, 2) = 1e-5 * u(rng) + 0.5e-5 * mesh.V(j, 0);
    }
    const ExtrusionDirections ed = extrusion_directions(mesh);
    ASSERT_TRUE(ed.status.ok()) << "trial " << trial << ": " << ed.status.message;
    const MatrixX3d fn = face_normals(mesh);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int t : faces_of(mesh, 0)) mean += fn.row(t).transpose();
    mean.normalize();
    double mm = 2, md = 2;
    for (int t : faces_of(mesh, 0)) {
      mm = std::min(mm, fn.row(t).dot(mean));
      md = std::min(md, fn.row(t).dot(ed.d.row(0)));
    }
    EXPECT_GT(ed.min_dot[0], 0);
    EXPECT_NEAR(ed.min_dot[0], md, 1e-15);
    // Within the enumeration's feasibility slack (constraints met to 1e-10) of the mean's.
    EXPECT_GE(md, mm - 1e-9) << "trial " << trial << ": 1 - md " << 1 - md << ", 1 - mm " << 1 - mm;
  }
}
