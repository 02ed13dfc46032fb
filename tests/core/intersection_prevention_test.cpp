// Prevention of self-intersection (spec §5): valid shells stay at full height, a trench
// narrower than 2h ends valid with only the trench lowered, every method ends valid on
// the bumpy sphere and the concave blob, the Poisson re-solve (symbolic analysis reused)
// matches an independent solve, and a surface touching itself is reported, not looped on.
#include "core/generation/intersection_prevention.h"
#include "core/generation/shell_generation.h"

#include <cmath>

#include <Eigen/SparseCholesky>

#include <gtest/gtest.h>

#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"
#include "core/shell/tet_laplacian.h"

using namespace shellmaps;

namespace {

// A flat sheet z = 0 over x in [-W, W] (normal +z) with a straight trench of width `gap`
// and depth `depth` along y at x = 0: the trench walls' normals face each other, so a
// normal offset of height > gap / 2 makes them cross. Extruded along y in [0, 1].
TriMesh make_trench(double gap, double depth, double W = 1.0, int flat = 10, int wall = 8, int bottom = 2,
                    int along = 6) {
  std::vector<Eigen::Vector2d> profile;  // (x, z), left to right
  const double g = gap / 2;
  for (int i = 0; i < flat; ++i) profile.emplace_back(-W + (W - g) * i / flat, 0.0);
  for (int i = 0; i < wall; ++i) profile.emplace_back(-g, -depth * i / wall);
  for (int i = 0; i < bottom; ++i) profile.emplace_back(-g + gap * i / bottom, -depth);
  for (int i = 0; i < wall; ++i) profile.emplace_back(g, -depth + depth * i / wall);
  for (int i = 0; i <= flat; ++i) profile.emplace_back(g + (W - g) * i / flat, 0.0);
  const int m = static_cast<int>(profile.size());
  TriMesh mesh;
  mesh.V.resize(m * (along + 1), 3);
  for (int a = 0; a <= along; ++a)
    for (int j = 0; j < m; ++j) mesh.V.row(a * m + j) << profile[j].x(), double(a) / along, profile[j].y();
  mesh.F.resize(2 * (m - 1) * along, 3);
  int f = 0;
  for (int a = 0; a < along; ++a)
    for (int j = 0; j + 1 < m; ++j) {
      const int p = a * m + j, q = a * m + j + 1, r = (a + 1) * m + j + 1, s = (a + 1) * m + j;
      mesh.F.row(f++) << p, q, r;  // normal = tangent x e_y
      mesh.F.row(f++) << p, r, s;
    }
  return mesh;
}

ShellOptions opts(OffsetMethod m, double height, bool fraction) {
  ShellOptions o;
  o.method = m;
  o.height = height;
  o.height_is_fraction = fraction;
  return o;
}

}  // namespace

TEST(IntersectionPrevention, ValidShellStaysAtFullHeight) {
  const TriMesh m = make_icosphere(2);
  const PreventionResult p = generate_valid_shell(m, opts(OffsetMethod::Normal, 0.1, true));
  ASSERT_TRUE(p.result.status.ok()) << p.result.status.message;
  EXPECT_EQ(p.iterations, 1);
  EXPECT_TRUE(p.initial.valid());
  EXPECT_TRUE(p.final_check.valid());
  EXPECT_DOUBLE_EQ(p.achieved.min_fraction, 1.0);
  EXPECT_DOUBLE_EQ(p.achieved.full_height_face_share, 1.0);
  EXPECT_EQ(p.achieved.face.size(), m.num_faces());
}

TEST(IntersectionPrevention, NarrowTrenchIsLoweredOnlyWhereItMustBe) {
  const double gap = 0.1, h = 0.12;  // 2h > gap: the walls' normal offsets cross
  const TriMesh m = make_trench(gap, 0.5);
  const PreventionResult p = generate_valid_shell(m, opts(OffsetMethod::Normal, h, false));
  ASSERT_TRUE(p.result.status.ok()) << p.result.status.message;
  EXPECT_FALSE(p.initial.valid());  // the full-height offset does intersect
  EXPECT_TRUE(p.final_check.valid());
  EXPECT_TRUE(detect_shell_intersections(p.result.shell).valid());  // independent re-detection
  EXPECT_GT(p.iterations, 1);
  int trench_lowered = 0, trench_faces = 0, far_faces = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    double xmin = 1e9, zmin = 1e9;
    for (int c = 0; c < 3; ++c) {
      xmin = std::min(xmin, std::abs(m.V(m.F(f, c), 0)));
      zmin = std::min(zmin, m.V(m.F(f, c), 2));
    }
    if (xmin > gap / 2 + 3 * h) {
      ++far_faces;
      EXPECT_DOUBLE_EQ(p.achieved.face_fraction[f], 1.0) << "far face " << f;  // far away: full height
    }
    if (zmin < -0.2) {  // deep in the trench
      ++trench_faces;
      trench_lowered += p.achieved.face_fraction[f] < 1.0;
      // Opposite walls' offsets cannot both reach past the middle.
      EXPECT_LE(p.achieved.face[f], gap + 1e-12) << "trench face " << f;
    }
  }
  EXPECT_EQ(trench_lowered, trench_faces);
  EXPECT_GT(far_faces, m.num_faces() / 4);
  EXPECT_GE(p.achieved.full_height_face_share, double(far_faces) / m.num_faces());
  EXPECT_LT(p.achieved.min_fraction, 1.0);
  // The achieved heights are the ones the shell was built with.
  for (int i = 0; i < m.num_vertices(); ++i) EXPECT_NEAR(p.result.vertex_height[i], p.achieved.vertex[i], 1e-15);
}

TEST(IntersectionPrevention, SurfaceTouchingItselfIsReportedNotLoopedOn) {
  // Two flat sheets crossing each other (z = 0 and x = 0.5): the offset of either crosses
  // the other sheet's base at any height, so no height can make the shell valid.
  const TriMesh a = make_planar_patch(4, 4);
  TriMesh m;
  m.V.resize(2 * a.num_vertices(), 3);
  m.F.resize(2 * a.num_faces(), 3);
  m.V.topRows(a.num_vertices()) = a.V;
  for (int i = 0; i < a.num_vertices(); ++i)  // rotated into the plane x = 0.5, z in [-0.5, 0.5]
    m.V.row(a.num_vertices() + i) << 0.5, a.V(i, 1), a.V(i, 0) - 0.5;
  m.F.topRows(a.num_faces()) = a.F;
  m.F.bottomRows(a.num_faces()) = a.F.array() + a.num_vertices();
  ShellOptions o = opts(OffsetMethod::Normal, 0.05, false);
  o.prevention.max_iterations = 100;
  const PreventionResult p = generate_valid_shell(m, o);
  ASSERT_NE(p.stop_reason, "offset failed") << p.result.status.message;
  EXPECT_FALSE(p.initial.valid());
  EXPECT_GT(p.initial.offset_base_intersections(), 0);
  EXPECT_FALSE(p.result.status.ok());
  EXPECT_EQ(p.stop_reason, "cannot move");
  // Halving from 1 to 1/16, then quartering down to 1/65536, takes 11 solves.
  EXPECT_LE(p.iterations, 12);
  EXPECT_GE(p.result.status.vertex, 0);
}

TEST(IntersectionPrevention, FoldedFaceIsReportedByVertexBeforeAnySolve) {
  // A fan of six triangles around vertex 0 in the plane z = 0 whose ring vertex 1 was moved
  // across the line through vertices 0 and 2: face (0, 1, 2) now faces down, the others up.
  // At vertices 0, 1 and 2 no direction leaves all incident faces on one side, so some
  // corner tet is flat or inverted at every height: refused at once, naming the fold.
  TriMesh m;
  m.V.resize(7, 3);
  m.V.row(0) << 0, 0, 0;
  for (int k = 0; k < 6; ++k) m.V.row(1 + k) << std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0;
  m.V.row(1) << 0.5, 1.2, 0;
  m.F.resize(6, 3);
  for (int k = 0; k < 6; ++k) m.F.row(k) << 0, 1 + k, 1 + (k + 1) % 6;
  const MatrixX3d n = face_normals(m);
  ASSERT_LT(n(0, 2), 0);  // the fold is there
  for (int f = 1; f < 6; ++f) ASSERT_GT(n(f, 2), 0);
  // (The normal offset stops earlier: vertex 1's two faces cancel in its normal, an error of its own.)
  for (OffsetMethod method : {OffsetMethod::Poisson, OffsetMethod::PoissonLsq}) {
    const PreventionResult p = generate_valid_shell(m, opts(method, 0.05, false));
    EXPECT_EQ(p.result.status.code, StatusCode::InvalidMesh) << p.result.status.message;
    EXPECT_EQ(p.stop_reason, "no valid direction");
    EXPECT_EQ(p.iterations, 1);
    EXPECT_GE(p.result.status.vertex, 0);
    EXPECT_LE(p.result.status.vertex, 2);
    EXPECT_EQ(p.result.status.face, 0);  // the folded face is one of the two named
    EXPECT_NE(p.result.status.message.find("nearly opposite"), std::string::npos) << p.result.status.message;
    EXPECT_EQ(p.result.shell.num_tets(), 0);
  }
}

TEST(IntersectionPrevention, PoissonResolveWithoutHoldsIsThePoissonShellOfTheAchievedHeights) {
  // With no hold, the prevention loop's re-solves (a reused symbolic analysis) give the points
  // that generate_shell (one fresh factorization) gives for the achieved heights.
  const TriMesh m = make_implicit_blob(14);
  ShellOptions o = opts(OffsetMethod::Poisson, 0.15, true);
  o.prevention.hold = 0;
  const PreventionResult p = generate_valid_shell(m, o);
  ASSERT_TRUE(p.result.status.ok()) << p.result.status.message;
  ASSERT_TRUE(p.final_check.valid());
  ASSERT_LT(p.achieved.min_fraction, 1.0) << "pick a height at which the Poisson shell intersects";
  ShellOptions f = opts(OffsetMethod::Poisson, 0, false);
  f.vertex_height = p.achieved.vertex;
  const ShellResult fresh = generate_shell(m, f);
  ASSERT_TRUE(fresh.status.ok());
  const double scale = p.result.height;
  EXPECT_LT((fresh.shell.X - p.result.shell.X).cwiseAbs().maxCoeff(), 1e-9 * scale);
}

TEST(IntersectionPrevention, HeldPoissonResolveMatchesAnIndependentSolve) {
  // With the default hold, the final points minimize the Poisson energy of the achieved heights
  // plus hold L_ii |x_i - (v_i + phi_i (x_full_i - v_i))|^2 over the lowered vertices, x_full the
  // plain Poisson shell at full height: recomputed here with Eigen's LDLT (not CHOLMOD).
  const TriMesh m = make_implicit_blob(14);
  const ShellOptions o = opts(OffsetMethod::Poisson, 0.15, true);
  ASSERT_GT(o.prevention.hold, 0);
  const PreventionResult p = generate_valid_shell(m, o);
  ASSERT_TRUE(p.result.status.ok()) << p.result.status.message;
  ASSERT_TRUE(p.final_check.valid());
  ASSERT_LT(p.achieved.min_fraction, 1.0);
  ASSERT_EQ(p.redirected_vertices, 0);
  ASSERT_EQ(p.result.ceiling_clamped, 0);
  ShellOptions plain = o;
  plain.prevent_intersections = false;
  const ShellResult full = generate_shell(m, plain);
  ASSERT_TRUE(full.status.ok());
  const int n = m.num_vertices();
  const Eigen::VectorXd& phi = p.achieved.vertex_fraction;
  ShellSystem sys;
  ASSERT_TRUE(assemble_shell_laplacian(m, p.achieved.vertex, 1, ShellLaplacianPart::EnergyUnknowns, sys).ok());
  Eigen::SparseMatrix<double> A = Eigen::SparseMatrix<double>(sys.M.cast<double>()).selfadjointView<Eigen::Upper>();
  MatrixX3d b = sys.rhs;
  int held = 0;
  for (int i = 0; i < n; ++i) {
    if (!(phi[i] < 1)) continue;
    ++held;
    const double spring = o.prevention.hold * A.coeff(i, i);
    A.coeffRef(i, i) += spring;
    b.row(i) += spring * (m.V.row(i) + phi[i] * (full.shell.X.row(n + i) - m.V.row(i)));
  }
  ASSERT_GT(held, 0);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  const MatrixX3d X = ldlt.solve(b);
  const double scale = p.result.height;
  EXPECT_LT((X - p.result.shell.X.bottomRows(n)).cwiseAbs().maxCoeff(), 1e-8 * scale);
  // And it is not the unheld Poisson shell of those heights.
  ShellOptions f = opts(OffsetMethod::Poisson, 0, false);
  f.vertex_height = p.achieved.vertex;
  const ShellResult unheld = generate_shell(m, f);
  ASSERT_TRUE(unheld.status.ok());
  EXPECT_GT((unheld.shell.X - p.result.shell.X).cwiseAbs().maxCoeff(), 1e-4 * scale);
}

class EveryMethod : public ::testing::TestWithParam<OffsetMethod> {};

TEST_P(EveryMethod, BumpySphereAndBlobEndValid) {
  const OffsetMethod method = GetParam();
  struct Case {
    const char* name;
    TriMesh mesh;
    double height;
  };
  const Case cases[] = {{"bumpy sphere", make_bumpy_sphere(3, 0.4, 3.0), 0.15},
                        {"blob", make_implicit_blob(14), 0.15}};
  for (const Case& c : cases) {
    const PreventionResult p = generate_valid_shell(c.mesh, opts(method, c.height, true));
    if (p.result.status.code == StatusCode::Unsupported) GTEST_SKIP() << p.result.status.message;
    ASSERT_TRUE(p.result.status.ok()) << c.name << ": " << p.result.status.message;
    EXPECT_TRUE(p.final_check.valid()) << c.name;
    EXPECT_TRUE(detect_shell_intersections(p.result.shell).valid()) << c.name;
    if (!p.initial.valid()) {
      EXPECT_LT(p.achieved.min_fraction, 1.0) << c.name;
    }
    EXPECT_GT(p.achieved.full_height_face_share, 0.3) << c.name;
    EXPECT_GT(p.achieved.min_fraction, 0.0) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(IntersectionPrevention, EveryMethod,
                         ::testing::Values(OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Normal,
                                           OffsetMethod::DistanceGradient, OffsetMethod::Barrier),
                         [](const auto& info) {
                           std::string s = to_string(info.param);
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

TEST(IntersectionPrevention, NormalOffsetOfBumpySphereIntersectsAtThisHeight) {
  // Keeps the EveryMethod cases meaningful: the plain normal offset is invalid there.
  const ShellResult r = generate_shell(make_bumpy_sphere(3, 0.4, 3.0), opts(OffsetMethod::Normal, 0.15, true));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_FALSE(detect_shell_intersections(r.shell).valid());
}

TEST(IntersectionPrevention, GenerateShellOptionRunsPrevention) {
  const TriMesh m = make_trench(0.1, 0.5);
  ShellOptions o = opts(OffsetMethod::Normal, 0.12, false);
  const ShellResult plain = generate_shell(m, o);
  ASSERT_TRUE(plain.status.ok());
  EXPECT_FALSE(detect_shell_intersections(plain.shell).valid());
  EXPECT_EQ(plain.prevention_iterations, 0);
  o.prevent_intersections = true;
  const ShellResult r = generate_shell(m, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(detect_shell_intersections(r.shell).valid());
  EXPECT_GT(r.prevention_iterations, 1);
  EXPECT_LT(r.min_achieved_height_fraction, 1.0);
  ASSERT_EQ(r.achieved_vertex_height.size(), m.num_vertices());
  ASSERT_EQ(r.achieved_face_height.size(), m.num_faces());
  EXPECT_NEAR(r.achieved_vertex_height.maxCoeff(), 0.12, 1e-15);
  EXPECT_DOUBLE_EQ(r.height, 0.12);
}
