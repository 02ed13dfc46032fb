#include "core/offset/barrier/barrier_start.h"

#include <algorithm>
#include <string>
#include <vector>

#include "core/base/stopwatch.h"
#include "core/offset/extrusion_directions.h"
#include "core/validity/offending_vertices.h"
#include "core/validity/shell_intersections.h"

namespace shellmaps {
namespace barrier_detail {

BarrierStart barrier_start(const TriMesh& mesh, const Eigen::VectorXd& h, int k, const BarrierOptions& o,
                           int detect_threads, const Progress& progress) {
  BarrierStart out = thin_barrier_start(mesh, h, k, o, progress);
  if (out.status.ok() && o.certify) certify_barrier_start(mesh, h, k, o, detect_threads, out, progress);
  return out;
}

BarrierStart thin_barrier_start(const TriMesh& mesh, const Eigen::VectorXd& h, int k, const BarrierOptions& o,
                                const Progress& progress) {
  BarrierStart out;
  progress(0.0, "barrier: extrusion directions");
  const ExtrusionDirections ed = extrusion_directions(mesh);
  // Spec §10: a pinned vertex (h_i = 0) needs no direction; its offset is the base point.
  for (int i : ed.infeasible)
    if (h[i] > 0) {
      out.status = ed.status;
      return out;
    }
  const UniformThickness ut = max_uniform_thickness(mesh, ed.d, h, k);
  if (!(ut.fraction > 0)) {
    out.status = Status::Error(StatusCode::InvalidMesh, "no positive uniform extrusion thickness was certified");
    return out;
  }
  // The thickest per-vertex start: each vertex starts at the root of its own tets,
  // neighbours limited to a thickness ratio, the vertices of non-positive tets lowered until
  // exact orient3d finds every tet positive; then (certify) the vertices of faces the exact
  // detection flags (spec §5) are lowered until it finds nothing.
  const Eigen::VectorXd root = (h.array() > 0).select(ut.vertex_root * o.start_margin, 1.0);  // pins limit nobody
  Eigen::VectorXd s = thickest_extrusion(mesh, ed.d, h, k, root, o.start_ratio, o.start_lower_factor);
  if (!((h.array() > 0).select(s, 1.0).minCoeff() > 0)) s.setConstant(o.start_margin * ut.fraction);
  s = (h.array() > 0).select(s, 0.0);
  out.shell = extruded_shell(mesh, ed.d, h, k, s);
  out.fractions = std::move(s);
  out.directions = ed.d;
  out.uniform_fraction = ut.fraction;
  out.mean_fraction = out.fractions.mean();
  return out;
}

void certify_barrier_start(const TriMesh& mesh, const Eigen::VectorXd& h, int k, const BarrierOptions& o,
                           int detect_threads, BarrierStart& out, const Progress& progress) {
  const int n = mesh.num_vertices();
  Eigen::VectorXd& s = out.fractions;
  Shell& shell = out.shell;
  DetectionCache cache;  // the lowering rounds move few points
  for (int it = 0;; ++it) {
    if (progress.should_abort()) {
      out.status = Status::Error(StatusCode::Aborted, "aborted");
      return;
    }
    const auto td = SteadyClock::now();
    ShellIntersections found = detect_shell_intersections(shell, cache, detect_threads);
    out.seconds_detect += seconds_since(td);
    if (!found.status.ok()) {
      out.status = found.status;
      return;
    }
    if (found.valid()) break;
    if (it >= 40) {
      const int f = !found.offending_faces.empty() && found.offending_faces.size() > 1 &&
                            !found.offending_faces[1].empty()
                        ? found.offending_faces[1].front()
                        : -1;
      out.status = Status::Error(StatusCode::InvalidMesh,
                                 "no valid start shell: face " + std::to_string(f) +
                                     " stays invalid at the lowest thickness (does the base touch itself?)")
                       .at_face(f);
      return;
    }
    const std::vector<char> mark = offending_vertices(mesh, found, o.ring);
    for (int i = 0; i < n; ++i)
      if (mark[i]) s[i] = it < 20 ? s[i] * o.start_lower_factor : std::min(s[i], out.uniform_fraction) * 0.5;
    shell = extruded_shell(mesh, out.directions, h, k, s);
  }
  out.mean_fraction = s.mean();
}

}  // namespace barrier_detail
}  // namespace shellmaps
