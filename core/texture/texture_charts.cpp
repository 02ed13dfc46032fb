#include "core/texture/texture_charts.h"

#include <array>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "core/base/disjoint_sets.h"

namespace shellmaps {

Eigen::Vector2d BaseFaceUVs::uv_of(int f, int v) const {
  for (int q = 0; q < 3; ++q)
    if (verts[f][q] == v) return uv[f][q];
  return Eigen::Vector2d::Zero();
}

BaseFaceUVs base_face_uvs(const Shell& s) {
  const int F = s.base_faces, n = s.base_vertices;
  BaseFaceUVs b;
  b.verts.resize(F);
  b.uv.resize(F);
  for (int f = 0; f < F; ++f) {
    int m = 0;
    for (int j = 0; j < 3 && m < 3; ++j)
      for (int c = 0; c < 4 && m < 3; ++c) {
        const int t = 3 * f + j, p = s.T(t, c);
        if (p >= n) continue;
        bool known = false;
        for (int q = 0; q < m; ++q) known = known || b.verts[f][q] == p;
        if (known) continue;
        b.verts[f][m] = p;
        b.uv[f][m] = Eigen::Vector2d(s.texture_corners(t, 3 * c), s.texture_corners(t, 3 * c + 1));
        ++m;
      }
    for (; m < 3; ++m) b.verts[f][m] = -1 - m;  // a malformed prism: no edge will match
  }
  return b;
}

Eigen::VectorXi texture_charts(const Shell& s) {
  const int F = s.base_faces;
  if (s.texture_corners.rows() != s.num_tets() || F == 0 || s.num_tets() < 3 * F) return Eigen::VectorXi();
  const BaseFaceUVs fuv = base_face_uvs(s);
  const auto& verts = fuv.verts;
  // Faces around each base edge; an edge joins its two faces when both corners agree.
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < F; ++f)
    for (int q = 0; q < 3; ++q) {
      const int a = verts[f][q], b = verts[f][(q + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  DisjointSets sets(F);
  for (const auto& [edge, faces] : edge_faces) {
    if (faces.size() != 2) continue;
    const int f = faces[0], g = faces[1];
    if (fuv.uv_of(f, edge.first) == fuv.uv_of(g, edge.first) && fuv.uv_of(f, edge.second) == fuv.uv_of(g, edge.second)) {
      sets.unite(f, g);
    }
  }
  Eigen::VectorXi chart(F);
  std::vector<int> number(F, -1);
  int count = 0;
  for (int f = 0; f < F; ++f) {
    const int r = sets.find(f);
    if (number[r] < 0) number[r] = count++;
    chart[f] = number[r];
  }
  return chart;
}

}  // namespace shellmaps
