// Tests of core/base/disjoint_sets.h against components found by a breadth-first search.
#include "core/base/disjoint_sets.h"

#include <gtest/gtest.h>

#include <queue>
#include <random>
#include <utility>
#include <vector>

namespace shellmaps {
namespace {

TEST(DisjointSets, SetsAreTheGraphComponentsEachRootedAtItsSmallestElement) {
  std::mt19937 rng(7);
  const int n = 500;
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<std::pair<int, int>> edges;
  for (int e = 0; e < 400; ++e) edges.emplace_back(pick(rng), pick(rng));
  DisjointSets sets(n);
  int merges = 0;
  for (auto [a, b] : edges) merges += sets.unite(a, b);

  std::vector<std::vector<int>> adj(n);
  for (auto [a, b] : edges) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  std::vector<int> smallest(n, -1);  // per vertex: the smallest vertex of its component
  int components = 0;
  for (int s = 0; s < n; ++s) {
    if (smallest[s] >= 0) continue;
    ++components;
    std::queue<int> q;
    q.push(s);
    smallest[s] = s;  // s is the smallest unvisited, hence the smallest of its component
    while (!q.empty()) {
      const int v = q.front();
      q.pop();
      for (int w : adj[v])
        if (smallest[w] < 0) {
          smallest[w] = s;
          q.push(w);
        }
    }
  }
  for (int v = 0; v < n; ++v) EXPECT_EQ(sets.find(v), smallest[v]) << v;
  EXPECT_EQ(merges, n - components);  // each successful unite removes one set
}

TEST(DisjointSets, UniteOfOneSetIsFalse) {
  DisjointSets sets(4);
  EXPECT_TRUE(sets.unite(3, 2));
  EXPECT_FALSE(sets.unite(2, 3));
  EXPECT_TRUE(sets.unite(1, 3));
  EXPECT_EQ(sets.find(3), 1);
  EXPECT_EQ(sets.find(0), 0);
}

}  // namespace
}  // namespace shellmaps
