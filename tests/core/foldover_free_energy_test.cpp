// Tests of core/texture/foldover_free_energy.h: the regularized determinant's closed-form
// identities (chi(d) chi(-d) = eps^2 / 4, chi(d) - chi(-d) = d, no cancellation far below 0), the
// gradient and Hessian against central differences of the value at positive and inverted
// Jacobians, and every rotation a critical point of value 2 as eps -> 0.
#include "core/texture/foldover_free_energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

namespace shellmaps {
namespace {

TEST(FoldoverFreeEnergy, RegularizedDeterminantIdentities) {
  for (double eps : {1e-6, 0.1, 1.0})
    for (double d : {-1e3, -2.0, -1e-3, 0.0, 1e-3, 0.5, 7.0}) {
      const double p = regularized_determinant(d, eps), q = regularized_determinant(-d, eps);
      EXPECT_GT(p, 0);
      EXPECT_NEAR(p * q, 0.25 * eps * eps, 1e-12 * eps * eps) << d << " " << eps;
      EXPECT_NEAR(p - q, d, 1e-12 * std::max(1.0, std::abs(d))) << d << " " << eps;
    }
  // Far below zero, eps^2 / (4 |d|) (the naive (d + sqrt(eps^2 + d^2)) / 2 gives 0).
  EXPECT_NEAR(regularized_determinant(-1e6, 1e-6) / (1e-12 / 4e6), 1.0, 1e-9);
}

TEST(FoldoverFreeEnergy, DerivativesMatchCentralDifferences) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  FoldoverFreeDensity density;
  int inverted = 0;
  for (int trial = 0; trial < 40; ++trial) {
    density.eps = trial % 2 == 0 ? 0.3 : 1e-2;
    Eigen::Matrix2d J;
    J << u(rng), u(rng), u(rng), u(rng);
    inverted += J.determinant() < 0 ? 1 : 0;
    Eigen::Vector4d g;
    Eigen::Matrix4d H;
    const double e = density.derivatives(J, g, H);
    EXPECT_DOUBLE_EQ(e, density.value(J));
    const double h = 1e-6;
    for (int i = 0; i < 4; ++i) {
      Eigen::Matrix2d Jp = J, Jm = J;
      Jp(i / 2, i % 2) += h;
      Jm(i / 2, i % 2) -= h;
      const double scale = std::max(1.0, g.cwiseAbs().maxCoeff());
      EXPECT_NEAR(g[i], (density.value(Jp) - density.value(Jm)) / (2 * h), 1e-5 * scale) << trial << " " << i;
      Eigen::Vector4d gp, gm;
      Eigen::Matrix4d unused;
      density.derivatives(Jp, gp, unused);
      density.derivatives(Jm, gm, unused);
      const Eigen::Vector4d column = (gp - gm) / (2 * h);
      const double hscale = std::max(1.0, H.cwiseAbs().maxCoeff());
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(H(k, i), column[k], 1e-5 * hscale) << trial << " " << i << " " << k;
    }
    EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, H.cwiseAbs().maxCoeff()));
  }
  EXPECT_GT(inverted, 5);  // inverted Jacobians were among those checked
}

TEST(FoldoverFreeEnergy, RotationsAreCriticalPointsAsEpsVanishes) {
  FoldoverFreeDensity density;
  density.eps = 1e-8;
  for (double angle : {0.0, 0.7, M_PI / 2, 2.5}) {
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
    Eigen::Vector4d g;
    Eigen::Matrix4d H;
    EXPECT_NEAR(density.derivatives(R, g, H), 2.0, 1e-12);
    EXPECT_LT(g.norm(), 1e-12) << angle;
    EXPECT_GT(density.value(1.1 * R), 2.0);  // a uniform stretch costs (its area term)
  }
}

}  // namespace
}  // namespace shellmaps
