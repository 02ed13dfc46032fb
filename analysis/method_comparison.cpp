#include "analysis/method_comparison.h"

#include <chrono>
#include <cmath>

#include "core/shell/height_ceiling.h"
#include "core/generation/intersection_prevention.h"
#include "core/validity/shell_intersections.h"

namespace shellmaps {

MethodRow measure_shell(const TriMesh& mesh, const ShellResult& result, int threads) {
  MethodRow row;
  row.status = result.status;
  row.seconds = result.time.total;
  row.height = result.height;
  if (!result.status.ok()) return row;
  const Shell& s = result.shell;
  const TetStretch st = compute_tet_stretch(s, {}, threads);
  row.stretch = finalize_stretch(stretch_sums(st, threads));
  row.histogram = stretch_histogram(st);
  row.average_distance = shell_average_distance(s, mesh.F, threads).mean;
  const ShellIntersections found = detect_shell_intersections(s, threads);  // spec §5, exact
  if (found.status.ok()) {
    row.self_intersections = found.offset_self_intersections();
    row.base_intersections = found.offset_base_intersections();
    row.valid = found.valid();
  }
  const int n = s.base_vertices;
  // Against the requested height: prevention (spec §5) lowers vertex_height where it must.
  Eigen::VectorXd requested = result.requested_vertex_height;
  if (requested.size() != n) requested = result.vertex_height;
  if (requested.size() != n) requested = Eigen::VectorXd::Constant(n, result.height);
  const OffsetPerHeight oh = offset_per_height(s, requested);
  row.mean_offset_over_h = oh.mean;
  row.max_offset_over_h = oh.max;
  row.iterations = result.prevention_iterations;
  const Eigen::VectorXd& asked = result.requested_vertex_height;
  if (asked.size() == n && result.vertex_height.size() == n && (asked.array() > 0).all())
    row.full_height_face_share =
        summarize_achieved_height(mesh, asked, result.vertex_height.cwiseQuotient(asked)).full_height_face_share;
  return row;
}

std::vector<MethodRow> compare_methods(const TriMesh& mesh, const ComparisonOptions& options,
                                       const Progress& progress) {
  std::vector<MethodRow> rows;
  const size_t m = options.methods.size();
  for (size_t i = 0; i < m; ++i) {
    if (progress.should_abort()) break;
    ShellOptions o = options.shell;
    o.method = options.methods[i];
    const auto t0 = std::chrono::steady_clock::now();
    const ShellResult r = generate_shell(mesh, o, progress.sub(double(i) / m, (i + 0.8) / m));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    MethodRow row = measure_shell(mesh, r, options.threads);
    row.method = o.method;
    row.name = to_string(o.method);
    row.seconds = wall;
    rows.push_back(std::move(row));
    progress(double(i + 1) / m, std::string("compared ") + to_string(o.method));
  }
  return rows;
}

}  // namespace shellmaps
