#pragma once
// Cutting the faces of a base surface that cross others out and filling the holes left
// (spec §5, §10: a base that crosses or touches itself admits no valid shell at any height).
// The parts of core/mesh/self_intersection_repair.h's fallback where CGAL's remeshing fails.
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Per face of a manifold mesh: it meets another face other than along the vertices and edge
// they share by id (CGAL::Polygon_mesh_processing::self_intersections, exact predicates; two
// distinct vertices at one point touch). Empty when the faces do not form a polygon mesh.
std::vector<char> crossing_faces(const TriMesh& mesh);

struct CrossingCut {
  int removed_faces = 0;  // faces cut out: the crossing ones, their rings, fans cut off at bow-ties, splinters
  int filled_holes = 0;   // holes filled by CGAL PMP triangulate_refine_and_fair_hole
  int fill_faces = 0;     // triangles those fills added
  int open_holes = 0;     // cut holes left open: joined to a boundary of the input, or their fill crossed again
};

// Removes the faces with cut[f] set and every face within `rings` vertex rings of them; then,
// until none is left, the smaller fans at a vertex whose faces form several (a bow-tie) and the
// pieces of fewer than 8 faces the cut split off; then fills each hole none of whose edges is in
// `input_boundary` (edge_key of the boundary edges the mesh had before any cut) and takes a fill
// out again when it crosses the mesh (the hole stays open). Vertices keep their ids (new ones are
// appended; unused ones stay); the orientation is kept. `mesh` must be manifold and oriented.
CrossingCut cut_and_fill(TriMesh& mesh, std::vector<char> cut, int rings,
                         const std::unordered_set<std::uint64_t>& input_boundary);

// The boundary loops of a manifold `mesh` with an edge not in `input_boundary` (holes a cut made or widened).
int loops_beyond(const TriMesh& mesh, const std::unordered_set<std::uint64_t>& input_boundary);

// edge_key of the edges of `mesh` used by exactly one face.
std::unordered_set<std::uint64_t> boundary_edges(const TriMesh& mesh);

}  // namespace shellmaps
