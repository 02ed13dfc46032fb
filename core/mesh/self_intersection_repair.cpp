// Self-intersection removal by CGAL Polygon Mesh Processing.
#include "core/mesh/self_intersection_repair.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/cgal_surface_mesh.h"

#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

namespace shellmaps {
namespace {

using Mesh = CgalSurfaceMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

// The pairs of faces of sm that cross each other (CGAL PMP).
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
