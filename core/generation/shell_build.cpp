// One offset of the base mesh and its tet shell (spec §2-§4, §10 ceiling).
#include "core/generation/shell_build.h"

#include <chrono>
#include <cmath>
#include <string>

#include "core/generation/achieved_height.h"
#include "core/mesh/mesh_checks.h"
#include "core/offset/barrier/barrier_offset.h"
#include "core/offset/distance_gradient_offset.h"
#include "core/offset/normal_offset.h"
#include "core/offset/poisson_offset.h"
#include "core/shell/height_ceiling.h"
#include "core/shell/pinned_corners.h"
#include "core/shell/prism_split.h"
#include "core/texture/texture_space.h"
#include "core/base/stopwatch.h"

namespace shellmaps {

namespace {

double bbox_diagonal(const TriMesh& mesh) {
  if (mesh.V.rows() == 0) return 0.0;
  return (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
}

// Absolute heights h_i (spec §1): the per-vertex field when given, else the global height;
// both absolute or fractions of the bounding-box diagonal. `global` gets the global height
// used: options.height, or the mean of the field when a field is given.
Status resolve_heights(const TriMesh& mesh, const ShellOptions& o, Eigen::VectorXd& h, double& global) {
  const int n = mesh.num_vertices();
  const double scale = o.height_is_fraction ? bbox_diagonal(mesh) : 1.0;
  if (o.vertex_height.size() > 0) {
    if (o.vertex_height.size() != n)
      return Status::Error(StatusCode::InvalidArgument, "the per-vertex height field has " +
                                                            std::to_string(o.vertex_height.size()) +
                                                            " values for " + std::to_string(n) + " vertices");
    for (int i = 0; i < n; ++i) {
      const double v = o.vertex_height[i];
      if (!std::isfinite(v) || !(v > 0))
        return Status::Error(StatusCode::InvalidArgument, "height " + std::to_string(v) + " at vertex " +
                                                              std::to_string(i) + " must be finite and > 0")
            .at_vertex(i);
    }
    h = o.vertex_height * scale;
    global = h.mean();
  } else {
    if (!std::isfinite(o.height) || !(o.height > 0))
      return Status::Error(StatusCode::InvalidArgument,
                           "height " + std::to_string(o.height) + " must be finite and > 0");
    global = o.height * scale;
    h = Eigen::VectorXd::Constant(n, global);
  }
  if (!std::isfinite(global) || !(global > 0))
    return Status::Error(StatusCode::InvalidArgument, "the absolute height is not positive (bounding-box diagonal " +
                                                          std::to_string(scale) + ")");
  return Status::Success();
}

// build_shell, or build_shell_at when `given` is not null, or the barrier from `barrier_start`.
ShellResult build(const TriMesh& mesh, const ShellOptions& options, const MatrixX3d* given, const MatrixX3d* barrier_start,
                  const Progress& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  ShellResult res;
  if (options.layers < 1) {
    res.status = Status::Error(StatusCode::InvalidArgument,
                               "layers must be >= 1 (got " + std::to_string(options.layers) + ")");
    return res;
  }
  res.status = validate_for_shell(mesh);
  if (!res.status.ok()) return res;
  Eigen::VectorXd h;
  double height = 0;
  res.status = resolve_heights(mesh, options, h, height);
  if (!res.status.ok()) return res;
  if (options.texture == TextureSpaceKind::UV && !mesh.has_uv()) {
    res.status = Status::Error(StatusCode::InvalidArgument, "texture space 'uv' needs per-corner texture coordinates");
    return res;
  }
  const int n = mesh.num_vertices(), nf = mesh.num_faces(), k = options.layers;

  // The offset layers 1..k (k n x 3, row (l - 1) n + i).
  MatrixX3d layer_points;
  Eigen::VectorXd barrier_target;  // method Barrier: final target height / requested per vertex
  const Progress solve_progress = progress.sub(0.0, 0.85);
  if (given && given->rows() != static_cast<Eigen::Index>(k) * n) {
    res.status = Status::Error(StatusCode::InvalidArgument, "the shell has " + std::to_string(given->rows()) +
                                                                " offset points for " + std::to_string(k * n));
    return res;
  }
  if (given) layer_points = *given;
  else switch (options.method) {
    case OffsetMethod::Poisson:
    case OffsetMethod::PoissonLsq: {
      PoissonOffsetResult p = poisson_offset(
          mesh, h, k, options.method == OffsetMethod::Poisson ? PoissonReading::Energy : PoissonReading::PaperLsq,
          solve_progress);
      res.status = p.status;
      res.time.assemble = p.time.assemble;
      res.time.factor = p.time.factor;
      res.time.solve = p.time.solve;
      layer_points = std::move(p.layer_points);
      break;
    }
    case OffsetMethod::Normal: {
      const auto t0 = std::chrono::steady_clock::now();
      res.status = normal_offset(mesh, h, k, layer_points);
      res.time.solve = seconds_since(t0);
      break;
    }
    case OffsetMethod::DistanceGradient: {
      const auto t0 = std::chrono::steady_clock::now();
      res.status = distance_gradient_offset(mesh, h, k, layer_points, solve_progress);
      res.time.solve = seconds_since(t0);
      break;
    }
    case OffsetMethod::Barrier: {  // certified valid by its own exact detection
      Eigen::VectorXd hb = h;  // spec §10: height 0 pins a vertex in the descent
      for (size_t i = 0; i < options.pinned.size() && i < static_cast<size_t>(n); ++i)
        if (options.pinned[i]) hb[static_cast<Eigen::Index>(i)] = 0;
      BarrierResult b = barrier_start
                            ? barrier_offset_from(mesh, hb, k, options.max_height_ratio, *barrier_start,
                                                  options.barrier, solve_progress)
                            : barrier_offset(mesh, hb, k, options.max_height_ratio, options.barrier, solve_progress);
      res.status = b.status;
      res.time.assemble = b.seconds_start;
      res.time.factor = b.seconds_factor;
      res.time.solve = b.seconds_descent + b.seconds_detect;
      res.iterations = b.iterations;
      res.energy_start = b.energy_start;
      res.energy_end = b.energy_end;
      res.prevention_iterations = b.rounds;
      res.prevention_stop = b.stop_reason;
      res.barrier_from_poisson = b.started_from_given;
      barrier_target = std::move(b.target_fraction);
      layer_points = std::move(b.layer_points);
      break;
    }
  }
  if (!res.status.ok()) return res;
  pin_layer_points(mesh.V, options.pinned, k, layer_points);  // spec §10
  if (!(options.max_height_ratio >= 1)) {
    res.status = Status::Error(StatusCode::InvalidArgument, "the maximum height ratio must be >= 1 (got " +
                                                                std::to_string(options.max_height_ratio) + ")");
    return res;
  }
  if (progress.should_abort()) {
    res.status = Status::Error(StatusCode::Aborted, "aborted");
    return res;
  }
  progress(0.85, "building the tet shell");

  // The shell (core/shell/shell.h): points layer-major, tets 3 (l F + f) + j by the spec §2 split.
  Shell& s = res.shell;
  s.base_vertices = n;
  s.base_faces = nf;
  s.layers = k;
  s.height = height;
  s.X.resize(static_cast<Eigen::Index>(k + 1) * n, 3);
  s.X.topRows(n) = mesh.V;
  // Spec §10: the Poisson readings are clamped to the ceiling (normal offsets lie on it, the
  // barrier holds it in its descent); the distance-gradient baseline (Peng et al.) is kept as
  // published, its offsets may exceed h where the flow curves (max_offset_over_h reports it).
  if (!given && (options.method == OffsetMethod::Poisson || options.method == OffsetMethod::PoissonLsq))
    res.ceiling_clamped = clamp_to_ceiling(mesh.V, layer_points, ceiling_radii(h, k, options.max_height_ratio));
  s.X.bottomRows(static_cast<Eigen::Index>(k) * n) = layer_points;
  s.T = split_prisms(mesh.F, n, k, &s.prism_id, &s.layer);
  TextureCorners tc;
  Eigen::VectorXd texture_h = h;  // spec §10: pinned texture corners collapse too
  for (size_t i = 0; i < options.pinned.size() && i < static_cast<size_t>(n); ++i)
    if (options.pinned[i]) texture_h[static_cast<Eigen::Index>(i)] = 0;
  res.status = texture_corners(mesh, texture_h, height, k, options.texture, s.T, s.prism_id, tc);
  if (options.texture != TextureSpaceKind::Intrinsic) collapse_pinned_texture(options.pinned, n, s.T, tc.corners);
  if (!res.status.ok()) {
    res.shell = Shell{};
    return res;
  }
  s.texture_corners = std::move(tc.corners);
  s.texture_orientation = std::move(tc.orientation);
  res.height = height;
  res.vertex_height = h;
  res.requested_vertex_height = h;
  const OffsetPerHeight oh = offset_per_height(s, h);
  res.max_offset_over_h = oh.max;
  res.mean_offset_over_h = oh.mean;
  if (barrier_target.size() == n) {  // the heights its energy was certified at (spec §5 fields)
    const AchievedHeight a = summarize_achieved_height(mesh, h, barrier_target);
    res.achieved_vertex_height = a.vertex;
    res.achieved_face_height = a.face;
    res.min_achieved_height_fraction = a.min_fraction;
  }
  res.time.total = seconds_since(t_start);
  progress(1.0, "done");
  return res;
}

}  // namespace

ShellResult build_shell(const TriMesh& mesh, const ShellOptions& options, const Progress& progress) {
  return build(mesh, options, nullptr, nullptr, progress);
}

ShellResult build_shell_at(const TriMesh& mesh, const ShellOptions& options, const MatrixX3d& layer_points,
                           const Progress& progress) {
  return build(mesh, options, &layer_points, nullptr, progress);
}

ShellResult build_barrier_shell_from(const TriMesh& mesh, const ShellOptions& options, const MatrixX3d& valid_start,
                                     const Progress& progress) {
  ShellOptions o = options;
  o.method = OffsetMethod::Barrier;
  return build(mesh, o, nullptr, &valid_start, progress);
}

}  // namespace shellmaps
