// Adaptive stepping against self-intersection (spec §5).
#include "core/generation/intersection_prevention.h"

#include "core/offset/extrusion_directions.h"
#include "core/shell/height_ceiling.h"
#include "core/mesh/vertex_normals.h"
#include "core/shell/pinned_corners.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "core/generation/prevention_brackets.h"
#include "core/generation/shell_build.h"
#include "core/solve/sparse_cholesky.h"
#include "core/shell/tet_laplacian.h"
#include "core/base/blas_threads.h"
#include "core/base/stopwatch.h"
#include "core/validity/offending_vertices.h"

namespace shellmaps {
namespace {

// Re-solves the offset layers for new absolute heights (OffsetResolver below). The Poisson
// energy reading keeps one CHOLMOD symbolic analysis (the pattern of L_UU does not depend on h,
// spec §3.3) and refactorizes numerically, with the lowered vertices held (PreventionOptions::
// hold); the other methods go through build_shell.
// Vertices whose displacement is invalid at every height (u_i . n_t <= 0 for an incident face)
// keep its length but move along a valid extrusion direction (core/generation/prevention_brackets.h).
int redirect_invalid_displacements(const TriMesh& mesh, const MatrixX3d& unit_face_normals,
                                   const ExtrusionDirections& directions, int layers, MatrixX3d& layer_points) {
  return redirect_displacements(mesh.V, invalid_displacement_vertices(mesh, unit_face_normals, layers, layer_points),
                                directions, layers, layer_points);
}

// The Poisson re-solves' ordering: AMD below this many unknowns (one layer), METIS from it.
constexpr Eigen::Index kMetisFromUnknowns = 250000;

class OffsetResolver {
 public:
  // radii: the height ceiling of the requested heights (spec §10, core/shell/height_ceiling.h).
  OffsetResolver(const TriMesh& mesh, const ShellOptions& options, int threads, Eigen::VectorXd radii)
      : mesh_(mesh), options_(options), threads_(threads), radii_(std::move(radii)) {}

  // The Poisson re-solves hold each vertex lowered to phi_i < 1 near V_i + phi_i (full_i - V_i)
  // in every layer (PreventionOptions::hold; full: the layer points of the full-height solve).
  void hold_lowered_vertices(double weight, MatrixX3d full) {
    hold_ = weight;
    full_ = std::move(full);
  }

  // Layer points (k n x 3, row (l - 1) n + i) for the fractions phi of the requested heights
  // (absolute heights h); clamped: the points moved back onto the ceiling.
  Status solve(const Eigen::VectorXd& h, const Eigen::VectorXd& phi, MatrixX3d& layer_points, int& clamped) {
    clamped = 0;
    if (options_.method == OffsetMethod::Poisson) return solve_poisson(h, phi, layer_points, clamped);
    ShellOptions o = options_;
    o.prevent_intersections = false;
    o.vertex_height = h;
    o.height_is_fraction = false;
    ShellResult r = build_shell(mesh_, o);
    if (!r.status.ok()) return r.status;
    const Eigen::Index n = mesh_.num_vertices();
    layer_points = r.shell.X.bottomRows(r.shell.X.rows() - n);
    clamped = r.ceiling_clamped;
    return Status::Success();
  }

 private:
  Status solve_poisson(const Eigen::VectorXd& h, const Eigen::VectorXd& phi, MatrixX3d& layer_points, int& clamped) {
    ShellSystem sys;
    Status st = assemble_shell_laplacian(mesh_, h, options_.layers, ShellLaplacianPart::EnergyUnknowns, sys,
                                         threads_);
    if (!st.ok()) return st;
    if (hold_ > 0) add_holds(phi, sys);
    if (!chol_.analyzed()) {
      // One layer below kMetisFromUnknowns: AMD, whose analysis is 4-6 times faster than METIS's
      // and whose factorizations are about as fast, so that METIS pays only after 23 of them at
      // 160k unknowns and never below (bench/bench_cholesky; after 5 at 640k). Layers keep
      // METIS (their factor is about 1.5 times sparser than AMD's).
      if (options_.layers == 1 && sys.M.rows() < kMetisFromUnknowns) chol_.set_ordering(SparseCholesky::Ordering::AMD);
      st = chol_.analyze(sys.M, SparseCholesky::Triangle::Upper);
      if (!st.ok()) return st;
    }
    st = chol_.factorize(sys.M, SparseCholesky::Triangle::Upper);
    if (!st.ok()) return st;
    Eigen::MatrixXd X;
    st = chol_.solve(Eigen::MatrixXd(sys.rhs), X);
    if (!st.ok()) return st;
    if (!X.allFinite()) return Status::Error(StatusCode::NumericalFailure, "the Poisson re-solve produced non-finite positions");
    layer_points = X;
    clamped = clamp_to_ceiling(mesh_.V, layer_points, radii_);
    pin_layer_points(mesh_.V, options_.pinned, options_.layers, layer_points);  // spec §10
    return Status::Success();
  }

  // E + sum hold L_cc |X_c - target_c|^2 over the unknowns c = (l - 1) n + i of lowered vertices:
  // L_cc += hold L_cc, rhs_c += hold L_cc target_c. The diagonal is the last entry of its column
  // (the upper triangle, rows ascending: core/shell/tet_laplacian.h).
  void add_holds(const Eigen::VectorXd& phi, ShellSystem& sys) const {
    const Eigen::Index n = mesh_.num_vertices();
    for (int l = 1; l <= options_.layers; ++l)
      for (Eigen::Index i = 0; i < n; ++i) {
        if (!(phi[i] < 1)) continue;
        const Eigen::Index c = (l - 1) * n + i;
        const auto diagonal = sys.M.outerIndexPtr()[c + 1] - 1;
        const double spring = hold_ * sys.M.valuePtr()[diagonal];
        sys.M.valuePtr()[diagonal] += spring;
        sys.rhs.row(c) += spring * (mesh_.V.row(i) + phi[i] * (full_.row(c) - mesh_.V.row(i)));
      }
  }

  const TriMesh& mesh_;
  ShellOptions options_;
  int threads_;
  SparseCholesky chol_;
  Eigen::VectorXd radii_;
  double hold_ = 0;
  MatrixX3d full_;
};

int first_offending_face(const ShellIntersections& det) {
  for (size_t l = 1; l < det.offending_faces.size(); ++l)
    if (!det.offending_faces[l].empty()) return det.offending_faces[l].front();
  return -1;
}

}  // namespace

PreventionResult generate_valid_shell(const TriMesh& mesh, const ShellOptions& options, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const PreventionOptions& prevention = options.prevention;
  PreventionResult out;
  const ScopedBlasThreads solver_threads(prevention.blas_threads);
  ShellOptions base_options = options;
  base_options.prevent_intersections = false;

  // Iteration 0: the full height, through the ordinary path (resolves the heights, checks the mesh).
  out.result = build_shell(mesh, base_options, progress.sub(0.0, 0.2));
  out.iterations = 1;
  if (!out.result.status.ok()) {
    out.seconds = seconds_since(t0);
    out.stop_reason = "offset failed";
    return out;
  }
  const int detect_threads = prevention.threads > 0 ? prevention.threads : 2;
  const int n = mesh.num_vertices();
  const Eigen::VectorXd requested = out.result.vertex_height;
  const double requested_global = out.result.height;
  Shell probe = out.result.shell;  // the shell tested; its X changes per iteration
  // Vertices no height can fix are redirected along valid directions first (see above).
  const MatrixX3d unit_normals = face_normals(mesh);
  const ExtrusionDirections directions = extrusion_directions(mesh);
  bool unpinned = false;  // spec §10: pinned vertices (options.pinned) have no direction by definition
  for (int i : directions.infeasible) unpinned = unpinned || !(i < static_cast<int>(options.pinned.size()) && options.pinned[i]);
  if (unpinned) {  // reported, not looped on (spec §5)
    out.result.status = directions.status;
    out.result.shell = Shell{};
    out.seconds = seconds_since(t0);
    out.stop_reason = "no valid direction";
    return out;
  }
  const int k = base_options.layers;
  {
    MatrixX3d layer_points = probe.X.bottomRows(probe.X.rows() - n);
    out.redirected_vertices = redirect_invalid_displacements(mesh, unit_normals, directions, k, layer_points);
    probe.X.bottomRows(probe.X.rows() - n) = layer_points;
  }
  // Candidate pairs kept over the rounds (spec §5) once the points settle; while the lowering moves
  // many faces far each round, a tight search per round costs less (DetectionCache::lazy_share).
  DetectionCache cache;
  cache.lazy_share = 1.0 / 8;
  auto phase = SteadyClock::now();
  out.initial = detect_shell_intersections(probe, cache, detect_threads);
  out.detect_seconds += seconds_since(phase);
  if (!out.initial.status.ok()) {
    out.result.status = out.initial.status;
    out.seconds = seconds_since(t0);
    out.stop_reason = "detection failed";
    return out;
  }
  Eigen::VectorXd phi = Eigen::VectorXd::Ones(n);
  if (out.initial.valid()) {
    out.result.shell.X = probe.X;  // with any redirected vertex
    out.final_check = out.initial;
    out.achieved = summarize_achieved_height(mesh, requested, phi);
    out.first_valid_iteration = out.iterations;
    out.first_valid_mean_fraction = out.achieved.mean_fraction;
    out.seconds = seconds_since(t0);
    out.stop_reason = "valid at full height";
    return out;
  }

  // Per-vertex brackets of the height fraction (core/generation/prevention_brackets.h).
  PreventionBrackets brackets(n);
  bool have_valid = false;
  long long valid_units = 0;  // fraction_units of valid_phi
  Eigen::VectorXd valid_phi;
  MatrixX3d valid_points;
  ShellIntersections valid_det;  // the findings at valid_points (none)
  int clamped = out.result.ceiling_clamped, valid_clamped = 0;  // points the last / the valid solve clamped
  OffsetResolver resolver(mesh, base_options, prevention.threads,
                          ceiling_radii(requested, k, base_options.max_height_ratio));
  if (prevention.hold > 0) resolver.hold_lowered_vertices(prevention.hold, probe.X.bottomRows(probe.X.rows() - n));
  ShellIntersections det = out.initial;
  out.stop_reason = "converged";

  for (;;) {
    // Update the brackets from the last solve (phi, det) and choose the next phi.
    if (det.valid()) {
      // The raising's stop rule: a valid round that gained too little ends the loop (it is kept).
      const long long units = fraction_units(phi);
      const bool stalled = have_valid && raise_has_stalled(valid_units, units, n, prevention);
      if (!have_valid) {
        out.first_valid_iteration = out.iterations;
        out.first_valid_mean_fraction = phi.mean();  // as AchievedHeight::mean_fraction
      }
      have_valid = true;
      valid_units = units;
      valid_phi = phi;
      valid_points = probe.X.bottomRows(probe.X.rows() - n);
      record_valid_fractions(phi, brackets);
      valid_det = det;
      valid_clamped = clamped;
      if (stalled) break;
    } else {
      // The vertices around the findings take the blame (a wider ring once a trial raised them
      // from a valid level); findings away from any vertex still above its valid level (the
      // solve couples vertices): the raised ones within up to blame_reach more rings, else every one.
      bool any = blame_in_growing_rings(have_valid, prevention, [&](int r) {
        return blame_offending_vertices(offending_vertices(mesh, det, r), phi, brackets);
      });
      if (!any) any = blame_raised_vertices(phi, brackets) > 0;
      if (!any) {
        const int f = first_offending_face(det);
        out.result.status = Status::Error(StatusCode::InvalidMesh,
                                          "the shell stays invalid where no vertex can be lowered further (face " +
                                              std::to_string(f) + ")")
                                .at_face(f);
        out.stop_reason = "cannot move";
        break;
      }
    }
    // Next proposal (core/generation/prevention_brackets.h): after a valid round bisect every open
    // bracket, a vertex blamed in the last round returns to its valid level, and where nothing
    // valid is known yet the blamed vertices halve.
    const FractionStep step = next_fractions(brackets, prevention, base_options.pinned, det.valid(), phi);
    const bool moved = step.moved, stuck = step.stuck_vertex >= 0;
    const int stuck_vertex = step.stuck_vertex;
    if (stuck) {
      out.result.status = Status::Error(StatusCode::InvalidMesh,
                                        "the shell is still invalid at " + std::to_string(prevention.min_fraction) +
                                            " of the height around base vertex " + std::to_string(stuck_vertex) +
                                            " (the base surface may touch itself there)")
                              .at_vertex(stuck_vertex);
      out.stop_reason = "cannot move";
      break;
    }
    if (!moved && det.valid()) break;  // every bracket closed: converged
    if (!moved) {
      // Invalid and nothing to change: fall back to the last valid state.
      out.stop_reason = "cannot move";
      if (!have_valid)
        out.result.status = Status::Error(StatusCode::InvalidMesh, "no valid shell could be reached");
      break;
    }
    if (out.iterations >= prevention.max_iterations) {
      out.stop_reason = "iteration limit";
      break;
    }
    if (prevention.max_seconds > 0 && seconds_since(t0) > prevention.max_seconds) {
      out.stop_reason = "time limit";
      break;
    }
    if (progress.should_abort()) {
      out.result.status = Status::Error(StatusCode::Aborted, "aborted");
      out.stop_reason = "aborted";
      break;
    }
    progress(0.2 + 0.7 * std::min(1.0, double(out.iterations) / prevention.max_iterations),
             "preventing intersections");
    MatrixX3d layer_points;
    phase = SteadyClock::now();
    Status st = resolver.solve(requested.cwiseProduct(phi), phi, layer_points, clamped);
    out.solve_seconds += seconds_since(phase);
    ++out.iterations;
    if (!st.ok()) {
      out.result.status = st;
      out.stop_reason = "offset failed";
      break;
    }
    out.redirected_vertices =
        std::max(out.redirected_vertices, redirect_invalid_displacements(mesh, unit_normals, directions, k, layer_points));
    probe.X.bottomRows(probe.X.rows() - n) = layer_points;
    phase = SteadyClock::now();
    det = detect_shell_intersections(probe, cache, detect_threads);
    out.detect_seconds += seconds_since(phase);
    if (!det.status.ok()) {
      out.result.status = det.status;
      out.stop_reason = "detection failed";
      break;
    }
  }

  if (!out.result.status.ok() && out.result.status.code == StatusCode::Aborted) {
    out.seconds = seconds_since(t0);
    return out;
  }
  if (!have_valid) {
    if (out.result.status.ok())
      out.result.status = Status::Error(StatusCode::InvalidMesh, "no valid shell within the limits (" +
                                                                     out.stop_reason + ")");
    out.result.shell = Shell{};
    out.final_check = det;
    out.seconds = seconds_since(t0);
    return out;
  }
  // The stuck / limit cases still return the last valid shell, with the reason reported.
  if (out.stop_reason == "cannot move" && have_valid) out.result.status = Status::Success();

  // The final shell: texture corners for the achieved heights, points exactly the validated ones
  // (build_shell_at takes them as they are: they were pinned and redirected before detection).
  progress(0.9, "building the valid shell");
  ShellOptions final_options = base_options;
  final_options.vertex_height = requested.cwiseProduct(valid_phi);
  final_options.height_is_fraction = false;
  ShellResult final_result = build_shell_at(mesh, final_options, valid_points);
  if (!final_result.status.ok()) {
    out.result = final_result;
    out.seconds = seconds_since(t0);
    return out;
  }
  final_result.shell.height = requested_global;
  final_result.height = requested_global;
  final_result.vertex_height = requested.cwiseProduct(valid_phi);
  final_result.requested_vertex_height = requested;
  const OffsetPerHeight oh = offset_per_height(final_result.shell, requested);
  final_result.max_offset_over_h = oh.max;
  final_result.mean_offset_over_h = oh.mean;
  final_result.time.assemble = out.result.time.assemble;  // the phases of the full-height solve
  final_result.time.factor = out.result.time.factor;
  final_result.time.solve = out.result.time.solve;
  final_result.ceiling_clamped = valid_clamped;
  final_result.time.total = seconds_since(t0);
  out.result = std::move(final_result);
  out.final_check = std::move(valid_det);  // the same points and tets were detected valid
  out.achieved = summarize_achieved_height(mesh, requested, valid_phi);
  out.seconds = seconds_since(t0);
  progress(1.0, "done");
  return out;
}

}  // namespace shellmaps
