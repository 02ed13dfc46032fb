// Face-ring distances by breadth-first search (core/mesh/face_rings.h).
#include "core/mesh/face_rings.h"

#include <algorithm>
#include <utility>

namespace shellmaps {

FaceRings::FaceRings(std::vector<std::array<int, 3>> faces) : faces_(std::move(faces)), seen_(faces_.size(), 0) {
  int n = 0;
  for (const auto& f : faces_)
    for (int v : f) n = std::max(n, v + 1);
  start_.assign(static_cast<size_t>(n) + 1, 0);
  for (const auto& f : faces_)
    for (int v : f)
      if (v >= 0) ++start_[static_cast<size_t>(v) + 1];
  for (size_t v = 0; v < static_cast<size_t>(n); ++v) start_[v + 1] += start_[v];
  incident_.resize(static_cast<size_t>(start_.back()));
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (size_t f = 0; f < faces_.size(); ++f)
    for (int v : faces_[f])
      if (v >= 0) incident_[static_cast<size_t>(fill[static_cast<size_t>(v)]++)] = static_cast<int>(f);
}

bool FaceRings::within(int a, int b, int rings) {
  const int nf = static_cast<int>(faces_.size());
  if (a < 0 || b < 0 || a >= nf || b >= nf) return false;
  ++stamp_;
  frontier_.assign(1, a);
  seen_[static_cast<size_t>(a)] = stamp_;
  for (int d = 0;; ++d) {
    if (std::find(frontier_.begin(), frontier_.end(), b) != frontier_.end()) return true;
    if (d == rings || frontier_.empty()) return false;
    next_.clear();
    for (int f : frontier_)
      for (int v : faces_[static_cast<size_t>(f)]) {
        if (v < 0) continue;
        for (int e = start_[static_cast<size_t>(v)]; e < start_[static_cast<size_t>(v) + 1]; ++e) {
          const int g = incident_[static_cast<size_t>(e)];
          if (seen_[static_cast<size_t>(g)] != stamp_) {
            seen_[static_cast<size_t>(g)] = stamp_;
            next_.push_back(g);
          }
        }
      }
    frontier_.swap(next_);
  }
}

}  // namespace shellmaps
