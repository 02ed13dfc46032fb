// Tests of core/generation/shell_build.h: one offset and its shell, the core of generate_shell.
#include "core/generation/shell_build.h"

#include <gtest/gtest.h>

#include "core/generation/shell_generation.h"
#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

void expect_same_shell(const ShellResult& a, const ShellResult& b) {
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  EXPECT_EQ(a.shell.X, b.shell.X);  // bit for bit
  EXPECT_EQ(a.shell.T, b.shell.T);
  EXPECT_EQ(a.shell.prism_id, b.shell.prism_id);
  EXPECT_EQ(a.shell.texture_corners, b.shell.texture_corners);
  EXPECT_EQ(a.vertex_height, b.vertex_height);
  EXPECT_EQ(a.max_offset_over_h, b.max_offset_over_h);
}

TEST(ShellBuild, IsGenerateShellWithoutPreventionOrGuard) {
  const TriMesh mesh = make_icosphere(2);
  for (OffsetMethod method : {OffsetMethod::Normal, OffsetMethod::Poisson, OffsetMethod::PoissonLsq}) {
    ShellOptions o;
    o.method = method;
    o.height = 0.05;
    o.layers = 2;
    const ShellResult built = build_shell(mesh, o);
    expect_same_shell(built, generate_shell(mesh, o));
    // The prevention and guard switches are generate_shell's: build_shell does not read them.
    ShellOptions p = o;
    p.prevent_intersections = true;
    p.barrier_poisson_guard = !o.barrier_poisson_guard;
    expect_same_shell(build_shell(mesh, p), built);
    EXPECT_EQ(built.prevention_iterations, 0);
    EXPECT_EQ(built.shell.num_tets(), 3 * 2 * mesh.num_faces());
  }
}

TEST(ShellBuild, BadOptionsAreErrorsNotShells) {
  const TriMesh mesh = make_icosphere(1);
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.layers = 0;
  ShellResult r = build_shell(mesh, o);
  EXPECT_EQ(r.status.code, StatusCode::InvalidArgument);
  EXPECT_EQ(r.shell.num_tets(), 0);
  o.layers = 1;
  o.height = -1;
  r = build_shell(mesh, o);
  EXPECT_EQ(r.status.code, StatusCode::InvalidArgument);
  EXPECT_EQ(r.shell.num_tets(), 0);
}

TEST(ShellBuild, AtGivenPointsKeepsThemBitForBit) {
  // build_shell_at takes the layer points as they are (no clamp, no pin): the prevention loop's
  // final shell is its validated points. Here points beyond the ceiling, which build_shell would clamp.
  const TriMesh mesh = make_bumpy_sphere(1, 0.4, 3.0);
  ShellOptions o;
  o.method = OffsetMethod::Poisson;
  o.height = 0.05;
  o.layers = 2;
  const ShellResult built = build_shell(mesh, o);
  ASSERT_TRUE(built.status.ok()) << built.status.message;
  const Eigen::Index n = mesh.num_vertices();
  MatrixX3d points = built.shell.X.bottomRows(2 * n);
  for (Eigen::Index u = 0; u < points.rows(); ++u)
    points.row(u) = mesh.V.row(u % n) + 1.7 * (points.row(u) - mesh.V.row(u % n));
  const ShellResult at = build_shell_at(mesh, o, points);
  ASSERT_TRUE(at.status.ok()) << at.status.message;
  EXPECT_EQ(MatrixX3d(at.shell.X.bottomRows(2 * n)), points);
  EXPECT_EQ(MatrixX3d(at.shell.X.topRows(n)), mesh.V);
  EXPECT_EQ(at.ceiling_clamped, 0);
  EXPECT_EQ(build_shell_at(mesh, o, points.topRows(n)).status.code, StatusCode::InvalidArgument);
}

}  // namespace
}  // namespace shellmaps
