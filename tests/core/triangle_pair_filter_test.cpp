// The floating-point reject in front of the exact tests: where orient3d_filtered answers, it
// is the exact sign, and triangles_certainly_apart is never true for a pair the exact test
// finds intersecting, on near-degenerate input (lattice points: exact coplanarity and contact,
// shared ids; tiny offsets far from the origin); and it settles the plainly separate pairs.
#include "core/geometry/triangle_pair_filter.h"

#include <random>

#include <gtest/gtest.h>

#include "core/geometry/exact_predicates.h"
#include "core/geometry/orient3d_filter.h"

using namespace shellmaps;
using V3 = Eigen::Vector3d;
using Tri = std::array<V3, 3>;

TEST(Orient3dFilter, AnswersOnlyWithTheExactSign) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> lattice(-3, 3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int answered = 0, zero_exact = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    V3 p[4];
    const double shift = trial % 2 ? 1e6 : 0.0;  // far from the origin: cancellation
    for (auto& q : p)
      for (int d = 0; d < 3; ++d) q[d] = shift + lattice(rng) + (trial % 3 == 0 ? 1e-12 * u(rng) : 0.0);
    const int exact = orient3d(p[0], p[1], p[2], p[3]);
    const int f = orient3d_filtered(p[0].data(), p[1].data(), p[2].data(), p[3].data());
    if (f != 0) {
      ++answered;
      ASSERT_EQ(f, exact) << "trial " << trial;
    }
    zero_exact += exact == 0;
  }
  EXPECT_GT(zero_exact, 500);   // the input does hold exactly coplanar points
  EXPECT_GT(answered, 10000);   // and the filter settles most of it
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0, 0, 1}, e[3] = {0, 0, -1};
  EXPECT_EQ(orient3d_filtered(a, b, c, d), 1);
  EXPECT_EQ(orient3d_filtered(a, b, c, e), -1);
  const double tx[3] = {1e-130, 0, 0}, ty[3] = {0, 1e-130, 0}, tz[3] = {0, 0, 1e-130}, nan[3] = {std::nan(""), 0, 0};
  EXPECT_EQ(orient3d_filtered(a, tx, ty, tz), 0);  // underflow range: no answer
  EXPECT_EQ(orient3d_filtered(a, nan, c, d), 0);
}

TEST(TrianglePairFilter, NeverRejectsAnIntersectingPair) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> lattice(0, 4), share(0, 3), corner(0, 2);
  int intersecting = 0, settled = 0, apart = 0;
  for (int trial = 0; trial < 30000; ++trial) {
    Tri a, b;
    std::array<int, 3> ia{0, 1, 2}, ib{3, 4, 5};
    for (auto* t : {&a, &b})
      for (auto& q : *t)
        for (int d = 0; d < 3; ++d) q[d] = lattice(rng) * (d == 2 && trial % 4 == 0 ? 0.0 : 1.0);  // some flat
    // Share 0..2 ids (and their points) between the triangles, at random corners.
    const int shared = std::min(share(rng), 2);
    for (int s = 0; s < shared; ++s) {
      const int ca = (corner(rng) + s) % 3, cb = s == 0 ? corner(rng) : (ib[0] == ia[0] ? 1 : 2);
      b[cb] = a[ca];
      ib[cb] = ia[ca];
    }
    const bool exact = triangles_intersect_improperly(a, ia, b, ib);
    const bool reject = triangles_certainly_apart(a, ia, b, ib);
    ASSERT_FALSE(exact && reject) << "trial " << trial;
    intersecting += exact;
    apart += !exact;
    settled += reject;
  }
  EXPECT_GT(intersecting, 3000);
  EXPECT_GT(settled, apart / 4);  // not an empty filter
}

TEST(TrianglePairFilter, SettlesPlainlySeparateTriangles) {
  const Tri a{V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0)}, b{V3(0, 0, 1), V3(1, 0, 1), V3(0, 1, 1.5)};
  EXPECT_TRUE(triangles_certainly_apart(a, {0, 1, 2}, b, {3, 4, 5}));
  // Sharing vertex 0, b folded up: its far edge is above a's plane, a's far edge off b's plane.
  const Tri c{V3(0, 0, 0), V3(1, 0, 1), V3(0, 1, 1)};
  EXPECT_TRUE(triangles_certainly_apart(a, {0, 1, 2}, c, {0, 7, 8}));
  // Sharing an edge, not coplanar; then coplanar (no answer: the exact test decides).
  const Tri e{V3(0, 0, 0), V3(1, 0, 0), V3(0.5, -1, 0.5)}, f{V3(0, 0, 0), V3(1, 0, 0), V3(0.5, -1, 0)};
  EXPECT_TRUE(triangles_certainly_apart(a, {0, 1, 2}, e, {0, 1, 9}));
  EXPECT_FALSE(triangles_certainly_apart(a, {0, 1, 2}, f, {0, 1, 9}));
  EXPECT_FALSE(triangles_certainly_apart(a, {0, 1, 2}, a, {0, 1, 2}));  // the same face
}
