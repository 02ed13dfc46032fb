// Shell generation with pinned vertices (spec §10).
#include "core/generation/pinned_shell.h"

#include <array>
#include <string>
#include <vector>

#include "core/geometry/exact_predicates.h"
#include "core/offset/extrusion_directions.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/pinned_refinement.h"

namespace shellmaps {
namespace {

// Two faces within two rings of the pinned vertices that cross each other (exactly, as the
// shell detection judges base contact), or {-1, -1}.
std::array<int, 2> crossing_faces_near(const TriMesh& mesh, const std::vector<int>& pinned) {
  const int n = mesh.num_vertices();
  std::vector<char> near(static_cast<size_t>(n), 0);
  for (int p : pinned) near[p] = 1;
  for (int ring = 0; ring < 2; ++ring) {
    std::vector<char> grown = near;
    for (int f = 0; f < mesh.num_faces(); ++f)
      if (near[mesh.F(f, 0)] || near[mesh.F(f, 1)] || near[mesh.F(f, 2)])
        for (int c = 0; c < 3; ++c) grown[mesh.F(f, c)] = 1;
    near.swap(grown);
  }
  std::vector<int> faces;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (near[mesh.F(f, 0)] || near[mesh.F(f, 1)] || near[mesh.F(f, 2)]) faces.push_back(f);
  auto points = [&](int f) {
    return std::array<Eigen::Vector3d, 3>{mesh.V.row(mesh.F(f, 0)).transpose(), mesh.V.row(mesh.F(f, 1)).transpose(),
                                          mesh.V.row(mesh.F(f, 2)).transpose()};
  };
  auto ids = [&](int f) { return std::array<int, 3>{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)}; };
  if (faces.size() > 2000) return {-1, -1};  // a local question: the pinned vertices are few
  for (size_t a = 0; a < faces.size(); ++a)
    for (size_t b = a + 1; b < faces.size(); ++b)
      if (triangles_intersect_improperly(points(faces[a]), ids(faces[a]), points(faces[b]), ids(faces[b])))
        return {faces[a], faces[b]};
  return {-1, -1};
}

}  // namespace

bool generate_pinned_shell(const TriMesh& mesh, ShellOptions& options, const Progress& progress, ShellResult& out) {
  const int n = mesh.num_vertices();
  options.pinned.assign(static_cast<size_t>(n), 0);
  if (!validate_for_shell(mesh).ok()) return false;  // generate_shell names the problem
  const ExtrusionDirections input = extrusion_directions(mesh);
  if (input.infeasible.empty()) return false;
  const std::vector<int>& pinned = input.infeasible;
  PinnedRefinement ref = refine_around_pinned(mesh, pinned);
  const ExtrusionDirections refined = extrusion_directions(ref.mesh);
  if (refined.infeasible != pinned) {  // a midpoint between two exactly opposite faces
    int v = -1;
    for (int i : refined.infeasible)
      if (i >= n) {
        v = ref.midpoint_edge(i - n, 0);
        const int w = ref.midpoint_edge(i - n, 1);
        out.status = Status::Error(StatusCode::InvalidMesh,
                                   "no valid shell exists even with pinned vertices: the faces at edge (" +
                                       std::to_string(v) + ", " + std::to_string(w) +
                                       ") are exactly opposite (the surface folds flat onto itself there)")
                         .at_vertex(v);
        return true;
      }
    out.status = refined.status;
    return true;
  }
  ShellOptions o = options;
  o.pinned.assign(static_cast<size_t>(ref.mesh.num_vertices()), 0);
  for (int p : pinned) o.pinned[static_cast<size_t>(p)] = 1;
  if (o.vertex_height.size() == n) o.vertex_height = refine_vertex_field(ref, o.vertex_height);
  out = generate_shell(ref.mesh, o, progress);
  if (!out.status.ok()) {  // named in the input's numbering: the obstruction, then what pinning met
    if (out.status.code == StatusCode::Aborted) return true;
    const std::string after = out.status.message;
    out.status = input.status;
    const std::array<int, 2> crossing = crossing_faces_near(mesh, pinned);
    if (crossing[0] >= 0)
      out.status.message += "; the base surface crosses itself there (faces " + std::to_string(crossing[0]) +
                            " and " + std::to_string(crossing[1]) +
                            "), so no shell can be valid, pinned or not, until that is repaired (shellmap repair --self-intersections)";
    else
      out.status.message += "; pinned (spec §10), the refined shell is still refused: " + after;
    return true;
  }
  out.pinned_vertices = pinned;
  out.refined_faces = ref.refined_faces;
  out.refined_base = std::move(ref.mesh);
  for (int p : pinned) {
    if (out.vertex_height.size() > p) out.vertex_height[p] = 0;
    if (out.achieved_vertex_height.size() > p) out.achieved_vertex_height[p] = 0;
  }
  return true;
}

}  // namespace shellmaps
