// Tests of core/base/edge_key.h: one key per undirected edge, ordered as the vertex pairs.
#include "core/base/edge_key.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>

namespace shellmaps {
namespace {

TEST(EdgeKey, SymmetricDecodableAndOrderedLikeThePairs) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, 2000000000);
  for (int i = 0; i < 1000; ++i) {
    const int a = pick(rng), b = pick(rng), c = pick(rng), d = pick(rng);
    EXPECT_EQ(edge_key(a, b), edge_key(b, a));
    EXPECT_EQ(static_cast<int>(edge_key(a, b) >> 32), std::min(a, b));
    EXPECT_EQ(static_cast<int>(edge_key(a, b) & 0xffffffffu), std::max(a, b));
    const auto p = std::minmax(a, b), q = std::minmax(c, d);
    EXPECT_EQ(edge_key(a, b) < edge_key(c, d), p < q);
  }
  EXPECT_EQ(edge_key(0, 1), 1u);
  EXPECT_EQ(edge_key(1, 0), 1u);
  EXPECT_NE(edge_key(0, 2), edge_key(1, 1));
}

}  // namespace
}  // namespace shellmaps
