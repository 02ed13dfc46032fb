// Tests of core/mesh/uv_overlaps.h: exact interior-overlap of UV triangles (touching is not an
// overlap, one shared interior point is), and the grid search against all pairs.
#include "core/mesh/uv_overlaps.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

using Tri = std::array<Eigen::Vector2d, 3>;

TEST(UVOverlaps, TouchingIsNotOverlapping) {
  const Tri a{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  const Tri shared_edge{Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1)};
  const Tri shared_vertex{Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0), Eigen::Vector2d(2, 1)};
  const Tri apart{Eigen::Vector2d(2, 2), Eigen::Vector2d(3, 2), Eigen::Vector2d(2, 3)};
  EXPECT_FALSE(uv_triangles_overlap(a, shared_edge));
  EXPECT_FALSE(uv_triangles_overlap(a, shared_vertex));
  EXPECT_FALSE(uv_triangles_overlap(a, apart));
  EXPECT_TRUE(uv_triangles_overlap(a, a));
  // Clockwise input is the same triangle.
  const Tri cw{a[0], a[2], a[1]};
  EXPECT_TRUE(uv_triangles_overlap(a, cw));
  // A triangle inside another, and one crossing it.
  const Tri inner{Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.2, 0.1), Eigen::Vector2d(0.1, 0.2)};
  const Tri crossing{Eigen::Vector2d(0.4, -1), Eigen::Vector2d(0.6, -1), Eigen::Vector2d(0.5, 2)};
  EXPECT_TRUE(uv_triangles_overlap(a, inner));
  EXPECT_TRUE(uv_triangles_overlap(inner, a));
  EXPECT_TRUE(uv_triangles_overlap(a, crossing));
  // Zero area: no interior.
  const Tri flat{Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.2, 0.2), Eigen::Vector2d(0.3, 0.3)};
  EXPECT_FALSE(uv_triangles_overlap(a, flat));
}

TEST(UVOverlaps, DecidedExactlyAtOneUlp) {
  // b's vertex sits on a's hypotenuse x + y = 1 (no overlap), then one ulp inside (overlap).
  const Tri a{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  const double x = 0.25, y = 0.75;  // exactly on the line
  const Tri on{Eigen::Vector2d(x, y), Eigen::Vector2d(2, 2), Eigen::Vector2d(1, 3)};
  EXPECT_FALSE(uv_triangles_overlap(a, on));
  const Tri in{Eigen::Vector2d(x, std::nextafter(y, 0.0)), Eigen::Vector2d(2, 2), Eigen::Vector2d(1, 3)};
  EXPECT_TRUE(uv_triangles_overlap(a, in));
}

TEST(UVOverlaps, PlanarPatchHasNoneAndAFoldIsFound) {
  TriMesh m = make_planar_patch(12, 9);
  UVOverlaps o = find_uv_overlaps(m);
  EXPECT_TRUE(o.pairs.empty());
  EXPECT_TRUE(o.degenerate.empty());
  // Move one interior vertex's corners (all faces around it) far across its neighbours.
  const int v = m.F(100, 0);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      if (m.F(f, c) == v) m.UV(f, 2 * c) += 0.3;
  o = find_uv_overlaps(m);
  EXPECT_FALSE(o.pairs.empty());
}

TEST(UVOverlaps, GridSearchFindsExactlyThePairsOfTheBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1), S(-0.05, 0.05);
  TriMesh m;
  const int F = 300;
  m.V = MatrixX3d::Zero(3, 3);
  m.F.resize(F, 3);
  m.UV.resize(F, 6);
  for (int f = 0; f < F; ++f) {
    m.F.row(f) << 0, 1, 2;
    const double cx = U(rng), cy = U(rng);
    for (int k = 0; k < 3; ++k) {
      m.UV(f, 2 * k) = cx + S(rng);
      m.UV(f, 2 * k + 1) = cy + S(rng);
    }
  }
  const UVOverlaps o = find_uv_overlaps(m, 1u << 20);
  std::set<std::array<int, 2>> grid(o.pairs.begin(), o.pairs.end()), brute;
  EXPECT_EQ(grid.size(), o.pairs.size()) << "a pair reported twice";
  for (int f = 0; f < F; ++f)
    for (int g = f + 1; g < F; ++g) {
      Tri a, b;
      for (int k = 0; k < 3; ++k) {
        a[k] = Eigen::Vector2d(m.UV(f, 2 * k), m.UV(f, 2 * k + 1));
        b[k] = Eigen::Vector2d(m.UV(g, 2 * k), m.UV(g, 2 * k + 1));
      }
      if (uv_triangles_overlap(a, b)) brute.insert({f, g});
    }
  EXPECT_GT(brute.size(), 0u);
  EXPECT_EQ(grid, brute);
}

}  // namespace
}  // namespace shellmaps
