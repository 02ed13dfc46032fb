// Wolfe's min-norm point: certified by its own KKT conditions (x a convex combination of the
// points, and no point beyond the plane through x normal to x), on random clouds, on nearly
// parallel unit normals (where it must beat the mean) and with the origin inside the hull.
#include "core/geometry/min_norm_point.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

using namespace shellmaps;

namespace {

void expect_certified(const std::vector<Eigen::Vector3d>& P, const MinNormPoint& r, double tol) {
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.weights.size(), static_cast<Eigen::Index>(r.support.size()));
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < r.support.size(); ++i) {
    EXPECT_GE(r.weights[i], 0.0);
    y += r.weights[i] * P[r.support[i]];
  }
  EXPECT_NEAR(r.weights.sum(), 1.0, 1e-12);
  if (r.x.norm() > 0) {
    EXPECT_LT((y - r.x).norm(), 1e-12);
  }
  for (const auto& p : P) EXPECT_GE(p.dot(r.x), r.x.squaredNorm() - tol);
}

}  // namespace

TEST(MinNormPoint, RandomCloudsMeetTheOptimalityConditions) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 1 + trial % 12;
    const Eigen::Vector3d c(g(rng) * 2, g(rng) * 2, g(rng) * 2);
    std::vector<Eigen::Vector3d> P(m);
    for (auto& p : P) p = c + Eigen::Vector3d(g(rng), g(rng), g(rng));
    const MinNormPoint r = min_norm_point(P);
    expect_certified(P, r, 1e-10);
    // No random convex combination is nearer the origin.
    std::uniform_real_distribution<double> u(0, 1);
    for (int s = 0; s < 50; ++s) {
      Eigen::Vector3d q = Eigen::Vector3d::Zero();
      double sum = 0;
      for (const auto& p : P) {
        const double w = -std::log(u(rng) + 1e-300);
        q += w * p;
        sum += w;
      }
      EXPECT_GE((q / sum).norm(), r.x.norm() - 1e-12);
    }
  }
}

TEST(MinNormPoint, NearlyParallelNormalsGiveABetterDirectionThanTheirMean) {
  // Unit normals within 1e-5 rad of +z (0.0006 degrees), unevenly spread.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector3d> P(9);
    for (auto& p : P) p = Eigen::Vector3d(1e-5 * u(rng) + 3e-6, 1e-5 * u(rng), 1).normalized();
    const MinNormPoint r = min_norm_point(P);
    expect_certified(P, r, 1e-15);
    const Eigen::Vector3d d = r.x.normalized();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : P) mean += p;
    mean.normalize();
    double md = 2, mm = 2;
    for (const auto& p : P) md = std::min(md, p.dot(d)), mm = std::min(mm, p.dot(mean));
    EXPECT_GT(md, 0);
    EXPECT_GE(md, mm - 1e-15);
    EXPECT_NEAR(md, r.x.norm(), 1e-15);  // the best min dot is |x|
  }
}

TEST(MinNormPoint, OriginInsideTheHullGivesZero) {
  const std::vector<Eigen::Vector3d> opposite{{0, 0, 1}, {0, 0, -1}};
  EXPECT_EQ(min_norm_point(opposite).x.norm(), 0.0);
  const std::vector<Eigen::Vector3d> around{{1, 0, -0.3}, {0, 1, 0.3}, {-1, 0, -0.3}, {0, -1, 0.3}, {0.2, 0.1, 1}};
  const MinNormPoint r = min_norm_point(around);
  EXPECT_EQ(r.x.norm(), 0.0);
  // Shifted off the origin the same cloud has a positive distance.
  std::vector<Eigen::Vector3d> shifted = around;
  for (auto& p : shifted) p += Eigen::Vector3d(0, 0, 2);
  const MinNormPoint s = min_norm_point(shifted);
  EXPECT_GT(s.x.norm(), 1.0);
  expect_certified(shifted, s, 1e-12);
}
