#include "core/mesh/uv_charts.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "core/base/disjoint_sets.h"
#include "core/base/edge_key.h"

namespace shellmaps {

namespace {

struct Side {
  std::uint64_t key;  // (min vertex << 32) | max vertex
  int face;
  int corner;  // the side runs from corner to corner + 1 of face
};

// UV of the corner of face f that holds vertex v (the caller knows v is in f).
Eigen::Vector2d corner_uv(const TriMesh& m, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (m.F(f, k) == v) return {m.UV(f, 2 * k), m.UV(f, 2 * k + 1)};
  return {0, 0};
}

// Exact comparison of the stored doubles (spec §1: a seam is any disagreement).
bool same_uv(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a[0] == b[0] && a[1] == b[1]; }

}  // namespace

double signed_uv_area(const TriMesh& mesh, int f) {
  if (!mesh.has_uv() || f < 0 || f >= mesh.num_faces()) return 0.0;
  const double du1 = mesh.UV(f, 2) - mesh.UV(f, 0), dv1 = mesh.UV(f, 3) - mesh.UV(f, 1);
  const double du2 = mesh.UV(f, 4) - mesh.UV(f, 0), dv2 = mesh.UV(f, 5) - mesh.UV(f, 1);
  return 0.5 * (du1 * dv2 - du2 * dv1);
}

UVCharts compute_uv_charts(const TriMesh& mesh) {
  UVCharts out;
  if (!mesh.has_uv()) return out;
  const int n = mesh.num_vertices();
  const int m = mesh.num_faces();
  // Faces with an out-of-range or repeated index take no part in adjacency: each is
  // its own chart.
  std::vector<Side> sides;
  sides.reserve(static_cast<size_t>(3) * static_cast<size_t>(m));
  for (int f = 0; f < m; ++f) {
    bool ok = true;
    for (int k = 0; k < 3; ++k) ok = ok && mesh.F(f, k) >= 0 && mesh.F(f, k) < n;
    ok = ok && mesh.F(f, 0) != mesh.F(f, 1) && mesh.F(f, 1) != mesh.F(f, 2) && mesh.F(f, 2) != mesh.F(f, 0);
    if (!ok) continue;
    for (int k = 0; k < 3; ++k) {
      sides.push_back({edge_key(mesh.F(f, k), mesh.F(f, (k + 1) % 3)), f, k});
    }
  }
  std::sort(sides.begin(), sides.end(),
            [](const Side& x, const Side& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
  DisjointSets sets(m);
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    if (j - i >= 2) {
      const int a = static_cast<int>(sides[i].key >> 32), b = static_cast<int>(sides[i].key & 0xffffffffu);
      bool seam = false;
      // Every face on the edge is compared with the first one (non-manifold edges too).
      const int f0 = sides[i].face;
      for (size_t k = i + 1; k < j; ++k) {
        const int f1 = sides[k].face;
        if (same_uv(corner_uv(mesh, f0, a), corner_uv(mesh, f1, a)) &&
            same_uv(corner_uv(mesh, f0, b), corner_uv(mesh, f1, b))) {
          sets.unite(f0, f1);
        } else {
          seam = true;
        }
      }
      if (seam) ++out.seam_edges;
    }
    i = j;
  }
  // Charts numbered in order of their first face.
  out.face_chart.resize(m);
  std::vector<int> root_chart(static_cast<size_t>(m), -1);
  for (int f = 0; f < m; ++f) {
    const int r = sets.find(f);
    if (root_chart[r] < 0) root_chart[r] = out.count++;
    out.face_chart[f] = root_chart[r];
  }
  std::vector<double> area(static_cast<size_t>(out.count), 0.0);
  for (int f = 0; f < m; ++f) area[out.face_chart[f]] += signed_uv_area(mesh, f);
  out.chart_sign.resize(static_cast<size_t>(out.count));
  for (int c = 0; c < out.count; ++c) out.chart_sign[c] = area[c] < 0 ? -1 : 1;
  return out;
}

}  // namespace shellmaps
