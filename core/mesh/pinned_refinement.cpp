// Edge splits around pinned vertices (spec §10).
#include "core/mesh/pinned_refinement.h"

#include <algorithm>
#include <map>
#include <utility>

namespace shellmaps {

PinnedRefinement refine_around_pinned(const TriMesh& mesh, const std::vector<int>& pinned, double pin_fraction) {
  PinnedRefinement r;
  const int n = mesh.num_vertices(), nf = mesh.num_faces();
  std::vector<char> pin(static_cast<size_t>(n), 0);
  for (int p : pinned)
    if (p >= 0 && p < n) pin[p] = 1;
  const bool uv = mesh.has_uv();
  std::map<std::pair<int, int>, int> mid;  // sorted input edge -> appended vertex id
  std::vector<Eigen::RowVector3d> new_points;
  std::vector<std::pair<int, int>> new_edges;
  std::vector<double> new_weights;
  // The weight of b in the split point of edge (a, b): pin_fraction from a pinned end, 1/2
  // between two pinned ends.
  auto weight = [&](int a, int b) { return pin[a] == pin[b] ? 0.5 : pin[a] ? pin_fraction : 1 - pin_fraction; };
  auto midpoint = [&](int a, int b) {
    const std::pair<int, int> key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    const int id = n + static_cast<int>(new_points.size());
    const double w = weight(key.first, key.second);
    new_points.push_back((1 - w) * mesh.V.row(key.first) + w * mesh.V.row(key.second));
    new_edges.push_back(key);
    new_weights.push_back(w);
    mid.emplace(key, id);
    return id;
  };
  auto lerp = [&](int a, int b, const Eigen::Vector2d& ta, const Eigen::Vector2d& tb) -> Eigen::Vector2d {
    const double w = weight(a, b);
    return (1 - w) * ta + w * tb;
  };
  // Output faces as (vertex ids, uv of each corner).
  std::vector<Eigen::Vector3i> faces;
  std::vector<Eigen::Matrix<double, 1, 6>> uvs;
  std::vector<int> parent;
  for (int f = 0; f < nf; ++f) {
    const int c[3] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
    Eigen::Vector2d t[3];
    for (int j = 0; j < 3; ++j) t[j] = uv ? Eigen::Vector2d(mesh.UV(f, 2 * j), mesh.UV(f, 2 * j + 1)) : Eigen::Vector2d::Zero();
    auto emit = [&](int a, int b, int d, const Eigen::Vector2d& ta, const Eigen::Vector2d& tb, const Eigen::Vector2d& td) {
      faces.emplace_back(a, b, d);
      Eigen::Matrix<double, 1, 6> u;
      u << ta.x(), ta.y(), tb.x(), tb.y(), td.x(), td.y();
      uvs.push_back(u);
      parent.push_back(f);
    };
    const int pins = pin[c[0]] + pin[c[1]] + pin[c[2]];
    if (pins == 0) {
      emit(c[0], c[1], c[2], t[0], t[1], t[2]);
      continue;
    }
    ++r.refined_faces;
    if (pins == 1) {
      int j = 0;
      while (!pin[c[j]]) ++j;
      const int p = c[j], q = c[(j + 1) % 3], s = c[(j + 2) % 3];
      const Eigen::Vector2d tp = t[j], tq = t[(j + 1) % 3], ts = t[(j + 2) % 3];
      const int m1 = midpoint(p, q), m2 = midpoint(s, p);
      const Eigen::Vector2d t1 = lerp(p, q, tp, tq), t2 = lerp(s, p, ts, tp);
      emit(p, m1, m2, tp, t1, t2);
      // The quad (m1, q, s, m2) along its shorter diagonal.
      const double d_m1s = (new_points[m1 - n] - mesh.V.row(s)).squaredNorm();
      const double d_qm2 = (new_points[m2 - n] - mesh.V.row(q)).squaredNorm();
      if (d_m1s <= d_qm2) {
        emit(m1, q, s, t1, tq, ts);
        emit(m1, s, m2, t1, ts, t2);
      } else {
        emit(m1, q, m2, t1, tq, t2);
        emit(q, s, m2, tq, ts, t2);
      }
      continue;
    }
    // Two or three pinned corners: every edge has a pinned end; the red split.
    const int m01 = midpoint(c[0], c[1]), m12 = midpoint(c[1], c[2]), m20 = midpoint(c[2], c[0]);
    const Eigen::Vector2d t01 = lerp(c[0], c[1], t[0], t[1]), t12 = lerp(c[1], c[2], t[1], t[2]),
                          t20 = lerp(c[2], c[0], t[2], t[0]);
    emit(c[0], m01, m20, t[0], t01, t20);
    emit(m01, c[1], m12, t01, t[1], t12);
    emit(m20, m12, c[2], t20, t12, t[2]);
    emit(m01, m12, m20, t01, t12, t20);
  }
  r.mesh.V.resize(n + static_cast<Eigen::Index>(new_points.size()), 3);
  r.mesh.V.topRows(n) = mesh.V;
  r.midpoint_edge.resize(static_cast<Eigen::Index>(new_points.size()), 2);
  r.split_weight.resize(static_cast<Eigen::Index>(new_points.size()));
  for (size_t q = 0; q < new_points.size(); ++q) {
    r.mesh.V.row(n + static_cast<Eigen::Index>(q)) = new_points[q];
    r.midpoint_edge.row(static_cast<Eigen::Index>(q)) << new_edges[q].first, new_edges[q].second;
    r.split_weight[static_cast<Eigen::Index>(q)] = new_weights[q];
  }
  const Eigen::Index m = static_cast<Eigen::Index>(faces.size());
  r.mesh.F.resize(m, 3);
  r.face_parent.resize(m);
  if (uv) r.mesh.UV.resize(m, 6);
  for (Eigen::Index f = 0; f < m; ++f) {
    r.mesh.F.row(f) = faces[static_cast<size_t>(f)].transpose();
    r.face_parent[f] = parent[static_cast<size_t>(f)];
    if (uv) r.mesh.UV.row(f) = uvs[static_cast<size_t>(f)];
  }
  return r;
}

Eigen::VectorXd refine_vertex_field(const PinnedRefinement& r, const Eigen::VectorXd& field) {
  const Eigen::Index n = field.size(), extra = r.midpoint_edge.rows();
  Eigen::VectorXd out(n + extra);
  out.head(n) = field;
  for (Eigen::Index q = 0; q < extra; ++q)
    out[n + q] = (1 - r.split_weight[q]) * field[r.midpoint_edge(q, 0)] + r.split_weight[q] * field[r.midpoint_edge(q, 1)];
  return out;
}

}  // namespace shellmaps
