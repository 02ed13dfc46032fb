// Seam turns and cuts of a seamless atlas from a cross field (spec §10).
#include "core/texture/field_cones.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <queue>
#include <utility>

#include <Eigen/Dense>

#include "core/base/edge_key.h"
#include "core/texture/chart_segmentation.h"

namespace shellmaps {
namespace {

using C = std::complex<double>;
constexpr double kQuarter = M_PI / 2;

double wrap_quarter(double x) {
  x -= kQuarter * std::round(x / kQuarter);
  return x <= -kQuarter / 2 ? x + kQuarter : x;
}

C corner_uv(const TriMesh& m, int f, int v) {
  const int j = m.F(f, 0) == v ? 0 : m.F(f, 1) == v ? 1 : 2;
  return {m.UV(f, 2 * j), m.UV(f, 2 * j + 1)};
}

// The angle of the field's direction in face f's UVs (0 for a face whose map is degenerate).
double uv_field_angle(const TriMesh& m, const CrossField& field, int f) {
  const Eigen::Vector3d p0 = m.V.row(m.F(f, 0)), e1 = m.V.row(m.F(f, 1)).transpose() - p0,
                        e2 = m.V.row(m.F(f, 2)).transpose() - p0;
  const Eigen::Vector3d n = e1.cross(e2);
  if (!(n.norm() > 0)) return 0;
  const Eigen::Vector3d x = e1.normalized(), y = n.normalized().cross(x);
  Eigen::Matrix2d P, Q;
  P << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
  Q << m.UV(f, 2) - m.UV(f, 0), m.UV(f, 4) - m.UV(f, 0), m.UV(f, 3) - m.UV(f, 1), m.UV(f, 5) - m.UV(f, 1);
  const Eigen::Vector3d d = field.direction.row(f);
  const Eigen::Vector2d g = Q * P.inverse() * Eigen::Vector2d(d.dot(x), d.dot(y));
  return std::isfinite(g.x()) && std::isfinite(g.y()) && g.norm() > 0 ? std::atan2(g.y(), g.x()) : 0;
}

}  // namespace

std::vector<CrossField> cone_fields(const TriMesh& mesh, const std::vector<double>& smoothing_lengths) {
  std::vector<CrossField> out;
  for (double length : smoothing_lengths) {
    CrossField best;  // none yet: a length where both fields fail gives none
    best.status = Status::Error(StatusCode::NumericalFailure, "no cross field");
    for (bool curvature : {false, true}) {
      CrossFieldOptions o;
      o.align_to_curvature = curvature;
      o.smoothing_length = length;
      CrossField c = smoothest_cross_field(mesh, o);
      if (c.status.ok() && (!curvature || !best.status.ok() || c.singularities.size() < best.singularities.size()))
        best = std::move(c);
    }
    if (!best.status.ok()) continue;
    const bool repeats = std::any_of(out.begin(), out.end(), [&](const CrossField& c) {
      return c.singularities == best.singularities && c.index == best.index;
    });
    if (!repeats) out.push_back(std::move(best));
  }
  std::stable_sort(out.begin(), out.end(), [](const CrossField& a, const CrossField& b) {
    return a.singularities.size() < b.singularities.size();
  });
  return out;
}

FieldCones field_cones(const TriMesh& mesh, const Eigen::VectorXi& face_chart, int charts, const CrossField& field) {
  FieldCones r;
  const int m = mesh.num_faces(), n = mesh.num_vertices();
  const MatrixX3i across = face_adjacency(mesh);
  std::vector<double> g(static_cast<size_t>(m));
  for (int f = 0; f < m; ++f) g[static_cast<size_t>(f)] = uv_field_angle(mesh, field, f);
  // Seam edges (sides in different charts or apart in UV) and the vertices on seams or boundaries.
  auto seam = [&](int f, int j) {
    const int h = across(f, j);
    if (h < 0) return true;
    const int a = mesh.F(f, j), b = mesh.F(f, (j + 1) % 3);
    return face_chart[f] != face_chart[h] || corner_uv(mesh, f, a) != corner_uv(mesh, h, a) ||
           corner_uv(mesh, f, b) != corner_uv(mesh, h, b);
  };
  std::vector<char> stop(static_cast<size_t>(n), 0);
  std::vector<std::vector<std::pair<int, double>>> next(static_cast<size_t>(n));  // along edges inside charts
  for (int f = 0; f < m; ++f)
    for (int j = 0; j < 3; ++j) {
      const int a = mesh.F(f, j), b = mesh.F(f, (j + 1) % 3);
      if (seam(f, j)) {
        stop[static_cast<size_t>(a)] = stop[static_cast<size_t>(b)] = 1;
      } else if (a < b) {
        const double len = (mesh.V.row(a) - mesh.V.row(b)).norm();
        next[static_cast<size_t>(a)].push_back({b, len});
        next[static_cast<size_t>(b)].push_back({a, len});
      }
    }
  // Vertices inside a chart where the carried field turns: each cut along the shortest path to a
  // seam, a boundary or an earlier cut (Dijkstra).
  std::vector<double> turn(static_cast<size_t>(n), 0.0);
  for (int f = 0; f < m; ++f)
    for (int j = 0; j < 3; ++j) {
      const int h = across(f, (j + 2) % 3);  // crossed counterclockwise about F(f, j)
      if (h >= 0) turn[static_cast<size_t>(mesh.F(f, j))] += wrap_quarter(g[static_cast<size_t>(h)] - g[static_cast<size_t>(f)]);
    }
  std::vector<double> dist(static_cast<size_t>(n), INFINITY);
  std::vector<int> from(static_cast<size_t>(n), -1), touched;
  for (int v = 0; v < n; ++v) {
    if (stop[static_cast<size_t>(v)] || next[static_cast<size_t>(v)].empty() ||
        std::lround(turn[static_cast<size_t>(v)] / kQuarter) == 0)
      continue;
    r.cut_vertices.push_back(v);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[static_cast<size_t>(v)] = 0;
    touched.assign(1, v);
    queue.push({0.0, v});
    int end = -1;
    while (!queue.empty()) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (d > dist[static_cast<size_t>(u)]) continue;
      if (stop[static_cast<size_t>(u)]) {
        end = u;
        break;
      }
      for (const auto& [w, len] : next[static_cast<size_t>(u)])
        if (d + len < dist[static_cast<size_t>(w)]) {
          if (std::isinf(dist[static_cast<size_t>(w)])) touched.push_back(w);
          dist[static_cast<size_t>(w)] = d + len;
          from[static_cast<size_t>(w)] = u;
          queue.push({d + len, w});
        }
    }
    for (int u = end; u >= 0 && u != v; u = from[static_cast<size_t>(u)]) r.turns.cuts.insert(edge_key(u, from[static_cast<size_t>(u)]));
    for (int u = end; u >= 0; u = u == v ? -1 : from[static_cast<size_t>(u)]) stop[static_cast<size_t>(u)] = 1;
    if (end < 0) stop[static_cast<size_t>(v)] = 1;  // a closed chart without seams: nothing to cut to
    for (int u : touched) {
      dist[static_cast<size_t>(u)] = INFINITY;
      from[static_cast<size_t>(u)] = -1;
    }
  }
  auto cut = [&](int f, int j) { return r.turns.cuts.count(edge_key(mesh.F(f, j), mesh.F(f, (j + 1) % 3))) != 0; };
  // The lift L, breadth first inside each cut chart, and each chart's rotation.
  std::vector<double> L(static_cast<size_t>(m), 0.0);
  std::vector<char> seen(static_cast<size_t>(m), 0);
  std::vector<double> area_sum(static_cast<size_t>(charts), 0.0), angle_sum(static_cast<size_t>(charts), 0.0);
  for (int root = 0; root < m; ++root) {
    if (seen[static_cast<size_t>(root)]) continue;
    seen[static_cast<size_t>(root)] = 1;
    L[static_cast<size_t>(root)] = wrap_quarter(g[static_cast<size_t>(root)]);
    std::queue<int> queue;
    queue.push(root);
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop();
      for (int j = 0; j < 3; ++j) {
        const int h = across(f, j);
        if (seam(f, j) || cut(f, j) || seen[static_cast<size_t>(h)]) continue;
        seen[static_cast<size_t>(h)] = 1;
        L[static_cast<size_t>(h)] = L[static_cast<size_t>(f)] + wrap_quarter(g[static_cast<size_t>(h)] - L[static_cast<size_t>(f)]);
        queue.push(h);
      }
    }
  }
  for (int f = 0; f < m; ++f) {
    const Eigen::Vector3d e1 = mesh.V.row(mesh.F(f, 1)) - mesh.V.row(mesh.F(f, 0)),
                          e2 = mesh.V.row(mesh.F(f, 2)) - mesh.V.row(mesh.F(f, 0));
    const double area = 0.5 * e1.cross(e2).norm();
    area_sum[static_cast<size_t>(face_chart[f])] += area;
    angle_sum[static_cast<size_t>(face_chart[f])] += area * L[static_cast<size_t>(f)];
    for (int j = 0; j < 3; ++j) {
      const int h = across(f, j);
      if (h < f) continue;  // each edge once, from its lower face
      const int a = mesh.F(f, j), b = mesh.F(f, (j + 1) % 3);
      if (!seam(f, j) && !cut(f, j)) {
        if (std::abs(L[static_cast<size_t>(h)] - L[static_cast<size_t>(f)]) > kQuarter / 2) ++r.inconsistent_edges;
        continue;
      }
      const C da = corner_uv(mesh, f, b) - corner_uv(mesh, f, a), db = corner_uv(mesh, h, b) - corner_uv(mesh, h, a);
      const double w = std::abs(da) > 0 && std::abs(db) > 0 ? std::arg(db / da) : 0.0;
      const int k = static_cast<int>(std::lround((L[static_cast<size_t>(f)] + w - L[static_cast<size_t>(h)]) / kQuarter));
      r.turns.turn[{f, h}] = ((k % 4) + 4) % 4;
    }
  }
  r.chart_rotation.resize(static_cast<size_t>(charts), 0.0);
  for (int c = 0; c < charts; ++c)
    if (area_sum[static_cast<size_t>(c)] > 0) r.chart_rotation[static_cast<size_t>(c)] = -angle_sum[static_cast<size_t>(c)] / area_sum[static_cast<size_t>(c)];
  return r;
}

}  // namespace shellmaps
