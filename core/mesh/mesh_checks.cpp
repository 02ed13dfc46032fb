#include "core/mesh/mesh_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "core/mesh/boundary_loops.h"
#include "core/mesh/mesh_check_messages.h"
#include "core/mesh/uv_charts.h"
#include "core/base/disjoint_sets.h"
#include "core/base/edge_key.h"

namespace shellmaps {

namespace {

// Union-find with a parity bit: the flip of each element relative to its root (used for
// orientability: two faces sharing an edge in the same direction need opposite flips).
struct ParityUnionFind {
  std::vector<int> parent, rank;
  std::vector<char> parity;  // flip of x relative to parent[x]
  explicit ParityUnionFind(int n)
      : parent(static_cast<size_t>(n)), rank(static_cast<size_t>(n), 0), parity(static_cast<size_t>(n), 0) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  // Root of x and the flip of x relative to it (union by rank keeps chains O(log n)).
  std::pair<int, char> find(int x) const {
    char p = 0;
    while (parent[x] != x) {
      p ^= parity[x];
      x = parent[x];
    }
    return {x, p};
  }
  // Requires flip(a) xor flip(b) == rel. Returns false on a contradiction.
  bool relate(int a, int b, char rel) {
    auto [ra, pa] = find(a);
    auto [rb, pb] = find(b);
    if (ra == rb) return (pa ^ pb) == rel;
    if (rank[ra] < rank[rb]) std::swap(ra, rb);
    parent[rb] = ra;
    parity[rb] = static_cast<char>(pa ^ pb ^ rel);
    if (rank[ra] == rank[rb]) ++rank[ra];
    return true;
  }
};

// One directed side of an edge: face `face` uses it from corner `corner` to corner+1.
struct HalfEdge {
  std::uint64_t key;  // (min vertex << 32) | max vertex
  int face;
  int corner;
};

int key_lo(std::uint64_t k) { return static_cast<int>(k >> 32); }
int key_hi(std::uint64_t k) { return static_cast<int>(k & 0xffffffffu); }

// Twice the area of a triangle is "zero" when it is at most this fraction of the
// squared longest edge (the height over the longest edge is below 1e-12 of its length),
// or when it is not finite.
constexpr double kDegenerateRatio = 1e-12;

bool zero_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double twice_area = (b - a).cross(c - a).norm();
  const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !(twice_area > kDegenerateRatio * longest) || !std::isfinite(twice_area);
}

bool face_in_range(const TriMesh& m, int f) {
  const int n = m.num_vertices();
  for (int k = 0; k < 3; ++k)
    if (m.F(f, k) < 0 || m.F(f, k) >= n) return false;
  return true;
}
bool face_repeats(const TriMesh& m, int f) {
  return m.F(f, 0) == m.F(f, 1) || m.F(f, 1) == m.F(f, 2) || m.F(f, 2) == m.F(f, 0);
}

}  // namespace

bool has_zero_area(const TriMesh& mesh, int f) {
  return zero_area(mesh.V.row(mesh.F(f, 0)).transpose(), mesh.V.row(mesh.F(f, 1)).transpose(),
                   mesh.V.row(mesh.F(f, 2)).transpose());
}

MeshReport check_mesh(const TriMesh& mesh) {
  MeshReport r;
  const int n = mesh.num_vertices();
  const int m = mesh.num_faces();
  r.vertices = n;
  r.faces = m;

  // Per face: in range (safe to dereference), repeated vertex, zero area.
  std::vector<char> topo(static_cast<size_t>(m), 0);  // faces that take part in the topology
  std::vector<char> referenced(static_cast<size_t>(n), 0);
  for (int f = 0; f < m; ++f) {
    if (!face_in_range(mesh, f)) {
      r.out_of_range_faces.push_back(f);
      r.degenerate_faces.push_back(f);
      for (int k = 0; k < 3; ++k)
        if (mesh.F(f, k) >= 0 && mesh.F(f, k) < n) referenced[mesh.F(f, k)] = 1;
      continue;
    }
    for (int k = 0; k < 3; ++k) referenced[mesh.F(f, k)] = 1;
    if (face_repeats(mesh, f)) {
      r.degenerate_faces.push_back(f);
      continue;
    }
    topo[f] = 1;
    if (has_zero_area(mesh, f)) r.degenerate_faces.push_back(f);
  }
  for (int v = 0; v < n; ++v) {
    if (referenced[v])
      ++r.referenced_vertices;
    else
      r.unreferenced_vertices.push_back(v);
  }

  // Duplicate faces: same vertex set as an earlier face (in-range faces only).
  {
    std::vector<std::pair<std::array<int, 3>, int>> sorted;
    sorted.reserve(static_cast<size_t>(m));
    for (int f = 0; f < m; ++f) {
      if (!face_in_range(mesh, f)) continue;
      std::array<int, 3> k{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
      std::sort(k.begin(), k.end());
      sorted.emplace_back(k, f);
    }
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 1; i < sorted.size(); ++i)
      if (sorted[i].first == sorted[i - 1].first) r.duplicate_faces.push_back(sorted[i].second);
    std::sort(r.duplicate_faces.begin(), r.duplicate_faces.end());
  }

  // Half-edges of the topological faces, grouped by undirected edge: O(F log F).
  std::vector<HalfEdge> he;
  he.reserve(static_cast<size_t>(3) * static_cast<size_t>(m));
  for (int f = 0; f < m; ++f)
    if (topo[f])
      for (int k = 0; k < 3; ++k) he.push_back({edge_key(mesh.F(f, k), mesh.F(f, (k + 1) % 3)), f, k});
  std::sort(he.begin(), he.end(), [](const HalfEdge& a, const HalfEdge& b) {
    return a.key != b.key ? a.key < b.key : a.face < b.face;
  });

  // Components: vertices joined through topological faces.
  DisjointSets vuf(n);
  for (int f = 0; f < m; ++f)
    if (topo[f]) {
      vuf.unite(mesh.F(f, 0), mesh.F(f, 1));
      vuf.unite(mesh.F(f, 1), mesh.F(f, 2));
    }
  std::vector<int> vertex_comp(static_cast<size_t>(n), -1);
  std::vector<int> root_comp(static_cast<size_t>(n), -1);
  for (int f = 0; f < m; ++f) {  // components numbered by their first face
    if (!topo[f]) continue;
    const int root = vuf.find(mesh.F(f, 0));
    if (root_comp[root] < 0) root_comp[root] = r.components++;
  }
  for (int f = 0; f < m; ++f)
    if (topo[f])
      for (int k = 0; k < 3; ++k) vertex_comp[mesh.F(f, k)] = root_comp[vuf.find(mesh.F(f, k))];
  const int nc = r.components;
  std::vector<int> comp_v(nc, 0), comp_e(nc, 0), comp_f(nc, 0), comp_b(nc, 0), comp_boundary_edges(nc, 0);
  std::vector<char> comp_manifold(nc, 1), comp_orientable(nc, 1);
  std::vector<double> comp_volume(nc, 0.0);
  for (int v = 0; v < n; ++v)
    if (vertex_comp[v] >= 0) ++comp_v[vertex_comp[v]];
  for (int f = 0; f < m; ++f) {
    if (!topo[f]) continue;
    const int c = vertex_comp[mesh.F(f, 0)];
    ++comp_f[c];
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), d = mesh.V.row(mesh.F(f, 2));
    comp_volume[c] += a.dot(b.cross(d)) / 6.0;
  }

  // Walk the edge groups: boundary, non-manifold, orientation, fans at vertices.
  ParityUnionFind orient(m);
  DisjointSets corners(3 * m);  // corner 3f+k; corners of one vertex joined across shared edges
  std::vector<std::array<int, 2>> boundary;
  auto corner_at = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) == v) return 3 * f + k;
    return 3 * f;
  };
  for (size_t i = 0; i < he.size();) {
    size_t j = i;
    while (j < he.size() && he[j].key == he[i].key) ++j;
    const int count = static_cast<int>(j - i);
    const int a = key_lo(he[i].key), b = key_hi(he[i].key);
    const int c = vertex_comp[a];
    ++r.edges;
    ++comp_e[c];
    if (count == 1) {
      ++r.boundary_edges;
      ++comp_boundary_edges[c];
      boundary.push_back({a, b});
    } else {
      if (count > 2) {
        r.non_manifold_edges.push_back({a, b});
        comp_manifold[c] = 0;
      }
      for (size_t k = i + 1; k < j; ++k) {
        corners.unite(corner_at(he[i].face, a), corner_at(he[k].face, a));
        corners.unite(corner_at(he[i].face, b), corner_at(he[k].face, b));
      }
      if (count == 2) {
        const bool fwd0 = mesh.F(he[i].face, he[i].corner) == a;
        const bool fwd1 = mesh.F(he[i + 1].face, he[i + 1].corner) == a;
        const bool same = fwd0 == fwd1;
        if (same) {
          r.oriented = false;
          r.inconsistent_edges.push_back({a, b});
        }
        if (!orient.relate(he[i].face, he[i + 1].face, same ? 1 : 0)) comp_orientable[c] = 0;
      }
    }
    i = j;
  }
  // A vertex is non-manifold when its corners fall into more than one fan.
  {
    std::vector<int> first_root(static_cast<size_t>(n), -1);
    std::vector<char> flagged(static_cast<size_t>(n), 0);
    for (int f = 0; f < m; ++f) {
      if (!topo[f]) continue;
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.F(f, k);
        const int root = corners.find(3 * f + k);
        if (first_root[v] < 0)
          first_root[v] = root;
        else if (first_root[v] != root)
          flagged[v] = 1;
      }
    }
    for (int v = 0; v < n; ++v)
      if (flagged[v]) {
        r.non_manifold_vertices.push_back(v);
        comp_manifold[vertex_comp[v]] = 0;
      }
  }
  for (int c = 0; c < nc; ++c)
    if (!comp_orientable[c]) r.orientable = false;

  count_boundary_loops(n, boundary, vertex_comp, comp_b);
  for (int c = 0; c < nc; ++c) r.boundary_loops += comp_b[c];

  // Euler characteristic and genus per component (chi = 2 - 2g - b for orientable manifolds).
  r.euler_characteristic.resize(nc);
  r.component_genus.resize(nc);
  r.genus = 0;
  for (int c = 0; c < nc; ++c) {
    const int chi = comp_v[c] - comp_e[c] + comp_f[c];
    r.euler_characteristic[c] = chi;
    const int twice_g = 2 - chi - comp_b[c];
    const bool defined = comp_manifold[c] && comp_orientable[c] && twice_g >= 0 && twice_g % 2 == 0;
    r.component_genus[c] = defined ? twice_g / 2 : -1;
    if (!defined)
      r.genus = -1;
    else if (r.genus >= 0)
      r.genus += twice_g / 2;
    if (comp_boundary_edges[c] == 0) r.signed_volume += comp_volume[c];
  }

  // Texture coordinates: charts, mirrored and degenerate UV triangles.
  r.has_uv = mesh.has_uv();
  if (r.has_uv) {
    r.uv_charts = compute_uv_charts(mesh).count;
    for (int f = 0; f < m; ++f) {
      const double a2 = 2.0 * signed_uv_area(mesh, f);
      const Eigen::Vector2d p0(mesh.UV(f, 0), mesh.UV(f, 1)), p1(mesh.UV(f, 2), mesh.UV(f, 3)),
          p2(mesh.UV(f, 4), mesh.UV(f, 5));
      const double longest = std::max({(p1 - p0).squaredNorm(), (p2 - p1).squaredNorm(), (p0 - p2).squaredNorm()});
      if (!(std::abs(a2) > kDegenerateRatio * longest) || !std::isfinite(a2))
        r.degenerate_uv_faces.push_back(f);
      else if (a2 < 0)
        r.mirrored_uv_faces.push_back(f);
    }
  }
  return r;
}

Status validate_for_shell(const TriMesh& mesh) {
  const int n = mesh.num_vertices();
  const int m = mesh.num_faces();
  if (m == 0) return Status::Error(StatusCode::InvalidMesh, "the mesh has no faces");
  for (int v = 0; v < n; ++v)
    if (!mesh.V.row(v).allFinite())
      return non_finite_vertex_error(v);
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= n)
        return Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(f) + " uses vertex index " +
                                                          std::to_string(mesh.F(f, k)) + ", outside [0, " +
                                                          std::to_string(n) + ")")
            .at_face(f);
  for (int f = 0; f < m; ++f)
    if (face_repeats(mesh, f))
      return repeated_vertex_error(f, mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2));

  const MeshReport r = check_mesh(mesh);
  if (!r.degenerate_faces.empty()) {
    return zero_area_error(r.degenerate_faces.front());
  }
  if (!r.duplicate_faces.empty()) {
    const int f = r.duplicate_faces.front();
    std::array<int, 3> key{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
    std::sort(key.begin(), key.end());
    int first = -1;
    for (int g = 0; g < f && first < 0; ++g) {
      std::array<int, 3> k{mesh.F(g, 0), mesh.F(g, 1), mesh.F(g, 2)};
      std::sort(k.begin(), k.end());
      if (k == key) first = g;
    }
    return duplicate_face_error(f, first);
  }
  if (!r.non_manifold_edges.empty()) {
    const auto e = r.non_manifold_edges.front();
    int count = 0;
    for (int f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k)
        if (edge_key(mesh.F(f, k), mesh.F(f, (k + 1) % 3)) == edge_key(e[0], e[1])) ++count;
    return non_manifold_edge_error(e[0], e[1], count);
  }
  if (!r.non_manifold_vertices.empty()) {
    const int v = r.non_manifold_vertices.front();
    return Status::Error(StatusCode::InvalidMesh, "vertex " + std::to_string(v) +
                                                      " joins more than one fan of faces (non-manifold vertex)")
        .at_vertex(v);
  }
  if (!r.inconsistent_edges.empty()) {
    const auto e = r.inconsistent_edges.front();
    std::vector<int> faces;
    for (int f = 0; f < m && faces.size() < 2; ++f)
      for (int k = 0; k < 3; ++k)
        if (mesh.F(f, k) == e[0] && mesh.F(f, (k + 1) % 3) == e[1]) faces.push_back(f);
    if (faces.size() < 2) {
      faces.clear();
      for (int f = 0; f < m && faces.size() < 2; ++f)
        for (int k = 0; k < 3; ++k)
          if (mesh.F(f, k) == e[1] && mesh.F(f, (k + 1) % 3) == e[0]) faces.push_back(f);
    }
    Status s = inconsistent_edge_error(
        e[0], e[1], faces.size() == 2 ? std::to_string(faces[0]) + " and " + std::to_string(faces[1]) : "?",
        r.orientable);
    if (!faces.empty()) s.at_face(faces[1 % faces.size()]);
    return s;
  }
  return Status::Success();
}

}  // namespace shellmaps
