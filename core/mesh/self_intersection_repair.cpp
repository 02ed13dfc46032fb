// Self-intersection removal by CGAL Polygon Mesh Processing.
#include "core/mesh/self_intersection_repair.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/cgal_surface_mesh.h"
#include "core/mesh/closed_union.h"
#include "core/mesh/crossing_cut.h"
#include "core/mesh/mesh_cleanup.h"

#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>

namespace shellmaps {
namespace {

constexpr int kRounds = 6;

int count(const std::vector<char>& hit) { return static_cast<int>(std::count(hit.begin(), hit.end(), 1)); }

// CGAL's experimental remeshing of the crossing patches; false when crossings remain.
bool cgal_remesh(const TriMesh& mesh, TriMesh& out) {
  CgalSurfaceMesh sm;
  if (!to_surface_mesh(mesh, sm)) return false;
  CGAL::Polygon_mesh_processing::experimental::remove_self_intersections(sm);
  if (!from_surface_mesh(sm, out)) return false;
  const std::vector<char> left = crossing_faces(out);
  return !left.empty() && count(left) == 0;
}

// The faces of `in` that `out` lost and the ones it gained (faces compared by their corner
// points, as a cycle).
void account(const TriMesh& in, const TriMesh& out, SelfIntersectionRepair& r) {
  auto corners = [](const TriMesh& m) {
    std::vector<std::array<double, 9>> c(static_cast<size_t>(m.num_faces()));
    for (int f = 0; f < m.num_faces(); ++f) {
      std::array<std::array<double, 3>, 3> p;
      for (int k = 0; k < 3; ++k) p[k] = {m.V(m.F(f, k), 0), m.V(m.F(f, k), 1), m.V(m.F(f, k), 2)};
      std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());  // the cycle, from its least corner
      for (int k = 0; k < 3; ++k) std::copy(p[k].begin(), p[k].end(), c[f].begin() + 3 * k);
    }
    std::sort(c.begin(), c.end());
    return c;
  };
  const auto a = corners(in), b = corners(out);
  std::vector<std::array<double, 9>> kept;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(kept));
  r.cut_faces = in.num_faces() - static_cast<int>(kept.size());
  r.fill_faces = out.num_faces() - static_cast<int>(kept.size());
}

}  // namespace

SelfIntersectionRepair remove_self_intersections(TriMesh& mesh) {
  SelfIntersectionRepair r;
  const std::vector<char> before = crossing_faces(mesh);
  if (before.empty()) {
    r.status = Status::Error(StatusCode::InvalidMesh, "cannot look for self-intersections: the mesh is not manifold");
    return r;
  }
  r.intersecting_faces = count(before);
  if (r.intersecting_faces == 0) return r;
  TriMesh out = mesh;
  out.UV.resize(0, 6);
  r.united_parts = unite_crossing_closed_parts(out);
  std::vector<char> hit = crossing_faces(out);
  if (hit.empty()) {  // the union is not a polygon mesh: without it
    out = mesh;
    out.UV.resize(0, 6);
    r.united_parts = 0;
    hit = before;
  }
  TriMesh remeshed;
  if (count(hit) > 0 && cgal_remesh(out, remeshed)) {
    out = std::move(remeshed);
  } else if (count(hit) > 0) {
    const TriMesh uncut = out;
    const auto input_boundary = boundary_edges(out);
    while (count(hit) > 0 && r.rounds < kRounds) {
      cut_and_fill(out, hit, r.rounds, input_boundary);
      ++r.rounds;
      hit = crossing_faces(out);
      if (hit.empty()) break;  // not a polygon mesh any more: refused below
    }
    if (hit.empty() || count(hit) > 0 || out.num_faces() == 0) {
      const int f = static_cast<int>(std::find(before.begin(), before.end(), 1) - before.begin());
      r.status = Status::Error(StatusCode::InvalidMesh,
                               "the surface crosses itself (" + std::to_string(r.intersecting_faces) + " faces, e.g. face " +
                                   std::to_string(f) + ") and neither CGAL's remeshing nor " +
                                   std::to_string(kRounds) + " rounds of cutting out and filling removed every crossing")
                     .at_face(f);
      return r;
    }
    r.open_holes = loops_beyond(out, input_boundary);
    account(uncut, out, r);
  }
  remove_unreferenced_vertices(out);
  mesh = std::move(out);
  r.changed = true;
  return r;
}

}  // namespace shellmaps
