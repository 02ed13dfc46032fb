#pragma once
// Overlapping UV triangles (spec §1 texture space): pairs of faces whose texture triangles share interior
// points, decided exactly (CGAL's filtered orientation predicate, no epsilon), so that a
// packed atlas can be certified free of overlaps. Touching along an edge or at a point is
// not an overlap.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct UVOverlaps {
  std::vector<std::array<int, 2>> pairs;  // faces (f < g) whose UV triangles' interiors intersect
  std::vector<int> degenerate;            // faces whose UV triangle has zero area exactly (not tested)
  bool truncated = false;                 // stopped at max_pairs
};

// True when the interiors of the two UV triangles intersect, exactly. Either orientation is
// accepted; a triangle of exactly zero area has no interior (false).
bool uv_triangles_overlap(const std::array<Eigen::Vector2d, 3>& a, const std::array<Eigen::Vector2d, 3>& b);

// All overlapping pairs of the mesh's per-corner UV triangles (mesh.UV), found through a
// uniform grid over the UV bounding box (about F cells) and tested with uv_triangles_overlap;
// stops after max_pairs pairs (truncated). Without UVs, or with non-finite UVs in a face
// (listed as degenerate), that face is skipped.
UVOverlaps find_uv_overlaps(const TriMesh& mesh, std::size_t max_pairs = 1000);

}  // namespace shellmaps
