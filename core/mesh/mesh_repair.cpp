#include "core/mesh/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

// GCC 12 reports a false -Warray-bounds inside CGAL::Surface_mesh's property arrays.
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Surface_mesh.h>

#include "core/mesh/cgal_surface_mesh.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/mesh_cleanup.h"
#include "core/mesh/mesh_orientation.h"
#include "core/mesh/self_intersection_repair.h"

namespace shellmaps {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace PMP = CGAL::Polygon_mesh_processing;

// Keeps the faces (and their UV rows) with keep[f] set.
void keep_faces(TriMesh& m, const std::vector<char>& keep) {
  int q = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    if (!keep[f]) continue;
    m.F.row(q) = m.F.row(f);
    if (m.has_uv()) m.UV.row(q) = m.UV.row(f);
    ++q;
  }
  const bool uv = m.has_uv();
  m.F.conservativeResize(q, 3);
  if (uv) m.UV.conservativeResize(q, 6);
}

// Union of vertices within `tol` of an earlier one (hash grid of cell tol, 27 neighbour cells).
int merge_coincident(TriMesh& m, double tol) {
  const int n = m.num_vertices();
  std::vector<int> rep(static_cast<size_t>(n));
  struct Hash {
    size_t operator()(const std::array<int64_t, 3>& k) const {
      return static_cast<size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<int64_t, 3>, std::vector<int>, Hash> grid;
  int merged = 0;
  for (int i = 0; i < n; ++i) {
    std::array<int64_t, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = static_cast<int64_t>(std::floor(m.V(i, a) / tol));
    rep[i] = i;
    for (int dx = -1; dx <= 1 && rep[i] == i; ++dx)
      for (int dy = -1; dy <= 1 && rep[i] == i; ++dy)
        for (int dz = -1; dz <= 1 && rep[i] == i; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((m.V.row(i) - m.V.row(j)).norm() <= tol) {
              rep[i] = j;
              break;
            }
        }
    if (rep[i] == i) grid[c].push_back(i);
    else ++merged;
  }
  for (int f = 0; f < m.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) m.F(f, j) = rep[m.F(f, j)];
  return merged;
}

struct SplitVisitor : PMP::Default_orientation_visitor {
  std::set<std::pair<std::size_t, std::size_t>>* edges;  // CGAL reports an edge once per extra face
  int* vertices;
  std::vector<char>* reversed;
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t) { edges->insert({std::min(a, b), std::max(a, b)}); }
  void non_manifold_vertex(std::size_t, std::size_t) { ++*vertices; }
  void polygon_orientation_reversed(std::size_t p) { (*reversed)[p] ^= 1; }
};

// Splits non-manifold edges and vertices (CGAL orient_polygon_soup), then restores every
// face's own winding (the reversals CGAL made are undone; orientation is decided afterwards).
void split_non_manifold(TriMesh& m, MeshRepairReport& r) {
  std::vector<Kernel::Point_3> points;
  points.reserve(m.num_vertices());
  for (int i = 0; i < m.num_vertices(); ++i) points.emplace_back(m.V(i, 0), m.V(i, 1), m.V(i, 2));
  std::vector<std::vector<std::size_t>> polygons(m.num_faces());
  for (int f = 0; f < m.num_faces(); ++f)
    polygons[f] = {static_cast<std::size_t>(m.F(f, 0)), static_cast<std::size_t>(m.F(f, 1)),
                   static_cast<std::size_t>(m.F(f, 2))};
  std::vector<char> reversed(polygons.size(), 0);
  std::set<std::pair<std::size_t, std::size_t>> edges;
  SplitVisitor visitor;
  visitor.edges = &edges;
  visitor.vertices = &r.non_manifold_vertices;
  visitor.reversed = &reversed;
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
  r.non_manifold_edges = static_cast<int>(edges.size());
  r.split_vertices = static_cast<int>(points.size()) - m.num_vertices();
  m.V.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) m.V.row(i) << points[i].x(), points[i].y(), points[i].z();
  for (int f = 0; f < m.num_faces(); ++f) {
    if (reversed[f]) std::reverse(polygons[f].begin(), polygons[f].end());
    for (int j = 0; j < 3; ++j) m.F(f, j) = static_cast<int>(polygons[f][j]);
  }
}

// Removes zero-area faces by CGAL's edge collapses and flips; false when some remain.
bool remove_zero_area_faces(TriMesh& m) {
  CgalSurfaceMesh sm;
  if (!to_surface_mesh(m, sm)) return false;
  const bool ok = PMP::remove_degenerate_faces(sm);
  TriMesh out;
  if (!from_surface_mesh(sm, out)) return false;
  m = out;
  return ok;
}

Status cannot(const std::string& what) {
  return Status::Error(StatusCode::InvalidMesh, "cannot repair the mesh: " + what);
}

}  // namespace

MeshRepairReport repair_mesh(TriMesh& mesh, const MeshRepairOptions& options) {
  MeshRepairReport r;
  TriMesh m = mesh;
  const int n = m.num_vertices();
  for (int i = 0; i < n; ++i)
    if (!m.V.row(i).allFinite()) {
      r.status = cannot("vertex " + std::to_string(i) + " has a non-finite coordinate").at_vertex(i);
      return r;
    }
  for (int f = 0; f < m.num_faces(); ++f)
    for (int j = 0; j < 3; ++j)
      if (m.F(f, j) < 0 || m.F(f, j) >= n) {
        r.status = cannot("face " + std::to_string(f) + " uses vertex " + std::to_string(m.F(f, j)) + " of " +
                          std::to_string(n))
                       .at_face(f);
        return r;
      }
  // 1. Coincident vertices, relative to the bounding-box diagonal.
  if (n > 0 && options.merge_tolerance > 0) {
    const double diag = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
    if (diag > 0) r.merged_vertices = merge_coincident(m, options.merge_tolerance * diag);
  }
  // 2. Collapsed faces (a repeated vertex), 3. duplicate faces (same vertex set, first kept).
  {
    std::vector<char> keep(static_cast<size_t>(m.num_faces()), 1);
    std::vector<std::pair<std::array<int, 3>, int>> sets;
    for (int f = 0; f < m.num_faces(); ++f) {
      std::array<int, 3> s{m.F(f, 0), m.F(f, 1), m.F(f, 2)};
      std::sort(s.begin(), s.end());
      if (s[0] == s[1] || s[1] == s[2]) {
        keep[f] = 0;
        ++r.collapsed_faces;
      } else {
        sets.push_back({s, f});
      }
    }
    std::sort(sets.begin(), sets.end());
    for (size_t i = 1; i < sets.size(); ++i)
      if (sets[i].first == sets[i - 1].first) {
        keep[sets[i].second] = 0;
        ++r.duplicate_faces;
      }
    keep_faces(m, keep);
  }
  if (m.num_faces() == 0) {
    r.status = cannot("no face is left after removing collapsed and duplicate faces");
    return r;
  }
  // 4. Not orientable: nothing to repair (splitting would cut the band open).
  {
    TriMesh probe = m;
    const OrientationRepair o = orient_faces(probe);
    if (!o.status.ok()) {
      r.status = cannot(o.status.message);
      r.status.edge = o.status.edge;
      return r;
    }
  }
  // 5. Non-manifold edges and vertices split apart, each face keeping its winding.
  const MeshReport before = check_mesh(m);
  if (!before.manifold()) split_non_manifold(m, r);
  // 6. Orientation: majority of each component, closed components outward.
  const OrientationRepair o = orient_faces(m);
  if (!o.status.ok()) {
    r.status = cannot(o.status.message);
    return r;
  }
  r.reoriented_faces = o.flipped_faces;
  // 7. Zero-area faces.
  const MeshReport shaped = check_mesh(m);
  if (!shaped.degenerate_faces.empty()) {
    r.zero_area_faces = static_cast<int>(shaped.degenerate_faces.size());
    r.dropped_uv = m.has_uv();
    if (!remove_zero_area_faces(m)) {
      r.status = cannot("face " + std::to_string(shaped.degenerate_faces.front()) +
                        " has zero area and could not be removed by edge collapse or flip")
                     .at_face(shaped.degenerate_faces.front());
      return r;
    }
  }
  // 7b. Self-intersections (a surface crossing itself has no valid shell).
  if (options.remove_self_intersections) {
    const bool had_uv = m.has_uv();
    r.crossing = remove_self_intersections(m);
    if (!r.crossing.status.ok()) {
      r.status = cannot(r.crossing.status.message);
      return r;
    }
    r.dropped_uv = r.dropped_uv || (r.crossing.changed && had_uv);
  }
  // 8. Unreferenced vertices.
  const int referenced_before = m.num_vertices();
  remove_unreferenced_vertices(m);
  r.unreferenced_vertices = referenced_before - m.num_vertices();
  const Status valid = validate_for_shell(m);
  if (!valid.ok()) {
    r.status = cannot("after repair, " + valid.message);
    return r;
  }
  mesh = m;
  return r;
}

std::string describe(const MeshRepairReport& r) {
  std::string s;
  auto add = [&](int count, const std::string& what) {
    if (count > 0) s += (s.empty() ? "" : ", ") + std::to_string(count) + " " + what;
  };
  add(r.merged_vertices, "coincident vertices merged");
  add(r.collapsed_faces, "collapsed faces removed");
  add(r.duplicate_faces, "duplicate faces removed");
  add(r.non_manifold_edges, "non-manifold edges split");
  add(r.non_manifold_vertices, "non-manifold vertices split");
  add(r.reoriented_faces, "faces reoriented");
  add(r.zero_area_faces, "zero-area faces removed");
  const SelfIntersectionRepair& c = r.crossing;
  add(c.united_parts, "closed parts crossing each other united");
  if (c.rounds == 0 && c.united_parts > 0) add(c.intersecting_faces, "self-intersecting faces removed");
  else if (c.rounds == 0) add(c.intersecting_faces, "self-intersecting faces remeshed");
  else add(c.intersecting_faces, "self-intersecting faces removed (CGAL's remeshing left crossings: " +
                                     std::to_string(c.cut_faces) + " faces cut out, " +
                                     std::to_string(c.fill_faces) + " filling faces added, " +
                                     std::to_string(c.open_holes) + " holes left open, rounds: " +
                                     std::to_string(c.rounds) + ")");
  add(r.unreferenced_vertices, "unreferenced vertices dropped");
  if (r.dropped_uv) s += ", texture coordinates dropped";
  return s.empty() ? "nothing to repair" : s;
}

}  // namespace shellmaps
