#pragma once
// Repair of a dirty triangle mesh into one that shell generation accepts (spec §1):
// coincident vertices merged, collapsed, zero-area and duplicate faces removed,
// non-manifold edges and vertices split, faces reoriented, unreferenced vertices dropped.
#include <string>

#include "core/base/status.h"
#include "core/mesh/self_intersection_repair.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct MeshRepairOptions {
  double merge_tolerance = 1e-9;  // vertices closer than this times the bounding-box diagonal are one
  // Remesh faces that cross others (core/mesh/self_intersection_repair.h). Off by default: the parts
  // split apart at non-manifold simplices touch, which CGAL counts as crossing.
  bool remove_self_intersections = false;
};

struct MeshRepairReport {
  Status status;                  // InvalidMesh naming what cannot be repaired (a Moebius edge, ...)
  int merged_vertices = 0;        // vertices merged into a coincident one
  int collapsed_faces = 0;        // faces with a repeated vertex (after merging), removed
  int duplicate_faces = 0;        // faces with the vertex set of an earlier face, removed
  int non_manifold_edges = 0;     // edges with more than two faces, split apart
  int non_manifold_vertices = 0;  // vertices whose faces form several fans, split into one copy per fan
  int split_vertices = 0;         // vertex copies added by those splits
  int reoriented_faces = 0;       // faces turned to agree with their component / outward
  int zero_area_faces = 0;        // faces of zero area, removed by edge collapse or flip (CGAL PMP)
  SelfIntersectionRepair crossing;  // the self-intersection step (options.remove_self_intersections)
  int unreferenced_vertices = 0;  // vertices used by no face, dropped
  bool dropped_uv = false;        // per-corner UVs dropped (zero-area removal rebuilds faces)
  int changes() const {
    return merged_vertices + collapsed_faces + duplicate_faces + split_vertices + reoriented_faces + zero_area_faces +
           crossing.intersecting_faces + crossing.united_parts + crossing.cut_faces + crossing.fill_faces +
           unreferenced_vertices;
  }
};

// Repairs `mesh` in place, in the order of the report's fields: merging uses a hash grid of the
// tolerance; duplicate faces are matched by vertex set (the first is kept); non-manifold
// simplices are split by CGAL::Polygon_mesh_processing::orient_polygon_soup, keeping each
// face's own winding; orientation as core/mesh/mesh_orientation.h (majority, closed components
// outward); zero-area faces by CGAL::Polygon_mesh_processing::remove_degenerate_faces. On
// failure (not orientable; not finite; zero-area faces CGAL cannot remove; the result still
// failing validate_for_shell) the status names it and `mesh` is left as it was given.
MeshRepairReport repair_mesh(TriMesh& mesh, const MeshRepairOptions& options = {});

// "merged 3 vertices, removed 2 duplicate faces, ..." (only the nonzero counts; "nothing to repair").
std::string describe(const MeshRepairReport& report);

}  // namespace shellmaps
