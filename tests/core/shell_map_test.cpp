// Tests of core/mapping/shell_map.h (spec §8): texture -> shell -> texture returns the points, on a
// planar patch the map is a closed-form similarity (identity for unit UVs), points of the
// texture tets of a shell by any method map inside the shell, outside points are reported.
#include "core/mapping/shell_map.h"

#include <gtest/gtest.h>

#include <random>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"

namespace shellmaps {
namespace {

Shell make_shell(const TriMesh& mesh, OffsetMethod method, TextureSpaceKind texture, int layers = 1) {
  ShellOptions o;
  o.method = method;
  o.height = 0.1;
  o.layers = layers;
  o.texture = texture;
  const ShellResult r = generate_shell(mesh, o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

// `per_tet` random points strictly inside every texture tet (all coordinates >= 0.01), and
// the tets they were drawn from.
MatrixX3d points_in_texture_tets(const Shell& s, int per_tet, unsigned seed, std::vector<int>* from = nullptr) {
  std::mt19937 rng(seed);
  std::gamma_distribution<double> g(1.0, 1.0);  // normalized exponentials: uniform on the simplex
  MatrixX3d P(static_cast<Eigen::Index>(s.num_tets()) * per_tet, 3);
  Eigen::Index row = 0;
  for (int t = 0; t < s.num_tets(); ++t)
    for (int i = 0; i < per_tet; ++i) {
      double l[4], sum = 0;
      for (double& x : l) sum += (x = g(rng));
      Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
      for (int j = 0; j < 4; ++j) p += (0.01 + 0.96 * l[j] / sum) * s.texture_corners.block<1, 3>(t, 3 * j);
      P.row(row++) = p;
      if (from) from->push_back(t);
    }
  return P;
}

void expect_round_trip(const Shell& s, const char* what) {
  ShellMap map;
  ASSERT_TRUE(map.build(s).ok()) << what;
  const MatrixX3d P = points_in_texture_tets(s, 3, 11);
  const MappedPoints f = map.to_shell(P);
  ASSERT_TRUE(f.status.ok()) << what;
  EXPECT_EQ(f.outside, 0) << what;
  const MappedPoints b = map.to_texture(f.points);
  ASSERT_TRUE(b.status.ok()) << what;
  EXPECT_EQ(b.outside, 0) << what;
  double worst = 0;
  for (int i = 0; i < P.rows(); ++i) worst = std::max(worst, (b.points.row(i) - P.row(i)).norm());
  EXPECT_LT(worst, 1e-9) << what;
}

TEST(ShellMap, RoundTripReturnsThePoints) {
  expect_round_trip(make_shell(make_planar_patch(6, 5), OffsetMethod::Poisson, TextureSpaceKind::UV), "plane, uv");
  expect_round_trip(make_shell(make_planar_patch(6, 5), OffsetMethod::Normal, TextureSpaceKind::UV, 3),
                    "plane, uv, 3 layers");
  expect_round_trip(make_shell(make_icosphere(2), OffsetMethod::Poisson, TextureSpaceKind::Intrinsic),
                    "icosphere, intrinsic");
  expect_round_trip(make_shell(make_torus(1.0, 0.4, 24, 12), OffsetMethod::Normal, TextureSpaceKind::Intrinsic),
                    "torus, intrinsic");
}

TEST(ShellMap, PlanarPatchMapIsTheClosedFormSimilarity) {
  // Normal offset of a plane: shell vertex (l, i) = v_i + (l/k) h e_z exactly. Patch over
  // [0, s]^2 with UVs (x/s, y/s): sigma = 1/s, H = h/s, so f(u, v, w) = s (u, v, w).
  for (double side : {1.0, 2.5}) {
    const Shell s = make_shell(make_planar_patch(4, 4, side, side), OffsetMethod::Normal, TextureSpaceKind::UV, 2);
    ShellMap map;
    ASSERT_TRUE(map.build(s).ok());
    const MatrixX3d P = points_in_texture_tets(s, 2, 12);
    const MappedPoints f = map.to_shell(P);
    ASSERT_EQ(f.outside, 0);
    for (int i = 0; i < P.rows(); ++i) EXPECT_LT((f.points.row(i) - side * P.row(i)).norm(), 1e-12 * side);
    // And the inverse of random shell points is the division by s.
    const MatrixX3d Q = (side * P.array()).matrix();
    const MappedPoints b = map.to_texture(Q);
    ASSERT_EQ(b.outside, 0);
    EXPECT_LT((b.points - P).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ShellMap, PointsOfEveryMethodMapInsideTheShell) {
  const TriMesh mesh = make_icosphere(2);
  for (OffsetMethod m : {OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Normal,
                         OffsetMethod::DistanceGradient}) {
    const Shell s = make_shell(mesh, m, TextureSpaceKind::Intrinsic);
    ShellMap map;
    ASSERT_TRUE(map.build(s).ok()) << to_string(m);
    std::vector<int> from;
    const MatrixX3d P = points_in_texture_tets(s, 2, 13, &from);
    const MappedPoints f = map.to_shell(P);
    ASSERT_EQ(f.outside, 0) << to_string(m);
    // Inside the shell: the shell index finds a tet for every image.
    const PointLocations in = map.shell_index().locate(f.points);
    EXPECT_EQ(in.outside, 0) << to_string(m);
    // On a convex sphere the detached prisms do not overlap: each point maps through its own tet.
    int same = 0;
    for (int i = 0; i < P.rows(); ++i) same += f.tet[i] == from[i];
    EXPECT_EQ(same, P.rows()) << to_string(m);
  }
}

TEST(ShellMap, OutsidePointsAreReportedAndKept) {
  const Shell s = make_shell(make_planar_patch(4, 4), OffsetMethod::Normal, TextureSpaceKind::UV);
  ShellMap map;
  ASSERT_TRUE(map.build(s).ok());
  const double H = s.texture_corners.col(2).maxCoeff();
  MatrixX3d P(5, 3);
  P << 0.5, 0.5, 0.5 * H,  // inside
      0.5, 0.5, 1.5 * H,   // above the shell
      0.5, 0.5, -0.5 * H,  // below the base
      1.5, 0.5, 0.5 * H,   // beyond the UV domain
      -0.1, 0.2, 0.1 * H;
  const MappedPoints f = map.to_shell(P);
  EXPECT_EQ(f.outside, 4);
  EXPECT_GE(f.tet[0], 0);
  for (int i = 1; i < 5; ++i) {
    EXPECT_EQ(f.tet[i], -1);
    EXPECT_EQ(f.points.row(i), P.row(i));
  }
}

TEST(ShellMap, BadShellIsNamed) {
  Shell s = make_shell(make_planar_patch(2, 2), OffsetMethod::Normal, TextureSpaceKind::UV);
  Shell no_texture = s;
  no_texture.texture_corners.resize(0, 12);
  ShellMap map;
  EXPECT_FALSE(map.build(no_texture).ok());
  Shell bad_index = s;
  bad_index.T(3, 2) = 1000;
  const Status st = map.build(bad_index);
  EXPECT_EQ(st.face, 3);
  // A map built without its inverse refuses the inverse query.
  ASSERT_TRUE(map.build(s, true, false).ok());
  EXPECT_FALSE(map.to_texture(s.X).status.ok());
}

}  // namespace
}  // namespace shellmaps
