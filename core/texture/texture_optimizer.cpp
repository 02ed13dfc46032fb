// The texture-space optimizer's driver (spec §7): checks, texture vertices
// (core/texture/texture_vertices.h), passes over them worst first, and per random direction a
// golden-section line search on the incrementally kept L2n (core/texture/incremental_stretch.h).
#include "core/texture/texture_optimizer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/base/stopwatch.h"
#include "core/texture/incremental_stretch.h"
#include "core/texture/texture_vertices.h"

namespace shellmaps {

namespace {

constexpr double kPi = 3.14159265358979323846;

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Status check_options_and_shell(const Shell& shell, const TextureOptimizerOptions& options) {
  const int nt = shell.num_tets(), n = shell.base_vertices, k = shell.layers, F = shell.base_faces;
  if (options.iterations < 0 || options.directions < 1 || options.line_search_steps < 1 || !(options.radius > 0))
    return Status::Error(StatusCode::InvalidArgument,
                         "texture optimizer: iterations >= 0, directions >= 1, line_search_steps >= 1 and "
                         "radius > 0 are required");
  if (nt == 0 || shell.texture_corners.rows() != nt)
    return Status::Error(StatusCode::InvalidArgument, "texture optimizer: the shell has no texture corners");
  if (n <= 0 || k < 1 || F <= 0 || shell.num_points() != (k + 1) * n)
    return Status::Error(StatusCode::InvalidArgument,
                         "texture optimizer: the shell's base vertex/face/layer counts do not match its points");
  return Status::Success();
}

// Golden-section (bisection) line search on [0, tmax] for the lowest global L2n of moving
// `corners` from (u0, v0) along (du, dv); returns the best step (0: none better than f_cur).
double line_search(IncrementalStretch& sums, const std::vector<TetCorner>& corners, double u0, double v0, double du,
                   double dv, double tmax, int steps, double f_cur, double& best) {
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  best = f_cur;
  double best_t = 0;
  auto probe = [&](double s) {
    const double f = sums.evaluate(corners, u0 + s * du, v0 + s * dv);
    if (f < best) {
      best = f;
      best_t = s;
    }
    return f;
  };
  double a = 0, b = tmax;
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double f1 = probe(x1), f2 = probe(x2);
  for (int s = 2; s < steps; ++s) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - phi * (b - a);
      f1 = probe(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + phi * (b - a);
      f2 = probe(x2);
    }
  }
  return best_t;
}

}  // namespace

TextureOptimizerResult optimize_texture_space(const Shell& shell, const TextureOptimizerOptions& options,
                                              const Progress& progress) {
  const auto t0 = SteadyClock::now();
  TextureOptimizerResult res;
  res.status = check_options_and_shell(shell, options);
  if (!res.status.ok()) return res;
  const int nt = shell.num_tets();
  const Eigen::VectorXi orient =
      shell.texture_orientation.size() == nt ? shell.texture_orientation : Eigen::VectorXi::Ones(nt);
  MatrixX12d TC = shell.texture_corners;
  res.before = global_stretch(shell);
  res.status = check_layered_texture(shell);
  if (!res.status.ok()) return res;

  TextureVertices tv = find_texture_vertices(shell, TC, options.all_layers, options.radius);
  res.charts = tv.charts;
  res.movable_vertices = static_cast<int>(tv.corners.size());
  res.fixed_boundary_vertices = tv.fixed_boundary;
  if (!tv.status.ok()) {
    res.status = tv.status;
    return res;
  }
  const int ng = res.movable_vertices;
  IncrementalStretch sums(shell, TC, orient);

  std::mt19937_64 rng(options.seed);
  std::vector<char> moved(ng, 0);
  std::vector<int> order(ng);
  std::vector<double> local(ng);
  long long visited = 0;
  const long long total_visits = static_cast<long long>(ng) * options.iterations;
  for (int it = 0; it < options.iterations && !res.aborted; ++it) {
    if (progress.should_abort()) {
      res.aborted = true;
      break;
    }
    // spec §7: sort the movable vertices by their local L2 stretch, decreasing.
    for (int gid = 0; gid < ng; ++gid) local[gid] = sums.local_l2(tv.corners[gid]);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return local[x] > local[y]; });
    for (int gid : order) {
      if ((++visited & 63) == 0) {
        if (progress.should_abort()) {
          res.aborted = true;
          break;
        }
        progress(total_visits > 0 ? static_cast<double>(visited) / total_visits : 1.0, "optimize texture");
      }
      const std::vector<TetCorner>& corners = tv.corners[gid];
      double f_cur = sums.l2n();
      for (int d = 0; d < options.directions; ++d) {
        const double ang = 2.0 * kPi * uniform01(rng);
        const double du = std::cos(ang), dv = std::sin(ang);
        const double u0 = tv.uv[gid][0], v0 = tv.uv[gid][1];
        // det P is affine in the moving corner: the texture tets stay uninverted on [0, tmax).
        const double tmax = sums.flip_free_bound(corners, u0, v0, du, dv, tv.radius[gid]);
        if (!(tmax > 0)) continue;
        double best = 0;
        const double best_t = line_search(sums, corners, u0, v0, du, dv, tmax, options.line_search_steps, f_cur, best);
        if (!(best_t > 0) || !(best < f_cur)) continue;
        // Accept: recompute the move's exact deltas, update sums, cached terms and corners.
        const double nu = u0 + best_t * du, nv = v0 + best_t * dv;
        const double f_new = sums.evaluate(corners, nu, nv);
        if (!(f_new < f_cur)) continue;
        sums.accept(corners, nu, nv);
        tv.uv[gid] = {nu, nv};
        moved[gid] = 1;
        ++res.accepted_moves;
        f_cur = f_new;
        if (options.record_moves) res.accepted_l2n.push_back(f_new);
      }
    }
    if (res.aborted) break;
    sums.recompute();  // exact sums from scratch (removes incremental rounding drift)
    res.l2n_per_iteration.push_back(sums.l2n());
    res.iterations = it + 1;
  }
  res.moved_vertices = static_cast<int>(std::count(moved.begin(), moved.end(), 1));
  Shell out = shell;
  out.texture_corners = TC;
  res.after = global_stretch(out);
  res.texture_corners = std::move(TC);
  if (res.aborted) res.status = Status::Error(StatusCode::Aborted, "texture optimizer: aborted");
  progress(1.0, "optimize texture");
  res.time_s = seconds_since(t0);
  return res;
}

}  // namespace shellmaps
