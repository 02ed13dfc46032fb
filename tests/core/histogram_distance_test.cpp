// Tests for analysis/histogram_distance.h: closed forms of the 1-D earth mover's distance.
#include "analysis/histogram_distance.h"

#include <gtest/gtest.h>

#include <random>

namespace shellmaps {
namespace {

std::vector<double> delta(size_t n, size_t at, double mass = 1.0) {
  std::vector<double> v(n, 0.0);
  v[at] = mass;
  return v;
}

TEST(HistogramDistance, ShiftedDeltaIsShiftTimesWidth) {
  for (size_t k = 0; k < 10; ++k) {
    const HistogramDistance d = earth_movers_distance(delta(12, 1), delta(12, 1 + k, 7.0), 0.05);
    ASSERT_TRUE(d.status.ok());
    EXPECT_NEAR(d.emd, 0.05 * k, 1e-15);
  }
}

TEST(HistogramDistance, SymmetricAndZeroOnItselfAndScaleFree) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> a(20), b(20);
  for (int i = 0; i < 20; ++i) a[i] = u(rng), b[i] = u(rng);
  std::vector<double> a3 = a;
  for (double& x : a3) x *= 3.0;
  EXPECT_NEAR(earth_movers_distance(a, b, 1.0).emd, earth_movers_distance(b, a, 1.0).emd, 1e-14);
  EXPECT_EQ(earth_movers_distance(a, a3, 1.0).emd < 1e-14, true);
  EXPECT_NEAR(earth_movers_distance(a3, b, 1.0).emd, earth_movers_distance(a, b, 1.0).emd, 1e-14);
}

TEST(HistogramDistance, SplitMassClosedForm) {
  // Half the mass moves 4 bins, half stays: EMD = 0.5 * 4 w.
  std::vector<double> a = delta(10, 2), b(10, 0.0);
  b[2] = 0.5;
  b[6] = 0.5;
  EXPECT_NEAR(earth_movers_distance(a, b, 0.1).emd, 0.2, 1e-15);
}

TEST(HistogramDistance, MismatchedInputsFail) {
  EXPECT_FALSE(earth_movers_distance(delta(3, 0), delta(4, 0), 1.0).status.ok());
  EXPECT_FALSE(earth_movers_distance(delta(3, 0), std::vector<double>(3, 0.0), 1.0).status.ok());
  EXPECT_TRUE(earth_movers_distance(std::vector<double>(3, 0.0), std::vector<double>(3, 0.0), 1.0).status.ok());
  StretchHistogram h1, h2;
  h1.volume = delta(42, 3);
  h2.volume = delta(42, 3);
  h2.binning.width = 0.1;
  EXPECT_FALSE(histogram_distance(h1, h2).status.ok());
  h2.binning.width = h1.binning.width;
  EXPECT_EQ(histogram_distance(h1, h2).emd, 0.0);
}

}  // namespace
}  // namespace shellmaps
