// Tests of core/mapping/tile_fit.h: box sends the bounding box onto the unit box exactly (an affine map
// per axis, so ratios along each axis are kept), uniform scales by one factor and centres, a
// flat axis keeps an in-range value, none changes nothing, names round-trip.
#include "core/mapping/tile_fit.h"

#include <gtest/gtest.h>

#include <random>

namespace shellmaps {
namespace {

MatrixX3d random_tile(unsigned seed, const Eigen::RowVector3d& scale, const Eigen::RowVector3d& shift) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MatrixX3d V(50, 3);
  for (int i = 0; i < V.rows(); ++i)
    for (int k = 0; k < 3; ++k) V(i, k) = u(rng) * scale[k] + shift[k];
  return V;
}

TEST(TileFit, BoxSendsTheBoundingBoxOntoTheUnitBoxAffinelyPerAxis) {
  const MatrixX3d V = random_tile(1, {3.0, 0.2, 40.0}, {-7.0, 2.0, 100.0});
  const MatrixX3d W = fit_tile(V, TileFit::Box);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(W.col(k).minCoeff(), 0.0, 1e-12);
    EXPECT_NEAR(W.col(k).maxCoeff(), 1.0, 1e-12);
    const double lo = V.col(k).minCoeff(), ext = V.col(k).maxCoeff() - lo;
    for (int i = 0; i < V.rows(); ++i) EXPECT_NEAR(W(i, k), (V(i, k) - lo) / ext, 1e-12);
  }
  EXPECT_TRUE(in_unit_box(W));
  EXPECT_FALSE(in_unit_box(V));
}

TEST(TileFit, UniformKeepsProportionsAndCentres) {
  const MatrixX3d V = random_tile(2, {4.0, 1.0, 2.0}, {10.0, -3.0, 0.5});
  const MatrixX3d W = fit_tile(V, TileFit::Uniform);
  const Eigen::RowVector3d ev = V.colwise().maxCoeff() - V.colwise().minCoeff();
  const Eigen::RowVector3d ew = W.colwise().maxCoeff() - W.colwise().minCoeff();
  EXPECT_NEAR(ew.maxCoeff(), 1.0, 1e-12);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(ew[k] / ev[k], 1.0 / ev.maxCoeff(), 1e-12);  // one factor for every axis
    EXPECT_NEAR(0.5 * (W.col(k).minCoeff() + W.col(k).maxCoeff()), 0.5, 1e-12);
  }
  // Distances scale by that one factor.
  for (int i = 1; i < V.rows(); ++i)
    EXPECT_NEAR((W.row(i) - W.row(0)).norm(), (V.row(i) - V.row(0)).norm() / ev.maxCoeff(), 1e-12);
}

TEST(TileFit, FlatAxisKeepsAnInRangeHeightNoneChangesNothing) {
  MatrixX3d V = random_tile(3, {5.0, 5.0, 0.0}, {1.0, 1.0, 0.3});
  MatrixX3d W = fit_tile(V, TileFit::Box);
  for (int i = 0; i < V.rows(); ++i) EXPECT_EQ(W(i, 2), 0.3);
  V.col(2).setConstant(7.0);
  W = fit_tile(V, TileFit::Uniform);
  for (int i = 0; i < V.rows(); ++i) EXPECT_EQ(W(i, 2), 0.5);
  EXPECT_EQ(fit_tile(V, TileFit::None), V);
  for (TileFit f : {TileFit::None, TileFit::Box, TileFit::Uniform}) {
    TileFit back = TileFit::None;
    ASSERT_TRUE(parse_tile_fit(to_string(f), back));
    EXPECT_EQ(back, f);
  }
  TileFit x;
  EXPECT_FALSE(parse_tile_fit("stretch", x));
}

}  // namespace
}  // namespace shellmaps
