#pragma once
// The key of an undirected mesh edge {a, b} (vertex ids >= 0): (min << 32) | max, one
// 64-bit integer that sorts edges by their smaller, then their larger vertex.
// Spec: none of its own; names the mesh edges of spec §1 (checks, charts, subdivision).
#include <algorithm>
#include <cstdint>

namespace shellmaps {

inline std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

}  // namespace shellmaps
