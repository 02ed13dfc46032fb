#pragma once
// The boundary loops of a mesh: simple cycles of its boundary edges (edges of one face), the
// holes that mesh checks report per connected component and that make a surface open.
// Spec §1 (objects: the base surface S, closed or with boundary).
#include <array>
#include <vector>

namespace shellmaps {

// Counts simple cycles in the boundary-edge graph: walks along unused edges keeping the
// current path on a stack and closes a loop whenever the walk comes back to a vertex of
// the path (so two holes pinched at one vertex count as two loops). Walks start at
// odd-degree vertices first (only in non-manifold meshes) so that an open chain of
// boundary edges counts as one loop.
// Adds each loop to the count of the component of its first vertex.
// edges: the boundary edges (vertex pairs, vertices 0..n-1); vertex_comp: each vertex's
// component (-1: none); loops_per_comp (one count per component) is incremented. Returns the
// number of loops.
int count_boundary_loops(int n, const std::vector<std::array<int, 2>>& edges, const std::vector<int>& vertex_comp,
                         std::vector<int>& loops_per_comp);

}  // namespace shellmaps
