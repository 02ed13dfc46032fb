#pragma once
// Conversion between TriMesh and CGAL::Surface_mesh for the repairs done by CGAL Polygon Mesh
// Processing (core/mesh/mesh_repair.cpp, core/mesh/self_intersection_repair.cpp). Internal: includes CGAL.
// Spec §1 (objects: the base surface S).
#include <array>
#include <vector>

// GCC 12 reports a false -Warray-bounds inside CGAL::Surface_mesh's property arrays.
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalSurfaceMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

// The surface mesh of `m` (UVs not carried); false when its faces do not form a polygon mesh.
inline bool to_surface_mesh(const TriMesh& m, CgalSurfaceMesh& sm) {
  std::vector<CgalKernel::Point_3> points;
  for (int i = 0; i < m.num_vertices(); ++i) points.emplace_back(m.V(i, 0), m.V(i, 1), m.V(i, 2));
  std::vector<std::array<std::size_t, 3>> polygons(static_cast<size_t>(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f)
    polygons[f] = {static_cast<std::size_t>(m.F(f, 0)), static_cast<std::size_t>(m.F(f, 1)),
                   static_cast<std::size_t>(m.F(f, 2))};
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons)) return false;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, sm);
  return true;
}

// `out` from `sm` after collecting its garbage (no UVs); false when a face is not a triangle.
inline bool from_surface_mesh(CgalSurfaceMesh& sm, TriMesh& out) {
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

}  // namespace shellmaps
