#include "core/offset/distance_gradient_offset.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "core/geometry/closest_point.h"
#include "core/offset/normal_offset.h"
#include "core/geometry/regularized_distance.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {

namespace {

struct VertexFlow {
  int steps = 0;
  bool converged = true;
  double reached = 1.0;  // d(last point) / h_i
};

// Mean length of the edges at each vertex (each undirected interior edge counted from both
// faces, which weights all edges alike on a closed manifold).
Eigen::VectorXd mean_edge_length(const TriMesh& mesh) {
  const int n = mesh.num_vertices();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n), count = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) {
      const int a = mesh.F(f, j), b = mesh.F(f, (j + 1) % 3);
      const double len = (mesh.V.row(a) - mesh.V.row(b)).norm();
      sum[a] += len;
      sum[b] += len;
      count[a] += 1;
      count[b] += 1;
    }
  for (int i = 0; i < n; ++i) sum[i] = count[i] > 0 ? sum[i] / count[i] : 0.0;
  return sum;
}

}  // namespace

Status distance_gradient_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, MatrixX3d& layer_points,
                                const Progress& progress, DistanceGradientReport* report, int threads) {
  Status st = check_offset_heights(mesh, h, layers);
  if (!st.ok()) return st;
  const int n = mesh.num_vertices(), k = layers;
  MatrixX3d N;
  st = offset_normals(mesh, N);
  if (!st.ok()) return st;
  progress(0.0, "distance-gradient: spatial index");
  const ClosestPointQuery query(mesh.V, mesh.F);
  const Eigen::VectorXd edge = mean_edge_length(mesh);

  layer_points.resize(static_cast<Eigen::Index>(k) * n, 3);
  std::vector<VertexFlow> flow(static_cast<size_t>(n));
  const int max_steps = 256 + 64 * k;

  // Spec §4, read as Peng, Kristjansson and Zorin 2004 do: the flow follows the regularized
  // distance phi = G_sigma * d^2 (core/geometry/regularized_distance.h), sigma = h / 2 (h: the mean
  // height), whose flow lines do not meet on the medial sheet. Within sigma of S the
  // direction blends in from grad d itself (phi's minimum sits a little off S where S is
  // curved), and it never descends: its component along grad d is kept >= 0.1.
  const double mean_h = h.mean(), max_h = h.maxCoeff();
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff().transpose(), hi = mesh.V.colwise().maxCoeff().transpose();
  const RegularizedDistance field(query, lo, hi, max_h, 0.5 * mean_h, mean_h / 3.0, 64, threads);
  const double sigma = field.sigma(), cell = field.cell();
  progress(0.2, "distance-gradient: flow");
  auto direction = [&](const Eigen::Vector3d& x, const ClosestPointQuery::Hit& at, const Eigen::Vector3d& Ni) {
    const double d = std::sqrt(at.squared_distance);
    const Eigen::Vector3d gd = d > 0.0 ? Eigen::Vector3d((x - at.point) / d) : Ni;
    const Eigen::Vector3d gp = field.gradient(x);
    if (gp.squaredNorm() == 0.0) return gd;
    const double s = std::min(1.0, d / sigma), w = s * s * (3.0 - 2.0 * s);  // smoothstep
    Eigen::Vector3d u = (1.0 - w) * gd + w * gp.normalized();
    const double up = u.dot(gd);
    if (up < 0.1) u += (0.1 - up) * gd;
    return Eigen::Vector3d(u.normalized());
  };
  auto flow_vertex = [&](int i) {
    VertexFlow& out = flow[static_cast<size_t>(i)];
    const Eigen::Vector3d Ni = N.row(i).transpose();
    const double hi_ = h[i], li = edge[i], tol = 1e-10 * hi_;
    const double eps = 1e-3 * std::min(hi_ / k, li > 0 ? li : hi_);
    Eigen::Vector3d x = mesh.V.row(i).transpose() + eps * Ni;
    ClosestPointQuery::Hit hit = query.closest(x);
    double d = std::sqrt(hit.squared_distance);
    int steps = 0;
    for (int l = 1; l <= k; ++l) {
      const double target = hi_ * l / k;
      while (target - d > tol && steps < max_steps) {
        // A midpoint (RK2) step of at most half a cell of the field, at least the rest
        // of the way when grad d and the flow agree.
        const double s = std::min(0.5 * cell, std::max(target - d, 1e-3 * hi_));
        const Eigen::Vector3d u0 = direction(x, hit, Ni);
        const Eigen::Vector3d mid = x + 0.5 * s * u0;
        const Eigen::Vector3d u1 = direction(mid, query.closest(mid), u0);
        Eigen::Vector3d next = x + s * u1;
        ClosestPointQuery::Hit next_hit = query.closest(next);
        double next_d = std::sqrt(next_hit.squared_distance);
        if (next_d > target) {
          // The layer lies within this step: regula falsi (Illinois) on the segment for
          // d = target (d is 1-Lipschitz along it, so this converges fast).
          double a = 0.0, fa = d - target, b = 1.0, fb = next_d - target;
          int side = 0;
          for (int it = 0; it < 60 && std::abs(fb) > tol; ++it) {
            const double c = (fa * b - fb * a) / (fa - fb);
            const Eigen::Vector3d pc = x + c * s * u1;
            const ClosestPointQuery::Hit hc = query.closest(pc);
            const double fc = std::sqrt(hc.squared_distance) - target;
            if ((fc > 0) == (fb > 0)) {
              b = c, fb = fc, next = pc, next_hit = hc;
              if (side == -1) fa *= 0.5;
              side = -1;
            } else {
              a = c, fa = fc;
              if (side == 1) fb *= 0.5;
              side = 1;
              if (std::abs(fc) <= tol) b = c, fb = fc, next = pc, next_hit = hc;
            }
          }
          next_d = std::sqrt(next_hit.squared_distance);
        }
        x = next;
        hit = next_hit;
        d = next_d;
        ++steps;
      }
      if (std::abs(target - d) > tol && target - d > tol) out.converged = false;
      layer_points.row(static_cast<Eigen::Index>(l - 1) * n + i) = x.transpose();
    }
    out.steps = steps;
    out.reached = d / hi_;
  };

  // Vertices in blocks handed out by an atomic counter; results do not depend on the order.
  // Only the calling thread reports progress and polls the abort flag (core/base/progress.h).
  const int block = 256;
  const int blocks = (n + block - 1) / block;
  int nt = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  nt = std::max(1, std::min(nt, blocks));
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> stop{false};
  auto worker = [&](bool main_thread) {
    for (;;) {
      if (stop.load(std::memory_order_relaxed)) return;
      const int b = next.fetch_add(1, std::memory_order_relaxed);
      if (b >= blocks) return;
      const int end = std::min(n, (b + 1) * block);
      for (int i = b * block; i < end; ++i) flow_vertex(i);
      const int finished = done.fetch_add(1, std::memory_order_relaxed) + 1;
      if (main_thread) {
        if (progress.should_abort()) stop.store(true);
        progress(std::min(1.0, 0.2 + 0.8 * finished / blocks), "distance-gradient: flow");
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < nt; ++t) pool.emplace_back(worker, false);
  worker(true);
  for (auto& th : pool) th.join();
  if (stop.load() || progress.should_abort()) {
    layer_points.resize(0, 3);
    return Status::Error(StatusCode::Aborted, "distance-gradient offset aborted");
  }

  if (report) {
    *report = DistanceGradientReport();
    for (const VertexFlow& f : flow) {
      report->max_steps = std::max(report->max_steps, f.steps);
      report->total_steps += f.steps;
      report->unconverged += f.converged ? 0 : 1;
      report->min_reached = std::min(report->min_reached, f.reached);
    }
    report->sigma = sigma;
    report->cell = cell;
  }
  progress(1.0, "distance-gradient: done");
  return Status::Success();
}

}  // namespace shellmaps
