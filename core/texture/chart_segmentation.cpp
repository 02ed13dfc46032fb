#include "core/texture/chart_segmentation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <utility>

#include "core/mesh/mesh_checks.h"
#include "core/base/edge_key.h"

namespace shellmaps {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Vector3d face_normal_area(const TriMesh& m, int f) {  // |result| = twice the area
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  return (b - a).cross(c - a);
}

Eigen::Vector3d centroid(const TriMesh& m, int f) {
  return (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3.0;
}

using QItem = std::pair<double, int>;
using MinQueue = std::priority_queue<QItem, std::vector<QItem>, std::greater<QItem>>;

// Dijkstra over the face graph (edge weight: centroid distance) restricted to faces with
// allowed(f); dist must be pre-filled (kInf or an earlier distance) and is only lowered.
// label (optional) takes the label of the source each face is reached from.
template <typename Allowed>
void face_dijkstra(const TriMesh& m, const MatrixX3i& adj, const std::vector<Eigen::Vector3d>& cen,
                   const std::vector<int>& sources, Allowed allowed, std::vector<double>& dist,
                   std::vector<int>* label) {
  MinQueue q;
  for (int s : sources) {
    dist[s] = 0;
    q.push({0.0, s});
  }
  while (!q.empty()) {
    const auto [d, f] = q.top();
    q.pop();
    if (d > dist[f]) continue;
    for (int c = 0; c < 3; ++c) {
      const int g = adj(f, c);
      if (g < 0 || !allowed(g)) continue;
      const double nd = d + (cen[f] - cen[g]).norm();
      if (nd < dist[g]) {
        dist[g] = nd;
        if (label) (*label)[g] = (*label)[f];
        q.push({nd, g});
      }
    }
  }
  (void)m;
}

std::vector<Eigen::Vector3d> centroids(const TriMesh& m) {
  std::vector<Eigen::Vector3d> cen(static_cast<size_t>(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f) cen[f] = centroid(m, f);
  return cen;
}

}  // namespace

MatrixX3i face_adjacency(const TriMesh& mesh) {
  const int F = mesh.num_faces();
  MatrixX3i adj = MatrixX3i::Constant(F, 3, -1);
  struct Side {
    std::uint64_t key;
    int face, corner;
  };
  std::vector<Side> sides;
  sides.reserve(static_cast<size_t>(3) * F);
  for (int f = 0; f < F; ++f)
    for (int c = 0; c < 3; ++c) {
      sides.push_back({edge_key(mesh.F(f, c), mesh.F(f, (c + 1) % 3)), f, c});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    if (j - i == 2) {
      adj(sides[i].face, sides[i].corner) = sides[i + 1].face;
      adj(sides[i + 1].face, sides[i + 1].corner) = sides[i].face;
    }
    i = j;
  }
  return adj;
}

TriMesh chart_submesh(const TriMesh& mesh, const std::vector<int>& faces, std::vector<int>* global_vertex) {
  TriMesh sub;
  std::vector<int> local(static_cast<size_t>(mesh.num_vertices()), -1);
  std::vector<int> global;
  sub.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(faces[i], c);
      if (local[v] < 0) {
        local[v] = static_cast<int>(global.size());
        global.push_back(v);
      }
      sub.F(static_cast<Eigen::Index>(i), c) = local[v];
    }
  sub.V.resize(static_cast<Eigen::Index>(global.size()), 3);
  for (size_t i = 0; i < global.size(); ++i) sub.V.row(static_cast<Eigen::Index>(i)) = mesh.V.row(global[i]);
  if (global_vertex) *global_vertex = std::move(global);
  return sub;
}

bool chart_is_disk(const TriMesh& mesh, const std::vector<int>& faces) {
  if (faces.empty()) return false;
  const MeshReport r = check_mesh(chart_submesh(mesh, faces));
  return r.manifold() && r.oriented && r.components == 1 && r.boundary_loops == 1 &&
         r.euler_characteristic.size() == 1 && r.euler_characteristic[0] == 1 && r.out_of_range_faces.empty();
}

std::vector<std::vector<int>> split_chart(const TriMesh& mesh, const MatrixX3i& adjacency,
                                          const std::vector<int>& faces) {
  if (faces.size() < 2) return {faces, {}};
  const int F = mesh.num_faces();
  std::vector<char> in(static_cast<size_t>(F), 0);
  for (int f : faces) in[f] = 1;
  auto allowed = [&](int g) { return in[g] != 0; };
  std::vector<Eigen::Vector3d> cen(static_cast<size_t>(F));
  for (int f : faces) cen[f] = centroid(mesh, f);
  std::vector<double> dist(static_cast<size_t>(F), kInf);
  auto farthest_from = [&](int s, int avoid) {
    for (int f : faces) dist[f] = kInf;
    face_dijkstra(mesh, adjacency, cen, {s}, allowed, dist, nullptr);
    int best = -1;
    double bd = -1;
    for (int f : faces)
      if (f != avoid && std::isfinite(dist[f]) && dist[f] > bd) {
        bd = dist[f];
        best = f;
      }
    return best;
  };
  const int a = farthest_from(faces[0], -1);
  int b = farthest_from(a, a);
  if (b < 0) b = faces[0] == a ? faces[1] : faces[0];  // not edge-connected: any other face
  for (int f : faces) dist[f] = kInf;
  std::vector<int> label(static_cast<size_t>(F), -1);
  label[a] = 0;
  label[b] = 1;
  face_dijkstra(mesh, adjacency, cen, {a, b}, allowed, dist, &label);
  std::vector<std::vector<int>> parts(2);
  for (int f : faces) parts[label[f] == 1 ? 1 : 0].push_back(f);  // unreached faces stay with part 0
  return parts;
}

int make_disk_charts(const TriMesh& mesh, const MatrixX3i& adjacency, const std::vector<int>& faces,
                     std::vector<std::vector<int>>& out) {
  if (faces.size() <= 1 || chart_is_disk(mesh, faces)) {
    if (!faces.empty()) out.push_back(faces);
    return 0;
  }
  auto parts = split_chart(mesh, adjacency, faces);
  int splits = 1;
  for (const auto& p : parts)
    if (!p.empty()) splits += make_disk_charts(mesh, adjacency, p, out);
  return splits;
}

ChartSegmentation segment_charts(const TriMesh& mesh, const ChartSegmentationOptions& options) {
  ChartSegmentation res;
  if (!(options.max_normal_deviation_deg > 0 && options.max_normal_deviation_deg <= 180)) {
    res.status = Status::Error(StatusCode::InvalidArgument,
                               "max normal deviation must be in (0, 180] degrees, got " +
                                   std::to_string(options.max_normal_deviation_deg));
    return res;
  }
  if (mesh.num_faces() == 0) {
    res.status = Status::Error(StatusCode::InvalidMesh, "the mesh has no faces");
    return res;
  }
  res.status = validate_for_shell(mesh);
  if (!res.status.ok()) return res;

  const int F = mesh.num_faces();
  const MatrixX3i adj = face_adjacency(mesh);
  const std::vector<Eigen::Vector3d> cen = centroids(mesh);
  std::vector<Eigen::Vector3d> nrm_area(static_cast<size_t>(F)), nrm(static_cast<size_t>(F));
  for (int f = 0; f < F; ++f) {
    nrm_area[f] = face_normal_area(mesh, f);
    nrm[f] = nrm_area[f].normalized();
  }
  const double cos_max = std::cos(options.max_normal_deviation_deg * M_PI / 180.0);

  std::vector<int> chart(static_cast<size_t>(F), -1);
  std::vector<double> seed_dist(static_cast<size_t>(F), kInf);  // face-graph distance to all charts so far
  std::vector<std::vector<int>> grown;
  std::vector<int> pushes(static_cast<size_t>(F), 0);
  int assigned = 0;
  while (assigned < F) {
    // Farthest-point seed: the unassigned face farthest from every chart (first unreachable one first).
    int seed = -1;
    double best = -1;
    for (int f = 0; f < F; ++f)
      if (chart[f] < 0 && seed_dist[f] > best) {
        best = seed_dist[f];
        seed = f;
      }
    const int id = static_cast<int>(grown.size());
    std::vector<int> members;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    MinQueue q;
    q.push({0.0, seed});
    while (!q.empty()) {
      const auto [key, f] = q.top();
      q.pop();
      if (chart[f] >= 0) continue;
      double dev = 0;
      if (!members.empty()) {
        const double cosd = nrm[f].dot(mean.normalized());
        if (!(cosd > cos_max)) continue;  // a later, different mean may accept it through another neighbour
        dev = 1.0 - cosd;
        if (dev > key + 1e-12 && pushes[f] < 4) {  // the mean moved away: wait for its turn
          ++pushes[f];
          q.push({dev, f});
          continue;
        }
      }
      chart[f] = id;
      members.push_back(f);
      ++assigned;
      mean += nrm_area[f];
      const Eigen::Vector3d mhat = mean.normalized();
      for (int c = 0; c < 3; ++c) {
        const int g = adj(f, c);
        if (g >= 0 && chart[g] < 0) {
          const double cosd = nrm[g].dot(mhat);
          if (cosd > cos_max) q.push({1.0 - cosd, g});
        }
      }
    }
    for (int f : members) pushes[f] = 0;
    face_dijkstra(mesh, adj, cen, members, [](int) { return true; }, seed_dist, nullptr);
    grown.push_back(std::move(members));
  }

  // Absorb holes and crumbs: a chart of at most 5 min_chart_faces faces all of whose boundary
  // is shared with one other chart at least 4 times its size (an island, which makes that
  // chart an annulus), or that has fewer than options.min_chart_faces faces, joins the
  // neighbour it shares the most edges with among those whose mean normal is within 1.5
  // times the threshold of its own.
  const double cos_merge = std::cos(std::min(180.0, 1.5 * options.max_normal_deviation_deg) * M_PI / 180.0);
  for (int pass = 0; pass < 8; ++pass) {
    const int C = static_cast<int>(grown.size());
    std::vector<Eigen::Vector3d> mean_normal(static_cast<size_t>(C), Eigen::Vector3d::Zero());
    for (int c = 0; c < C; ++c) {
      for (int f : grown[c]) mean_normal[c] += nrm_area[f];
      mean_normal[c].normalize();
    }
    std::vector<int> into(static_cast<size_t>(C), -1);
    std::vector<char> target(static_cast<size_t>(C), 0);
    bool merged = false;
    for (int c = 0; c < C; ++c) {
      if (target[c]) continue;  // something merges into c this pass: c stays
      std::map<int, int> shared;  // neighbour chart -> shared edges
      int open_edges = 0;
      for (int f : grown[c])
        for (int k = 0; k < 3; ++k) {
          const int g = adj(f, k);
          if (g < 0) ++open_edges;
          else if (chart[g] != c) ++shared[chart[g]];
        }
      if (shared.empty()) continue;
      const bool island = shared.size() == 1 && open_edges == 0 &&
                          static_cast<int>(grown[c].size()) <= 5 * options.min_chart_faces &&
                          4 * grown[c].size() <= grown[shared.begin()->first].size();
      if (!island && static_cast<int>(grown[c].size()) >= options.min_chart_faces) continue;
      int best = -1, best_n = -1;
      for (const auto& [d, n] : shared)
        if (n > best_n && into[d] < 0 && mean_normal[c].dot(mean_normal[d]) > cos_merge) {  // never into a chart that is itself moving
          best = d;
          best_n = n;
        }
      if (best < 0) continue;
      into[c] = best;
      target[best] = 1;
      merged = true;
    }
    if (!merged) break;
    std::vector<std::vector<int>> next;
    std::vector<int> new_id(static_cast<size_t>(C), -1);
    for (int c = 0; c < C; ++c)
      if (into[c] < 0) {
        new_id[c] = static_cast<int>(next.size());
        next.push_back(std::move(grown[c]));
      }
    for (int c = 0; c < C; ++c)
      if (into[c] >= 0) {
        auto& dst = next[new_id[into[c]]];
        dst.insert(dst.end(), grown[c].begin(), grown[c].end());
      }
    grown = std::move(next);
    for (int c = 0; c < static_cast<int>(grown.size()); ++c)
      for (int f : grown[c]) chart[f] = c;
  }

  std::vector<std::vector<int>> disks;
  for (const auto& c : grown) res.disk_splits += make_disk_charts(mesh, adj, c, disks);
  res.count = static_cast<int>(disks.size());
  res.face_chart.resize(F);
  for (int c = 0; c < res.count; ++c)
    for (int f : disks[c]) res.face_chart[f] = c;
  return res;
}

}  // namespace shellmaps
