#pragma once
// Pieces of a triangle mesh for the distributed solve, where no partitioner runs upstream
// (tests, benchmarks): a slab partition of the faces and the piece one rank holds.
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// This rank's piece: its faces, the vertices they use in ascending global id, and the ids.
struct MeshPiece {
  TriMesh mesh;                        // V, F (and UV) of the piece's faces
  std::vector<long long> global_ids;   // per piece vertex: its row in the whole mesh
  std::vector<int> faces;              // per piece face: its row in the whole mesh
};

// Part 0..parts-1 of every face: equal counts of faces ordered by their centroid's coordinate
// along the bounding box's longest axis (ties by face id), so that parts are slabs.
std::vector<int> slab_partition(const TriMesh& mesh, int parts);

// The faces of part `which` (part[f] == which) and the vertices they use.
MeshPiece extract_piece(const TriMesh& mesh, const std::vector<int>& part, int which);

}  // namespace shellmaps
