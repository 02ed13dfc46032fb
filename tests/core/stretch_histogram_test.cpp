// Tests for analysis/stretch_histogram.h: volume conservation, bin placement, CSV round trip.
#include "analysis/stretch_histogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace shellmaps {
namespace {

TetStretch synthetic(const std::vector<double>& l2, const std::vector<double>& v) {
  TetStretch s;
  const Eigen::Index n = static_cast<Eigen::Index>(l2.size());
  s.l2 = Eigen::Map<const Eigen::VectorXd>(l2.data(), n);
  s.linf = s.l2;
  s.min_singular = s.l2;
  s.det_j = Eigen::VectorXd::Ones(n);
  s.shell_volume = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  s.texture_volume = s.shell_volume;  // normalization factor 1
  return s;
}

TEST(StretchHistogram, SumsToTotalVolume) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.5, 4.0), w(0.0, 2.0);
  std::vector<double> l2, v;
  double total = 0;
  for (int i = 0; i < 1000; ++i) {
    l2.push_back(u(rng));
    v.push_back(w(rng));
    total += v.back();
  }
  const StretchHistogram h = stretch_histogram(synthetic(l2, v));
  ASSERT_EQ(h.volume.size(), 42u);
  double sum = 0;
  for (double x : h.volume) sum += x;
  EXPECT_NEAR(sum, total, 1e-9 * total);
  EXPECT_NEAR(h.total_volume, total, 1e-9 * total);
  // Brute force: each slot holds the volume of the values between its edges.
  for (size_t k = 0; k < h.volume.size(); ++k) {
    double expect = 0;
    for (size_t i = 0; i < l2.size(); ++i)
      if (l2[i] >= h.lower_edge(static_cast<int>(k)) && l2[i] < h.upper_edge(static_cast<int>(k))) expect += v[i];
    EXPECT_NEAR(h.volume[k], expect, 1e-9) << k;
  }
}

TEST(StretchHistogram, EdgesUnderflowOverflow) {
  const StretchHistogram h =
      stretch_histogram(synthetic({0.9, 1.0, 1.049, 1.05, 2.99, 3.0, INFINITY}, {1, 2, 4, 8, 16, 32, 64}));
  EXPECT_EQ(h.volume[0], 1.0);    // underflow
  EXPECT_EQ(h.volume[1], 6.0);    // [1.0, 1.05)
  EXPECT_EQ(h.volume[2], 8.0);    // [1.05, 1.10)
  EXPECT_EQ(h.volume[40], 16.0);  // [2.95, 3.0)
  EXPECT_EQ(h.volume[41], 96.0);  // overflow, with +inf
}

TEST(StretchHistogram, NormalizedBinsTheScaledValue) {
  // Shell volume 8x the texture volume: factor (1/8)^(1/3) = 1/2, so L2 = 2.24 lands at 1.12.
  TetStretch s = synthetic({2.24}, {8.0});
  s.texture_volume[0] = 1.0;
  const StretchHistogram h = stretch_histogram(s);
  EXPECT_EQ(h.volume[3], 8.0);  // [1.10, 1.15)
  const StretchHistogram raw = stretch_histogram(s, {}, false);
  EXPECT_EQ(raw.volume[25], 8.0);  // [2.20, 2.25)
}

TEST(StretchHistogram, CsvRoundTrip) {
  const StretchHistogram h = stretch_histogram(synthetic({0.5, 1.3, 1.7, 5.0}, {0.25, 1.5, 2.0, 0.125}));
  StretchHistogram back;
  ASSERT_TRUE(histogram_from_csv(histogram_to_csv(h), back).ok());
  EXPECT_EQ(back.volume, h.volume);
  EXPECT_EQ(back.binning.bins, h.binning.bins);
  EXPECT_NEAR(back.binning.lo, h.binning.lo, 1e-15);
  EXPECT_NEAR(back.binning.width, h.binning.width, 1e-15);
  EXPECT_FALSE(histogram_from_csv("nonsense\n", back).ok());
  EXPECT_FALSE(histogram_from_csv("lo,hi,volume,fraction\n1,2\n", back).ok());
}

TEST(StretchHistogram, JsonHasTheBins) {
  const StretchHistogram h = stretch_histogram(synthetic({1.01}, {3.0}));
  const std::string j = histogram_to_json(h);
  EXPECT_NE(j.find("\"bins\":40"), std::string::npos);
  EXPECT_NE(j.find("\"volume\":[3,"), std::string::npos);
}

}  // namespace
}  // namespace shellmaps
