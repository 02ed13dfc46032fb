#pragma once
// Morton (Z-order) codes of 3D grid cells: the bits of x, y and z interleaved, so that cells
// near in space are mostly near in the code. Point location (core/geometry/point_location.cpp)
// orders its tets and its queries by it.
// Spec: none of its own; a memory order for the point location of spec §8.
#include <cstdint>

namespace shellmaps {

// Spreads the low 21 bits of v so that bit i lands on bit 3 i.
inline std::uint64_t morton_spread(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// The 63-bit Morton code of cell (x, y, z) (low 21 bits of each): bit 3 i + a is bit i of
// axis a (x = 0).
inline std::uint64_t morton3(std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  return morton_spread(x) | morton_spread(y) << 1 | morton_spread(z) << 2;
}

}  // namespace shellmaps
