#pragma once
// Topological and geometric checks of a base mesh (spec §1). Every list
// names the offending elements so that callers can report exactly what is wrong.
#include <array>
#include <vector>

#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct MeshReport {
  int vertices = 0;               // rows of V
  int faces = 0;                  // rows of F
  int referenced_vertices = 0;    // vertices used by at least one face
  std::vector<int> unreferenced_vertices;
  int edges = 0;                  // distinct undirected edges
  int boundary_edges = 0;         // edges with exactly one face
  int boundary_loops = 0;         // closed chains of boundary edges
  int components = 0;             // face-connected components (through shared vertices)
  std::vector<int> euler_characteristic;  // per component: V_used - E + F
  std::vector<int> component_genus;       // per component: (2 - chi - b) / 2, -1 if not manifold
  int genus = 0;                          // sum over components (-1 when undefined)
  std::vector<std::array<int, 2>> non_manifold_edges;   // edges with more than 2 faces
  std::vector<int> non_manifold_vertices;               // vertices whose faces form more than one fan
  std::vector<int> duplicate_faces;        // faces with the same vertex set as an earlier face
  std::vector<int> degenerate_faces;       // zero area, or a repeated vertex, or an index out of range
  std::vector<int> out_of_range_faces;     // faces with an index outside [0, vertices)
  bool oriented = true;                    // every interior edge used once in each direction
  std::vector<std::array<int, 2>> inconsistent_edges;   // edges used twice in the same direction
  bool orientable = true;                  // some flip of faces makes it oriented (false: Moebius-like)
  double signed_volume = 0.0;              // of the closed components, right-hand rule
  bool has_uv = false;
  int uv_charts = 0;
  std::vector<int> mirrored_uv_faces;      // negative signed UV area
  std::vector<int> degenerate_uv_faces;    // zero UV area

  bool manifold() const { return non_manifold_edges.empty() && non_manifold_vertices.empty(); }
  bool closed() const { return boundary_edges == 0; }
};

// All checks in O(F log F); never fails (out-of-range indices are reported, not
// dereferenced). Faces with an out-of-range or repeated index take no part in edges,
// components, orientation or genus; zero-area faces do. Orientation is judged on edges
// with exactly 2 faces. Boundary loops are the simple cycles of the boundary-edge graph
// (two holes pinched at a vertex are two loops; in non-manifold meshes an open chain of
// boundary edges counts as one). Component genus is -1 when the component is not
// manifold or not orientable. Zero area: twice the area at most 1e-12 of the squared
// longest edge (scale-free), or not finite; the same rule in UV for degenerate UV faces.
MeshReport check_mesh(const TriMesh& mesh);

// Whether face f (indices in range) has zero area by check_mesh's rule above.
bool has_zero_area(const TriMesh& mesh, int f);

// The preconditions of shell generation: finite coordinates, no out-of-range or
// repeated indices, no degenerate or duplicate faces, manifold, consistently oriented.
// Returns the first violation, in that order, naming the face, edge or vertex, e.g.
// "edge (12, 40) is shared by 3 faces (non-manifold)"; InvalidMesh, or Ok. Unreferenced
// vertices are not refused here (the readers drop them; see remove_unreferenced_vertices).
Status validate_for_shell(const TriMesh& mesh);

}  // namespace shellmaps
