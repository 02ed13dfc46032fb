// Shell generation with pinned vertices (spec §10).
#include "core/generation/pinned_shell.h"

#include <array>
#include <string>
#include <vector>

#include "core/generation/base_crossing.h"
#include "core/offset/extrusion_directions.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/pinned_refinement.h"

namespace shellmaps {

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
    const std::array<int, 2> crossing = base_crossing_near(mesh, pinned);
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
