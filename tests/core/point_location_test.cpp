// Tests of core/geometry/point_location.h: barycentrics reproduce the point, the index finds the
// tet of a brute-force search, points outside are reported, shared faces resolve by the
// stated rule, mirrored tets work, results do not depend on threads, bad input is named.
#include "core/geometry/point_location.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"

namespace shellmaps {
namespace {

Shell sphere_shell(int subdivisions = 2) {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  const ShellResult r = generate_shell(make_icosphere(subdivisions), o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

MatrixX3d random_points(int n, const Eigen::RowVector3d& lo, const Eigen::RowVector3d& hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) P(i, k) = lo[k] + (hi[k] - lo[k]) * u(rng);
  return P;
}

// Independent recomputation: p in tet t by a 4x4 linear solve [c_j; 1] lambda = [p; 1].
Eigen::Vector4d solve_barycentric(const MatrixX12d& C, int t, const double* p) {
  Eigen::Matrix4d A;
  for (int j = 0; j < 4; ++j) {
    for (int k = 0; k < 3; ++k) A(k, j) = C(t, 3 * j + k);
    A(3, j) = 1.0;
  }
  return A.partialPivLu().solve(Eigen::Vector4d(p[0], p[1], p[2], 1.0));
}

TEST(PointLocation, BarycentricsSumToOneAndReproduceThePoint) {
  const Shell s = sphere_shell();
  const MatrixX12d C = tet_corners(s.X, s.T);
  TetLocator loc;
  ASSERT_TRUE(loc.build(s.X, s.T).ok());
  const MatrixX3d P = random_points(4000, s.X.colwise().minCoeff(), s.X.colwise().maxCoeff(), 1);
  const PointLocations r = loc.locate(P);
  int inside = 0;
  for (int i = 0; i < P.rows(); ++i) {
    if (r.tet[i] < 0) continue;
    ++inside;
    EXPECT_NEAR(r.lambda.row(i).sum(), 1.0, 1e-12);
    Eigen::RowVector3d q = Eigen::RowVector3d::Zero();
    for (int j = 0; j < 4; ++j) q += r.lambda(i, j) * C.block<1, 3>(r.tet[i], 3 * j);
    EXPECT_LT((q - P.row(i)).norm(), 1e-12);
    EXPECT_GE(r.lambda.row(i).minCoeff(), -loc.eps());
    const Eigen::Vector4d l = solve_barycentric(C, r.tet[i], &P(i, 0));
    EXPECT_LT((l.transpose() - r.lambda.row(i)).cwiseAbs().maxCoeff(), 1e-9);
  }
  // The shell occupies about (1.35^3 - 1) / 2.7^3 of its box; a fifth of the points is a safe floor.
  EXPECT_GT(inside, static_cast<int>(P.rows()) / 10);
  EXPECT_EQ(r.outside, P.rows() - inside);
}

TEST(PointLocation, IndexFindsTheTetOfABruteForceSearch) {
  const Shell s = sphere_shell();
  const MatrixX12d C = tet_corners(s.X, s.T);
  TetLocator loc;
  ASSERT_TRUE(loc.build(C).ok());
  EXPECT_EQ(loc.num_tets(), s.num_tets());
  const MatrixX3d P = random_points(1500, s.X.colwise().minCoeff(), s.X.colwise().maxCoeff(), 2);
  for (int i = 0; i < P.rows(); ++i) {
    double a[4], b[4];
    const int t = loc.locate(&P(i, 0), a);
    EXPECT_EQ(t, locate_brute_force(C, &P(i, 0), loc.eps(), b)) << "point " << i;
  }
}

TEST(PointLocation, PointsOutsideAreReportedNotGuessed) {
  const Shell s = sphere_shell();
  const MatrixX12d C = tet_corners(s.X, s.T);
  TetLocator loc;
  ASSERT_TRUE(loc.build(C).ok());
  // Radial points: the shell of the unit sphere (normal offset h) is between radii
  // cos(edge angle)-ish and 1 + h; far inside (r = 0.5) and far outside (r = 2) are outside.
  const MatrixX3d D = random_points(500, Eigen::RowVector3d(-1, -1, -1), Eigen::RowVector3d(1, 1, 1), 3);
  MatrixX3d P(2 * D.rows(), 3);
  for (int i = 0; i < D.rows(); ++i) {
    P.row(2 * i) = 0.5 * D.row(i).normalized();
    P.row(2 * i + 1) = 2.0 * D.row(i).normalized();
  }
  const PointLocations r = loc.locate(P);
  EXPECT_EQ(r.outside, P.rows());
  for (int i = 0; i < P.rows(); ++i) {
    EXPECT_EQ(r.tet[i], -1);
    EXPECT_EQ(r.lambda.row(i).cwiseAbs().sum(), 0.0);
  }
  // Random points reported outside: no tet contains them by an independent solve.
  const MatrixX3d Q = random_points(300, s.X.colwise().minCoeff(), s.X.colwise().maxCoeff(), 4);
  const PointLocations rq = loc.locate(Q);
  for (int i = 0; i < Q.rows(); ++i) {
    if (rq.tet[i] >= 0) continue;
    for (int t = 0; t < C.rows(); ++t) ASSERT_LT(solve_barycentric(C, t, &Q(i, 0)).minCoeff(), 1e-9);
  }
  // A non-finite query point is outside.
  const double nan_point[3] = {std::nan(""), 0.0, 0.0};
  double l[4];
  EXPECT_EQ(loc.locate(nan_point, l), -1);
}

// Two tets sharing the face (0,1,2): apexes above and below.
MatrixX12d two_tets(bool swap) {
  MatrixX12d C(2, 12);
  const double up[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1};
  const double down[12] = {0, 0, 0, 0, 1, 0, 1, 0, 0, 0.2, 0.2, -1};
  for (int k = 0; k < 12; ++k) {
    C(swap ? 1 : 0, k) = up[k];
    C(swap ? 0 : 1, k) = down[k];
  }
  return C;
}

TEST(PointLocation, SharedFacesResolveToTheLargestMinimumCoordinate) {
  for (bool swap : {false, true}) {
    TetLocator loc;
    ASSERT_TRUE(loc.build(two_tets(swap)).ok());
    const int up = swap ? 1 : 0, down = 1 - up;
    double l[4];
    // Just above the shared face: the upper tet, whatever the order of the tets.
    const double above[3] = {0.2, 0.3, 1e-12}, below[3] = {0.2, 0.3, -1e-12};
    EXPECT_EQ(loc.locate(above, l), up);
    EXPECT_EQ(loc.locate(below, l), down);
    // Exactly on the shared face: found (not outside), the lower id among equal candidates,
    // and the coordinates of the apex are zero.
    const double on[3] = {0.25, 0.25, 0.0};
    const int t = loc.locate(on, l);
    EXPECT_EQ(t, 0);
    EXPECT_NEAR(l[3], 0.0, 1e-15);
    // Outside the union by more than eps: outside.
    const double out[3] = {0.6, 0.6, 1e-6};
    EXPECT_EQ(loc.locate(out, l), -1);
  }
}

TEST(PointLocation, MirroredTetsGiveTheSameCoordinates) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixX12d C(50, 12), M(50, 12);
  for (int t = 0; t < 50; ++t) {
    for (int k = 0; k < 12; ++k) C(t, k) = u(rng) + 3.0 * (t % 7) * (k % 3 == 0);
    M.row(t) = C.row(t);
    for (int j = 0; j < 4; ++j) M(t, 3 * j) = -C(t, 3 * j);  // x -> -x flips every orientation
  }
  TetLocator a, b;
  ASSERT_TRUE(a.build(C).ok());
  ASSERT_TRUE(b.build(M).ok());
  for (int t = 0; t < 50; ++t) {
    // The centroid of tet t is inside it; in the mirror the mirrored centroid is inside the mirror.
    double p[3] = {0, 0, 0}, la[4], lb[4];
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) p[k] += 0.25 * C(t, 3 * j + k);
    const int ta = a.locate(p, la);
    p[0] = -p[0];
    const int tb = b.locate(p, lb);
    ASSERT_GE(ta, 0);
    EXPECT_EQ(ta, tb);
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(la[j], lb[j], 1e-12);
  }
}

TEST(PointLocation, ResultsDoNotDependOnTheThreadCount) {
  const Shell s = sphere_shell();
  TetLocator loc;
  ASSERT_TRUE(loc.build(s.X, s.T).ok());
  const MatrixX3d P = random_points(20000, s.X.colwise().minCoeff(), s.X.colwise().maxCoeff(), 6);
  const PointLocations one = loc.locate(P, {}, 1), two = loc.locate(P, {}, 2);
  EXPECT_EQ(one.tet, two.tet);
  EXPECT_EQ(one.lambda, two.lambda);
  EXPECT_EQ(one.outside, two.outside);
}

// Tets of a k^3 grid of unit cubes, each split into 6 tets around its diagonal (Kuhn): every
// interior face is shared, and grid-aligned query points fall exactly on faces and edges.
MatrixX12d kuhn_cubes(int k) {
  static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  MatrixX12d C(6 * k * k * k, 12);
  int t = 0;
  for (int x = 0; x < k; ++x)
    for (int y = 0; y < k; ++y)
      for (int z = 0; z < k; ++z)
        for (const auto& p : perm) {
          double c[3] = {static_cast<double>(x), static_cast<double>(y), static_cast<double>(z)};
          for (int j = 0; j < 4; ++j) {
            if (j > 0) c[p[j - 1]] += 1.0;
            for (int a = 0; a < 3; ++a) C(t, 3 * j + a) = 0.37 * c[a];
          }
          ++t;
        }
  return C;
}

// Random tets of random sizes and shapes (some long and thin) in a box: many overlap.
MatrixX12d random_tets(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MatrixX12d C(n, 12);
  for (int t = 0; t < n; ++t) {
    const double size = 0.02 + 0.3 * u(rng) * u(rng), stretch = u(rng) < 0.3 ? 8.0 : 1.0;
    for (int a = 0; a < 3; ++a) {
      const double centre = 2.0 * u(rng);
      for (int j = 0; j < 4; ++j) C(t, 3 * j + a) = centre + size * (u(rng) - 0.5) * (a == 0 ? stretch : 1.0);
    }
  }
  return C;
}

MatrixX12d mirrored(const MatrixX12d& C) {
  MatrixX12d M = C;
  for (Eigen::Index t = 0; t < C.rows(); ++t)
    for (int j = 0; j < 4; ++j) M(t, 3 * j) = -C(t, 3 * j);
  return M;
}

// Query points for tets C: inside random tets, on their faces (one coordinate 0), at their
// corners, just outside their faces, and uniform in the widened bounding box.
MatrixX3d probe_points(const MatrixX12d& C, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(C.rows()) - 1), corner(0, 3);
  Eigen::RowVector3d lo = C.leftCols<3>().colwise().minCoeff(), hi = C.leftCols<3>().colwise().maxCoeff();
  for (int j = 1; j < 4; ++j) {
    lo = lo.cwiseMin(C.middleCols<3>(3 * j).colwise().minCoeff());
    hi = hi.cwiseMax(C.middleCols<3>(3 * j).colwise().maxCoeff());
  }
  const Eigen::RowVector3d pad = 0.1 * (hi - lo);
  MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i) {
    const int t = pick(rng), kind = i % 5;
    double l[4], s = 0;
    for (double& x : l) s += (x = u(rng));
    for (double& x : l) x /= s;
    if (kind == 1) {  // on a face
      const int j = corner(rng);
      for (int q = 0; q < 4; ++q)
        if (q != j) l[q] /= 1.0 - l[j];
      l[j] = 0.0;
    } else if (kind == 2) {  // a corner
      const int j = corner(rng);
      for (int q = 0; q < 4; ++q) l[q] = q == j ? 1.0 : 0.0;
    } else if (kind == 3) {  // just outside a face, within and beyond eps
      const int j = corner(rng);
      const double d = u(rng) < 0.5 ? 1e-10 : 1e-7;
      const double moved = l[j] + d;
      l[j] = -d;
      for (int q = 0; q < 4; ++q)
        if (q != j) l[q] += moved / 3.0;
    }
    for (int a = 0; a < 3; ++a) {
      if (kind == 4) {
        P(i, a) = lo[a] - pad[a] + (hi[a] - lo[a] + 2 * pad[a]) * u(rng);
        continue;
      }
      double v = 0;
      for (int j = 0; j < 4; ++j) v += l[j] * C(t, 3 * j + a);
      P(i, a) = v;
    }
  }
  return P;
}

TEST(PointLocation, EveryQueryMatchesTheBruteForceOnSeveralTetSets) {
  const Shell s = sphere_shell(1);
  const MatrixX12d shell_tets = tet_corners(s.X, s.T);
  const std::vector<std::pair<const char*, MatrixX12d>> sets = {
      {"sphere shell", shell_tets},
      {"mirrored sphere shell", mirrored(shell_tets)},
      {"shell texture tets", s.texture_corners},
      {"Kuhn cubes", kuhn_cubes(4)},
      {"mirrored Kuhn cubes", mirrored(kuhn_cubes(4))},
      {"random overlapping tets", random_tets(300, 21)},
      {"one tet", random_tets(1, 22)}};
  for (const auto& set : sets) {
    const MatrixX12d& C = set.second;
    TetLocator loc;
    ASSERT_TRUE(loc.build(C).ok()) << set.first;
    MatrixX3d P = probe_points(C, 2500, 23);
    if (set.first == std::string("Kuhn cubes")) {  // grid-aligned points: on faces, edges, corners
      std::mt19937 rng(24);
      std::uniform_int_distribution<int> g(0, 8);
      for (int i = 0; i < 500; ++i)
        for (int a = 0; a < 3; ++a) P(i, a) = 0.37 * 0.5 * g(rng);
    }
    const PointLocations one = loc.locate(P, {}, 1), two = loc.locate(P, {}, 2);
    long long outside = 0;
    for (int i = 0; i < P.rows(); ++i) {
      double expected[4], single[4];
      const int t = locate_brute_force(C, &P(i, 0), loc.eps(), expected);
      outside += t < 0;
      ASSERT_EQ(one.tet[i], t) << set.first << ", point " << i;
      ASSERT_EQ(two.tet[i], t) << set.first << ", point " << i;
      ASSERT_EQ(loc.locate(&P(i, 0), single), t) << set.first << ", point " << i;
      for (int j = 0; j < 4; ++j) {
        ASSERT_EQ(one.lambda(i, j), expected[j]) << set.first << ", point " << i;
        ASSERT_EQ(two.lambda(i, j), expected[j]) << set.first << ", point " << i;
        ASSERT_EQ(single[j], expected[j]) << set.first << ", point " << i;
      }
    }
    EXPECT_EQ(one.outside, outside) << set.first;
    EXPECT_EQ(two.outside, outside) << set.first;
    // Handed to a sink instead of stored: every row once, with the same tet and coordinates.
    std::vector<int> seen(P.rows(), 0), sunk_tet(P.rows(), -2);
    MatrixX4d sunk(P.rows(), 4);
    const PointLocations via_sink = loc.locate(
        P,
        [&](int n, const long long* rows, const int* tets, const double (*lambdas)[4]) {
          for (int k = 0; k < n; ++k) {
            ++seen[rows[k]];
            sunk_tet[rows[k]] = tets[k];
            for (int j = 0; j < 4; ++j) sunk(rows[k], j) = lambdas[k][j];
          }
        },
        {}, 2);
    EXPECT_EQ(via_sink.tet, one.tet) << set.first;
    EXPECT_EQ(via_sink.outside, outside) << set.first;
    EXPECT_EQ(via_sink.lambda.rows(), 0) << set.first;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), P.rows()) << set.first;
    for (int i = 0; i < P.rows(); ++i) EXPECT_EQ(sunk_tet[i], one.tet[i]) << set.first << ", point " << i;
    EXPECT_EQ(sunk, one.lambda) << set.first;
    EXPECT_GT(outside, 0) << set.first;
    EXPECT_LT(outside, P.rows() / 2) << set.first;
  }
}

TEST(PointLocation, FlatTetsAreLeftOutAndCounted) {
  MatrixX12d C = two_tets(false);
  C.conservativeResize(3, 12);
  const double flat[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0.5, 0};  // all in z = 0
  for (int k = 0; k < 12; ++k) C(2, k) = flat[k];
  TetLocator loc;
  ASSERT_TRUE(loc.build(C).ok());
  EXPECT_EQ(loc.num_tets(), 3);
  EXPECT_EQ(loc.flat_tets(), 1);
  double l[4];
  const double p[3] = {0.2, 0.2, 0.0};
  EXPECT_NE(loc.locate(p, l), 2);
}

TEST(PointLocation, BadInputIsNamed) {
  MatrixX12d C = two_tets(false);
  C(1, 7) = std::nan("");
  TetLocator loc;
  Status st = loc.build(C);
  EXPECT_EQ(st.code, StatusCode::InvalidArgument);
  EXPECT_EQ(st.face, 1);
  EXPECT_NE(st.message.find("tet 1"), std::string::npos);
  MatrixX3d X = MatrixX3d::Zero(4, 3);
  MatrixX4i T(2, 4);
  T << 0, 1, 2, 3, 0, 1, 2, 4;
  st = loc.build(X, T);
  EXPECT_EQ(st.face, 1);
  EXPECT_NE(st.message.find("out of range"), std::string::npos);
  EXPECT_EQ(loc.num_cells(), 0);
}

}  // namespace
}  // namespace shellmaps
