#include "core/distance_gradient_offset.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "core/closest_point.h"
#include "core/normal_offset.h"
#include "core/vertex_normals.h"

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
  const MatrixX3d N = angle_weighted_normals(mesh);
  for (int i = 0; i < n; ++i) {
    if (N.row(i).squaredNorm() == 0.0)
      return Status::Error(StatusCode::InvalidMesh,
                           "vertex " + std::to_string(i) + " has no normal (no face uses it, or its faces cancel)")
          .at_vertex(i);
  }
  progress(0.0, "distance-gradient: spatial index");
  const ClosestPointQuery query(mesh.V, mesh.F);
  const Eigen::VectorXd edge = mean_edge_length(mesh);
  progress(0.1, "distance-gradient: flow");

  layer_points.resize(static_cast<Eigen::Index>(k) * n, 3);
  std::vector<VertexFlow> flow(static_cast<size_t>(n));
  const int max_steps = 64 + 16 * k;

  // Spec §4 (Peng et al. 2004): explicit steps along grad d from v_i + eps N_i.
  auto flow_vertex = [&](int i) {
    VertexFlow& out = flow[static_cast<size_t>(i)];
    const Eigen::Vector3d Ni = N.row(i).transpose();
    const double hi = h[i], li = edge[i], tol = 1e-10 * hi;
    const double eps = 1e-3 * std::min(hi / k, li > 0 ? li : hi);
    Eigen::Vector3d x = mesh.V.row(i).transpose() + eps * Ni;
    ClosestPointQuery::Hit hit = query.closest(x);
    double d = std::sqrt(hit.squared_distance);
    int steps = 0;
    for (int l = 1; l <= k; ++l) {
      const double target = hi * l / k;
      while (target - d > tol && steps < max_steps) {
        // grad d = (x - cp) / |x - cp|; where x sits on S (d = 0) the normal stands in.
        const Eigen::Vector3d g = d > 0.0 ? Eigen::Vector3d((x - hit.point) / d) : Ni;
        const double s = std::min(target - d, std::max(0.5 * li, 0.25 * d));
        Eigen::Vector3d next = x + s * g;
        ClosestPointQuery::Hit next_hit = query.closest(next);
        double next_d = std::sqrt(next_hit.squared_distance);
        // Away from the medial axis flow lines are straight (cp stays put, g is constant). A
        // jump of g means the step crossed the medial sheet between the part of S behind x
        // (plane through cp with normal g) and another part (plane through cp' with normal
        // g'). Walk to the crossing, where d + t = (x + t g - cp') . g', then spend the rest
        // of the step along the sheet, normalize(g + g'). This keeps the flow on the sheet
        // instead of zigzagging across it, and depends continuously on x.
        const Eigen::Vector3d g2 = next_d > 0.0 ? Eigen::Vector3d((next - next_hit.point) / next_d) : g;
        const double cos_turn = g.dot(g2);
        const Eigen::Vector3d along = g + g2;
        // Applied at every step: where g' = g the continuation is x + s g whatever t is, so the
        // result is continuous in x (no threshold decides between two rules).
        if (along.squaredNorm() > 1e-12) {
          const double t = cos_turn < 1.0
                               ? std::clamp(((x - next_hit.point).dot(g2) - d) / (1.0 - cos_turn), 0.0, s)
                               : s;
          next = x + t * g + (s - t) * along.normalized();
          next_hit = query.closest(next);
          next_d = std::sqrt(next_hit.squared_distance);
        }
        x = next;
        hit = next_hit;
        d = next_d;
        ++steps;
      }
      if (target - d > tol) out.converged = false;
      layer_points.row(static_cast<Eigen::Index>(l - 1) * n + i) = x.transpose();
    }
    out.steps = steps;
    out.reached = d / hi;
  };

  // Vertices in blocks handed out by an atomic counter; results do not depend on the order.
  // Only the calling thread reports progress and polls the abort flag (core/progress.h).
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
        progress(0.1 + 0.9 * finished / blocks, "distance-gradient: flow");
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
  }
  progress(1.0, "distance-gradient: done");
  return Status::Success();
}

}  // namespace shellmaps
