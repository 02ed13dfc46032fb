// The minimal-area rectangle (core/geometry/min_area_rectangle.h): the hull of a rotated
// rectangle with points inside is its four corners, counter-clockwise, and the angle found
// turns the rectangle back to axis-aligned (its box area is the rectangle's, up to rounding).
#include "core/geometry/min_area_rectangle.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace shellmaps;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The area of the axis-aligned box of the points turned by -a (an Eigen rotation here).
double box_area_at(const std::vector<Eigen::Vector2d>& pts, double a) {
  Eigen::Matrix2Xd P(2, static_cast<Eigen::Index>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) P.col(static_cast<Eigen::Index>(i)) = pts[i];
  const Eigen::Matrix2Xd Q = Eigen::Rotation2Dd(-a).toRotationMatrix() * P;
  return (Q.rowwise().maxCoeff() - Q.rowwise().minCoeff()).prod();
}

}  // namespace

TEST(MinAreaRectangle, RotatedRectangleIsTurnedBackAndItsHullIsItsCorners) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (double theta : {0.0, 0.3, 1.1, 2.0, -0.7}) {
    const double c = std::cos(theta), s = std::sin(theta), W = 3.0, H = 1.0;
    auto rot = [&](double x, double y) { return Eigen::Vector2d(c * x - s * y + 5, s * x + c * y - 2); };
    std::vector<Eigen::Vector2d> pts = {rot(0, 0), rot(W, 0), rot(W, H), rot(0, H)};
    for (int i = 0; i < 50; ++i) pts.push_back(rot(W * u(rng), H * u(rng)));
    const auto hull = convex_hull_2d(pts);
    ASSERT_EQ(hull.size(), 4u) << theta;
    double twice_area = 0;  // shoelace: positive when counter-clockwise
    for (size_t i = 0; i < hull.size(); ++i) {
      const auto& a = hull[i];
      const auto& b = hull[(i + 1) % hull.size()];
      twice_area += a[0] * b[1] - a[1] * b[0];
    }
    EXPECT_NEAR(twice_area / 2, W * H, 1e-12);
    const double a = min_area_rectangle_angle(pts);
    EXPECT_NEAR(box_area_at(pts, a), W * H, 1e-12) << theta;
    // The angle is theta up to quarter turns.
    const double r = std::remainder(a - theta, kPi / 2);
    EXPECT_NEAR(r, 0.0, 1e-12) << theta << " " << a;
  }
}

TEST(MinAreaRectangle, FewPointsAndACollinearSet) {
  EXPECT_TRUE(convex_hull_2d({}).empty());
  EXPECT_EQ(min_area_rectangle_angle({}), 0.0);
  EXPECT_EQ(min_area_rectangle_angle({Eigen::Vector2d(1, 1)}), 0.0);
  // Collinear points along 45 degrees: the hull keeps the two ends, the angle is their direction.
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i < 5; ++i) line.emplace_back(i, i);
  EXPECT_EQ(convex_hull_2d(line).size(), 2u);
  EXPECT_NEAR(std::remainder(min_area_rectangle_angle(line) - kPi / 4, kPi / 2), 0.0, 1e-12);
}
