// Self-intersection removal by CGAL Polygon Mesh Processing.
#include "core/self_intersection_repair.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

// GCC 12 reports a false -Warray-bounds inside CGAL::Surface_mesh's property arrays.
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

namespace shellmaps {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

bool to_surface_mesh(const TriMesh& m, Mesh& sm) {
  std::vector<Kernel::Point_3> points;
  for (int i = 0; i < m.num_vertices(); ++i) points.emplace_back(m.V(i, 0), m.V(i, 1), m.V(i, 2));
  std::vector<std::array<std::size_t, 3>> polygons(static_cast<size_t>(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f)
    polygons[f] = {static_cast<std::size_t>(m.F(f, 0)), static_cast<std::size_t>(m.F(f, 1)),
                   static_cast<std::size_t>(m.F(f, 2))};
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return false;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  return true;
}

bool from_surface_mesh(Mesh& sm, TriMesh& out) {
  sm.collect_garbage();
  out = TriMesh{};
  out.V.resize(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    out.V.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  out.F.resize(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  int f = 0;
  for (auto face : sm.faces()) {
    int j = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(face), sm)) {
      if (j < 3) out.F(f, j) = static_cast<int>(v.idx());
      ++j;
    }
    if (j != 3) return false;
    ++f;
  }
  return true;
}

// Faces of sm crossing another (pairs from CGAL), as the indices of the first face of each pair.
std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> crossings(const Mesh& sm) {
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  return pairs;
}

}  // namespace

SelfIntersectionRepair remove_self_intersections(TriMesh& mesh) {
  SelfIntersectionRepair r;
  Mesh sm;
  if (!to_surface_mesh(mesh, sm)) {
    r.status = Status::Error(StatusCode::InvalidMesh, "cannot look for self-intersections: the mesh is not manifold");
    return r;
  }
  const auto before = crossings(sm);
  if (before.empty()) return r;
  std::vector<char> hit(static_cast<size_t>(mesh.num_faces()), 0);
  for (const auto& [a, b] : before) hit[a.idx()] = hit[b.idx()] = 1;
  for (char h : hit) r.intersecting_faces += h;
  PMP::experimental::remove_self_intersections(sm);
  const auto after = crossings(sm);
  TriMesh out;
  if (!after.empty() || !from_surface_mesh(sm, out)) {
    const int f = static_cast<int>(before.front().first.idx());
    r.status = Status::Error(StatusCode::InvalidMesh,
                             "the surface crosses itself (" + std::to_string(r.intersecting_faces) +
                                 " faces, e.g. face " + std::to_string(f) + " and face " +
                                 std::to_string(static_cast<int>(before.front().second.idx())) +
                                 ") and CGAL could not remove every crossing")
                   .at_face(f);
    return r;
  }
  mesh = std::move(out);
  r.changed = true;
  return r;
}

}  // namespace shellmaps
