#pragma once
// Disjoint sets (union-find) over 0..n-1 with path halving; the smaller root stays the root,
// so every set is represented by its smallest element once all unions are made.
// Spec: none of its own; groups faces into the charts of spec §1 (texture space, seams).
#include <algorithm>
#include <numeric>
#include <vector>

namespace shellmaps {

class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(static_cast<size_t>(n)) { std::iota(parent_.begin(), parent_.end(), 0); }

  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }

  // Joins the sets of a and b; false when they were one set already.
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace shellmaps
