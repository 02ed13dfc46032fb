// Union of crossing closed parts (CGAL Polygon Mesh Processing corefinement).
#include "core/mesh/closed_union.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <iterator>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/base/disjoint_sets.h"
#include "core/mesh/cgal_surface_mesh.h"
#include "core/mesh/crossing_cut.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

namespace shellmaps {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

// The faces of `mesh` with part[f] == p, as a mesh of its own.
TriMesh part_of(const TriMesh& mesh, const std::vector<int>& part, int p) {
  TriMesh out;
  std::unordered_map<int, int> id;
  std::vector<std::array<int, 3>> faces;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (part[f] != p) continue;
    std::array<int, 3> t;
    for (int c = 0; c < 3; ++c) t[c] = id.emplace(mesh.F(f, c), static_cast<int>(id.size())).first->second;
    faces.push_back(t);
  }
  out.V.resize(static_cast<Eigen::Index>(id.size()), 3);
  for (const auto& [old, now] : id) out.V.row(now) = mesh.V.row(old);
  out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) out.F.row(f) << faces[f][0], faces[f][1], faces[f][2];
  return out;
}

}  // namespace

int unite_crossing_closed_parts(TriMesh& mesh) {
  const int nf = mesh.num_faces();
  DisjointSets sets(mesh.num_vertices());
  for (int f = 0; f < nf; ++f) sets.unite(mesh.F(f, 0), mesh.F(f, 1)), sets.unite(mesh.F(f, 0), mesh.F(f, 2));
  std::vector<int> part(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) part[f] = sets.find(mesh.F(f, 0));
  std::unordered_map<int, char> open;  // part -> it has a boundary edge
  for (int f = 0; f < nf; ++f) open.emplace(part[f], 0);
  const auto boundary = boundary_edges(mesh);
  for (const std::uint64_t key : boundary) open[sets.find(static_cast<int>(key >> 32))] = 1;
  CgalSurfaceMesh whole;
  if (!to_surface_mesh(mesh, whole)) return 0;
  std::vector<std::pair<CgalSurfaceMesh::Face_index, CgalSurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(whole, std::back_inserter(pairs));
  std::unordered_map<int, char> join;  // part -> 1: crosses another closed part; 0: crosses itself
  for (const auto& [a, b] : pairs) {
    const int pa = part[a.idx()], pb = part[b.idx()];
    if (pa == pb) join[pa] = 0;
    else if (!open[pa] && !open[pb]) join.emplace(pa, 1), join.emplace(pb, 1);
  }
  std::vector<int> united;
  for (const auto& [p, ok] : join)
    if (ok) united.push_back(p);
  if (united.size() < 2) return 0;
  CgalSurfaceMesh acc;
  for (size_t i = 0; i < united.size(); ++i) {
    CgalSurfaceMesh next;
    if (!to_surface_mesh(part_of(mesh, part, united[i]), next) || !PMP::does_bound_a_volume(next)) return 0;
    if (i == 0) {
      acc = std::move(next);
      continue;
    }
    CgalSurfaceMesh out;
    if (!PMP::corefine_and_compute_union(acc, next, out)) return 0;
    acc = std::move(out);
  }
  // Corefinement leaves slivers where the parts meet near a vertex or an edge: zero-area faces
  // removed, then caps (an angle above 179.9 degrees) flipped and needles collapsed.
  TriMesh u;
  if (!PMP::remove_degenerate_faces(acc)) return 0;
  PMP::experimental::remove_almost_degenerate_faces(acc, std::cos(179.9 * M_PI / 180), 1e4, 0.0);
  if (!from_surface_mesh(acc, u)) return 0;
  std::vector<char> in_union(static_cast<size_t>(nf), 0);
  for (int p : united)
    for (int f = 0; f < nf; ++f) in_union[f] = in_union[f] || part[f] == p;
  TriMesh out;
  out.V.resize(mesh.num_vertices() + u.num_vertices(), 3);
  out.V << mesh.V, u.V;
  out.F.resize(nf - static_cast<int>(std::count(in_union.begin(), in_union.end(), 1)) + u.num_faces(), 3);
  int q = 0;
  for (int f = 0; f < nf; ++f)
    if (!in_union[f]) out.F.row(q++) = mesh.F.row(f);
  for (int f = 0; f < u.num_faces(); ++f) out.F.row(q++) = u.F.row(f).array() + mesh.num_vertices();
  mesh = std::move(out);
  return static_cast<int>(united.size());
}

}  // namespace shellmaps
