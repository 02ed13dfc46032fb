// Broad phase of the detection: overlapping_box_pairs against an independent sweep along x,
// on the grid's path (a mesh's faces) and on the sweep's path the grid declines (a few huge
// triangles among many small ones), for one set and two; sorted, each pair once.
#include "core/geometry/triangle_box_pairs.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "core/geometry/box_grid_pairs.h"
#include "core/mesh/procedural_meshes.h"

using namespace shellmaps;
using Pairs = std::vector<std::pair<int, int>>;

namespace {

struct Boxes {
  std::vector<std::array<double, 6>> b;
};

Boxes boxes_of(const MatrixX3d& X, const MatrixX3i& T, double grow) {
  Boxes out;
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    std::array<double, 6> x;
    for (int d = 0; d < 3; ++d) {
      x[d] = std::min({X(T(t, 0), d), X(T(t, 1), d), X(T(t, 2), d)}) - grow;
      x[3 + d] = std::max({X(T(t, 0), d), X(T(t, 1), d), X(T(t, 2), d)}) + grow;
    }
    out.b.push_back(x);
  }
  return out;
}

// Sort by lower x, then scan each box's successors while they start before it ends.
Pairs sweep(const Boxes& a, const Boxes* b) {
  struct E {
    std::array<double, 6> x;
    int id, set;
  };
  std::vector<E> e;
  for (size_t i = 0; i < a.b.size(); ++i) e.push_back({a.b[i], static_cast<int>(i), 0});
  if (b)
    for (size_t i = 0; i < b->b.size(); ++i) e.push_back({b->b[i], static_cast<int>(i), 1});
  std::sort(e.begin(), e.end(), [](const E& p, const E& q) { return p.x[0] < q.x[0]; });
  Pairs out;
  for (size_t i = 0; i < e.size(); ++i)
    for (size_t j = i + 1; j < e.size() && e[j].x[0] <= e[i].x[3]; ++j) {
      if (b && e[i].set == e[j].set) continue;
      bool hit = true;
      for (int d = 1; d < 3; ++d) hit = hit && e[i].x[d] <= e[j].x[3 + d] && e[j].x[d] <= e[i].x[3 + d];
      if (!hit) continue;
      if (!b)
        out.emplace_back(std::min(e[i].id, e[j].id), std::max(e[i].id, e[j].id));
      else if (e[i].set == 0)
        out.emplace_back(e[i].id, e[j].id);
      else
        out.emplace_back(e[j].id, e[i].id);
    }
  std::sort(out.begin(), out.end());
  return out;
}

// The faces of a bumpy sphere (20480 faces), and the same with `huge` triangles spanning it.
void mesh_with_huge(int huge, MatrixX3d& X, MatrixX3i& T) {
  static const TriMesh m = make_bumpy_sphere(5);
  X = m.V;
  T = m.F;
  // Huge: corners at the extremes of x, y and z (each box spans most of the sphere's box).
  Eigen::Index lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    X.col(d).minCoeff(&lo[d]);
    X.col(d).maxCoeff(&hi[d]);
  }
  T.conservativeResize(m.num_faces() + huge, 3);
  for (int h = 0; h < huge; ++h)
    T.row(m.num_faces() + h) << static_cast<int>(h % 2 ? lo[0] : hi[0]), static_cast<int>(h % 3 ? lo[1] : hi[1]),
        static_cast<int>(h % 5 ? hi[2] : lo[2]);
}

}  // namespace

TEST(TriangleBoxPairs, OneSetAgreesWithASweepOnBothPaths) {
  for (int huge : {0, 40}) {  // 0: the grid; 40 huge triangles: the grid declines, CGAL's sweep
    MatrixX3d X;
    MatrixX3i T;
    mesh_with_huge(huge, X, T);
    ASSERT_GT(T.rows(), 20000);
    {  // the path taken: the grid takes the mesh's faces and declines the huge triangles
      std::vector<double> flat;
      for (const auto& x : boxes_of(X, T, 0).b) flat.insert(flat.end(), x.begin(), x.end());
      Pairs unused;
      EXPECT_EQ(box_grid_pairs(flat, flat.size() / 6, 2, unused), huge == 0);
    }
    const double grow = 0.01;  // (the two-set test below grows nothing)
    const Pairs p = overlapping_box_pairs(X, T, grow);
    EXPECT_EQ(p, sweep(boxes_of(X, T, grow), nullptr)) << huge << " huge";
    EXPECT_TRUE(std::adjacent_find(p.begin(), p.end()) == p.end());
  }
}

TEST(TriangleBoxPairs, TwoSetsAgreeWithASweepOnBothPaths) {
  for (int huge : {0, 40}) {
    MatrixX3d X;
    MatrixX3i T;
    mesh_with_huge(huge, X, T);
    const MatrixX3d Y = X * 1.02;  // a second surface just outside: the offset against the base
    MatrixX3d XY(2 * X.rows(), 3);
    XY << X, Y;
    MatrixX3i TY = T.array() + static_cast<int>(X.rows());
    const Pairs p = overlapping_box_pairs(XY, TY, T);
    const Boxes a = boxes_of(XY, TY, 0), b = boxes_of(XY, T, 0);
    EXPECT_EQ(p, sweep(a, &b)) << huge << " huge";
    EXPECT_GT(p.size(), static_cast<size_t>(T.rows()));
  }
}
