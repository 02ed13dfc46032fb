// triangulate_polygon: the triangles cover the polygon once (their areas sum to the
// shoelace area, each turns the polygon's way), convex polygons keep the fan, crossing
// polygons are refused.
#include "core/geometry/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using shellmaps::triangulate_polygon;

// Signed area in the xy plane of the triangles, and the smallest one.
struct Cover {
  double area = 0, smallest = 1e300;
};
Cover cover(const std::vector<double>& P, const std::vector<int>& ids, const std::vector<int>& corners) {
  Cover c;
  for (size_t k = 0; k < corners.size(); k += 3) {
    const double* a = &P[3 * ids[corners[k]]];
    const double* b = &P[3 * ids[corners[k + 1]]];
    const double* d = &P[3 * ids[corners[k + 2]]];
    const double s = 0.5 * ((b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]));
    c.area += s;
    c.smallest = std::min(c.smallest, s);
  }
  return c;
}

double shoelace(const std::vector<double>& P, const std::vector<int>& ids) {
  double s = 0;
  for (size_t i = 0; i < ids.size(); ++i) {
    const double* a = &P[3 * ids[i]];
    const double* b = &P[3 * ids[(i + 1) % ids.size()]];
    s += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * s;
}

TEST(polygon_triangulation, ConcaveQuadCoversItsAreaOnce) {
  // The quad: a fan from corner 0 overlaps itself (area 3 instead of 1).
  const std::vector<double> P = {0, 0, 0, 2, 0, 0, 0.5, 0.5, 0, 0, 2, 0};
  const std::vector<int> ids = {0, 1, 2, 3};
  std::vector<int> corners;
  ASSERT_TRUE(triangulate_polygon(P.data(), ids.data(), 4, corners).ok());
  ASSERT_EQ(corners.size(), 6u);
  const Cover c = cover(P, ids, corners);
  EXPECT_NEAR(c.area, shoelace(P, ids), 1e-14);
  EXPECT_NEAR(c.area, 1.0, 1e-14);
  EXPECT_GT(c.smallest, 0);
}

TEST(polygon_triangulation, ConvexPolygonsKeepTheFanFromCornerZero) {
  std::vector<double> P;
  std::vector<int> ids;
  for (int i = 0; i < 7; ++i) {
    P.insert(P.end(), {std::cos(2 * M_PI * i / 7), std::sin(2 * M_PI * i / 7), 0.3});
    ids.push_back(6 - i);  // clockwise in xy: the orientation is kept, so areas come out negative
  }
  std::vector<int> corners;
  ASSERT_TRUE(triangulate_polygon(P.data(), ids.data(), 7, corners).ok());
  const std::vector<int> fan = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6};
  EXPECT_EQ(corners, fan);
}

TEST(polygon_triangulation, RandomStarPolygonsInAnyPlaneAreCoveredOnce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.2, 1.0), angle(0, 2 * M_PI);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4 + trial % 12;
    std::vector<double> Q;  // xy polygon, star-shaped around the origin
    for (int i = 0; i < n; ++i) {
      const double r = radius(rng), t = 2 * M_PI * (i + 0.5 * radius(rng)) / n;
      Q.insert(Q.end(), {r * std::cos(t), r * std::sin(t), 0});
    }
    std::vector<int> ids(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) ids[static_cast<size_t>(i)] = i;
    // The same polygon rotated into a random plane: the triangulation may not change.
    const double a = angle(rng), b = angle(rng);
    std::vector<double> P(Q.size());
    for (int i = 0; i < n; ++i) {
      const double x = Q[3 * i], y = Q[3 * i + 1];
      const double x1 = std::cos(a) * x, z1 = std::sin(a) * x;
      P[3 * i] = x1;
      P[3 * i + 1] = std::cos(b) * y - std::sin(b) * z1;
      P[3 * i + 2] = std::sin(b) * y + std::cos(b) * z1;
    }
    std::vector<int> flat, tilted;
    ASSERT_TRUE(triangulate_polygon(Q.data(), ids.data(), n, flat).ok()) << trial;
    ASSERT_TRUE(triangulate_polygon(P.data(), ids.data(), n, tilted).ok()) << trial;
    ASSERT_EQ(flat.size(), 3u * static_cast<size_t>(n - 2));
    const Cover c = cover(Q, ids, flat);
    EXPECT_NEAR(c.area, shoelace(Q, ids), 1e-12) << trial;
    EXPECT_GE(c.smallest, 0) << trial;
    EXPECT_EQ(flat, tilted) << trial;
  }
}

TEST(polygon_triangulation, CrossingPolygonsAreRefused) {
  // A bow tie that is also non-convex, and a pentagram.
  const std::vector<double> bow = {0, 0, 0, 2, 2, 0, 2, 0, 0, 0, 2, 0, 1, 3, 0};
  const std::vector<int> ids5 = {0, 1, 2, 3, 4};
  std::vector<int> corners = {9};
  const auto st = triangulate_polygon(bow.data(), ids5.data(), 5, corners);
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message.find("crosses itself"), std::string::npos) << st.message;
  EXPECT_EQ(corners, std::vector<int>{9});
  std::vector<double> star;
  for (int i = 0; i < 5; ++i) star.insert(star.end(), {std::cos(4 * M_PI * i / 5), std::sin(4 * M_PI * i / 5), 0});
  EXPECT_FALSE(triangulate_polygon(star.data(), ids5.data(), 5, corners).ok());
}

}  // namespace
