// Cut and fill of crossing faces (CGAL Polygon Mesh Processing).
#include "core/mesh/crossing_cut.h"

#include <algorithm>
#include <iterator>
#include <unordered_map>
#include <utility>

#include "core/base/disjoint_sets.h"
#include "core/base/edge_key.h"
#include "core/mesh/cgal_surface_mesh.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

namespace shellmaps {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Mesh = CgalSurfaceMesh;
constexpr int kSplinterFaces = 8;

// Keeps the faces with keep[f] set (UVs dropped: the fills have none).
void keep_faces(TriMesh& m, const std::vector<char>& keep) {
  Eigen::MatrixXi F(std::count(keep.begin(), keep.end(), 1), 3);
  int q = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    if (keep[f]) F.row(q++) = m.F.row(f);
  m.F = std::move(F);
  m.UV.resize(0, 6);
}

// Marks the faces of the smaller fans at every vertex whose kept faces form several fans
// (faces around v joined through their edges at v); the largest fan stays. Returns how many.
int mark_bow_ties(const TriMesh& m, std::vector<char>& keep) {
  std::vector<std::vector<int>> around(static_cast<size_t>(m.num_vertices()));
  for (int f = 0; f < m.num_faces(); ++f)
    if (keep[f])
      for (int c = 0; c < 3; ++c) around[m.F(f, c)].push_back(f);
  int marked = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    const std::vector<int>& fan = around[v];
    if (fan.size() < 2) continue;
    DisjointSets sets(static_cast<int>(fan.size()));
    std::unordered_map<int, int> by_other;  // other end of an edge at v -> a face using it
    for (int i = 0; i < static_cast<int>(fan.size()); ++i)
      for (int c = 0; c < 3; ++c) {
        const int w = m.F(fan[i], c);
        if (w == v) continue;
        auto [it, fresh] = by_other.emplace(w, i);
        if (!fresh) sets.unite(i, it->second);
      }
    std::unordered_map<int, int> size;
    for (int i = 0; i < static_cast<int>(fan.size()); ++i) ++size[sets.find(i)];
    if (size.size() < 2) continue;
    int largest = -1;
    for (const auto& [root, n] : size)
      if (largest < 0 || n > size[largest] || (n == size[largest] && root < largest)) largest = root;
    for (int i = 0; i < static_cast<int>(fan.size()); ++i)
      if (sets.find(i) != largest && keep[fan[i]]) {
        keep[fan[i]] = 0;
        ++marked;
      }
  }
  return marked;
}

// Marks the edge-connected pieces of fewer than kSplinterFaces kept faces that border a cut face.
int mark_splinters(const TriMesh& m, std::vector<char>& keep, const std::vector<char>& was_cut) {
  DisjointSets sets(m.num_faces());
  std::unordered_map<std::uint64_t, int> first;
  std::vector<char> borders_cut(static_cast<size_t>(m.num_faces()), 0);
  std::unordered_map<std::uint64_t, std::vector<int>> by_edge;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) by_edge[edge_key(m.F(f, c), m.F(f, (c + 1) % 3))].push_back(f);
  for (const auto& [key, faces] : by_edge) {
    bool any_cut = false;
    for (int f : faces) any_cut = any_cut || was_cut[f];
    int kept = -1;
    for (int f : faces) {
      if (!keep[f]) continue;
      borders_cut[f] = borders_cut[f] || any_cut;
      if (kept >= 0) sets.unite(kept, f);
      kept = f;
    }
  }
  std::unordered_map<int, int> size;
  std::unordered_map<int, char> touched;
  for (int f = 0; f < m.num_faces(); ++f)
    if (keep[f]) {
      ++size[sets.find(f)];
      touched[sets.find(f)] |= borders_cut[f];
    }
  int marked = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    if (keep[f] && size[sets.find(f)] < kSplinterFaces && touched[sets.find(f)]) {
      keep[f] = 0;
      ++marked;
    }
  return marked;
}

// Fills the holes of `m` none of whose edges is in input_boundary; returns per added face its
// patch (hole) number, after the faces `m` had.
std::vector<int> fill_holes(TriMesh& m, const std::unordered_set<std::uint64_t>& input_boundary, CrossingCut& r) {
  Mesh sm;
  if (!to_surface_mesh(m, sm)) return {};
  std::vector<Mesh::Halfedge_index> holes;
  std::vector<char> seen(sm.number_of_halfedges(), 0);
  for (auto h : sm.halfedges()) {
    if (!sm.is_border(h) || seen[h.idx()]) continue;
    bool fresh = true;
    for (auto g : CGAL::halfedges_around_face(h, sm)) {
      seen[g.idx()] = 1;
      if (input_boundary.count(edge_key(sm.source(g).idx(), sm.target(g).idx()))) fresh = false;
    }
    if (fresh) holes.push_back(h);
    else ++r.open_holes;
  }
  const int before = m.num_faces();
  std::vector<int> patch_of_new;
  for (size_t k = 0; k < holes.size(); ++k) {
    std::vector<Mesh::Face_index> faces;
    std::vector<Mesh::Vertex_index> vertices;
    PMP::triangulate_refine_and_fair_hole(sm, holes[k], std::back_inserter(faces), std::back_inserter(vertices));
    if (faces.empty()) {
      ++r.open_holes;
      continue;
    }
    for (auto f : faces) {
      const size_t i = f.idx() - static_cast<size_t>(before);
      if (patch_of_new.size() <= i) patch_of_new.resize(i + 1, -1);
      patch_of_new[i] = static_cast<int>(k);
    }
  }
  TriMesh out;
  if (!from_surface_mesh(sm, out)) return {};
  m = std::move(out);
  patch_of_new.resize(static_cast<size_t>(m.num_faces() - before), -1);
  return patch_of_new;
}

}  // namespace

std::vector<char> crossing_faces(const TriMesh& mesh) {
  Mesh sm;
  if (!to_surface_mesh(mesh, sm)) return {};
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  std::vector<char> hit(static_cast<size_t>(mesh.num_faces()), 0);
  for (const auto& [a, b] : pairs) hit[a.idx()] = hit[b.idx()] = 1;
  return hit;
}

std::unordered_set<std::uint64_t> boundary_edges(const TriMesh& mesh) {
  std::unordered_map<std::uint64_t, int> uses;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) ++uses[edge_key(mesh.F(f, c), mesh.F(f, (c + 1) % 3))];
  std::unordered_set<std::uint64_t> once;
  for (const auto& [key, n] : uses)
    if (n == 1) once.insert(key);
  return once;
}

int loops_beyond(const TriMesh& mesh, const std::unordered_set<std::uint64_t>& input_boundary) {
  DisjointSets loops(mesh.num_vertices());
  std::vector<int> widened;
  for (const std::uint64_t key : boundary_edges(mesh)) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    loops.unite(a, b);
    if (!input_boundary.count(key)) widened.push_back(a);
  }
  std::unordered_set<int> roots;
  for (int v : widened) roots.insert(loops.find(v));
  return static_cast<int>(roots.size());
}

CrossingCut cut_and_fill(TriMesh& mesh, std::vector<char> cut, int rings,
                         const std::unordered_set<std::uint64_t>& input_boundary) {
  CrossingCut r;
  TriMesh& m = mesh;
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<char> at(static_cast<size_t>(m.num_vertices()), 0);
    for (int f = 0; f < m.num_faces(); ++f)
      if (cut[f])
        for (int c = 0; c < 3; ++c) at[m.F(f, c)] = 1;
    for (int f = 0; f < m.num_faces(); ++f) cut[f] = cut[f] || at[m.F(f, 0)] || at[m.F(f, 1)] || at[m.F(f, 2)];
  }
  std::vector<char> keep(cut.size());
  for (size_t f = 0; f < cut.size(); ++f) keep[f] = !cut[f];
  while (mark_bow_ties(m, keep) + mark_splinters(m, keep, cut) > 0) {
    for (size_t f = 0; f < cut.size(); ++f) cut[f] = cut[f] || !keep[f];
  }
  r.removed_faces = static_cast<int>(std::count(cut.begin(), cut.end(), 1));
  keep_faces(m, keep);
  const int before = m.num_faces();
  const std::vector<int> patch = fill_holes(m, input_boundary, r);
  // A fill that crosses the mesh is taken out again: that hole stays open.
  const std::vector<char> crossing = crossing_faces(m);
  std::vector<char> bad_patch(patch.size() + 1, 0);
  for (size_t i = 0; i < patch.size() && !crossing.empty(); ++i)
    if (patch[i] >= 0 && crossing[before + i]) bad_patch[patch[i]] = 1;
  std::vector<char> keep_fill(static_cast<size_t>(m.num_faces()), 1);
  std::vector<char> counted(bad_patch.size(), 0);
  for (size_t i = 0; i < patch.size(); ++i) {
    if (patch[i] < 0) continue;
    if (bad_patch[patch[i]]) {
      keep_fill[before + i] = 0;
      if (!counted[patch[i]]) ++r.open_holes;
    } else {
      ++r.fill_faces;
      if (!counted[patch[i]]) ++r.filled_holes;
    }
    counted[patch[i]] = 1;
  }
  if (std::count(keep_fill.begin(), keep_fill.end(), 0) > 0) keep_faces(m, keep_fill);
  return r;
}

}  // namespace shellmaps
