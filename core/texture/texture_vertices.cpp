#include "core/texture/texture_vertices.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "core/base/disjoint_sets.h"
#include "core/shell/face_of_tet.h"

namespace shellmaps {

namespace {

// Edge incidences (a < b, face, uv at a, uv at b) of the layer-0 corners, sorted by edge.
struct EdgeUse {
  int a, b, f;
  std::array<double, 4> uv;
};

std::vector<EdgeUse> layer0_edge_uses(const Shell& shell, const MatrixX12d& TC) {
  const int nt = shell.num_tets(), n = shell.base_vertices, F = shell.base_faces;
  // Per face, its base vertices and their (u, v).
  std::vector<std::array<int, 3>> fv(F, {-1, -1, -1});
  std::vector<std::array<std::array<double, 2>, 3>> fuv(F);
  for (int t = 0; t < nt; ++t) {
    const int f = face_of_tet(shell, t);
    if (f < 0 || f >= F) continue;
    for (int q = 0; q < 4; ++q) {
      const int g = shell.T(t, q);
      if (g >= n) continue;
      int s = 0;
      while (s < 3 && fv[f][s] != -1 && fv[f][s] != g) ++s;
      if (s < 3 && fv[f][s] == -1) {
        fv[f][s] = g;
        fuv[f][s] = {TC(t, 3 * q), TC(t, 3 * q + 1)};
      }
    }
  }
  std::vector<EdgeUse> uses;
  uses.reserve(3 * F);
  for (int f = 0; f < F; ++f)
    for (int s = 0; s < 3; ++s) {
      int sa = s, sb = (s + 1) % 3;
      if (fv[f][sa] < 0 || fv[f][sb] < 0) continue;
      if (fv[f][sa] > fv[f][sb]) std::swap(sa, sb);
      uses.push_back({fv[f][sa], fv[f][sb], f, {fuv[f][sa][0], fuv[f][sa][1], fuv[f][sb][0], fuv[f][sb][1]}});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.a, x.b, x.f) < std::tie(y.a, y.b, y.f);
  });
  return uses;
}

// Calls visit(i, j) for each run [i, j) of uses of one edge.
template <class Visit>
void for_each_edge(const std::vector<EdgeUse>& uses, const Visit& visit) {
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    visit(i, j);
    i = j;
  }
}

// Per face its chart (faces joined across edges whose uses agree in (u, v)); returns the count.
int face_charts(const std::vector<EdgeUse>& uses, int F, std::vector<int>& chart) {
  DisjointSets sets(F);
  for_each_edge(uses, [&](size_t i, size_t j) {
    for (size_t x = i; x < j; ++x)
      for (size_t y = x + 1; y < j; ++y)
        if (uses[x].uv == uses[y].uv) sets.unite(uses[x].f, uses[y].f);
  });
  chart.assign(F, -1);
  int charts = 0;
  std::vector<int> id(F, -1);
  for (int f = 0; f < F; ++f) {
    const int r = sets.find(f);
    if (id[r] < 0) id[r] = charts++;
    chart[f] = id[r];
  }
  return charts;
}

// Chart-boundary vertices (chart * n + base vertex): endpoints of edges no other face of the chart
// shares with the same UVs — the chart's border, and seams along which a chart meets itself (a cut
// cylinder: the vertex has two UVs in one chart; such seam vertices are held, both copies stay).
std::unordered_set<long long> chart_boundary(const std::vector<EdgeUse>& uses, const std::vector<int>& chart, int n) {
  std::unordered_set<long long> boundary;
  for_each_edge(uses, [&](size_t i, size_t j) {
    for (size_t x = i; x < j; ++x) {
      int same = 0;
      for (size_t y = i; y < j; ++y)
        if (chart[uses[y].f] == chart[uses[x].f] && uses[y].uv == uses[x].uv) ++same;
      if (same == 1) {
        boundary.insert(static_cast<long long>(chart[uses[x].f]) * n + uses[x].a);
        boundary.insert(static_cast<long long>(chart[uses[x].f]) * n + uses[x].b);
      }
    }
  });
  return boundary;
}

}  // namespace

Status check_layered_texture(const Shell& shell) {
  const int nt = shell.num_tets(), n = shell.base_vertices, k = shell.layers;
  const MatrixX12d& TC = shell.texture_corners;
  // Layered texture space: every corner of layer l has the same w (spec §1: w_l = (l / k) H).
  std::vector<double> w_layer(k + 1, std::numeric_limits<double>::quiet_NaN());
  double w_scale = 0;
  for (int t = 0; t < nt; ++t)
    for (int q = 0; q < 4; ++q) w_scale = std::max(w_scale, std::abs(TC(t, 3 * q + 2)));
  const double w_tol = 1e-9 * (w_scale > 0 ? w_scale : 1.0);
  for (int t = 0; t < nt; ++t)
    for (int q = 0; q < 4; ++q) {
      const int g = shell.T(t, q);
      if (g < 0 || g >= shell.num_points())
        return Status::Error(StatusCode::InvalidArgument,
                             "texture optimizer: tet " + std::to_string(t) + " has an out-of-range point id");
      const int l = g / n;
      const double w = TC(t, 3 * q + 2);
      if (std::isnan(w_layer[l])) w_layer[l] = w;
      if (!(std::abs(w - w_layer[l]) <= w_tol))
        return Status::Error(StatusCode::InvalidArgument,
                             "texture optimizer: tet " + std::to_string(t) + " has a layer-" + std::to_string(l) +
                                 " texture corner off the plane w = " + std::to_string(w_layer[l]) +
                                 " (the texture space must be layered, as 'uv' or 'lscm'; 'intrinsic' is not)");
    }
  return Status::Success();
}

TextureVertices find_texture_vertices(const Shell& shell, const MatrixX12d& TC, bool all_layers, double radius) {
  const int nt = shell.num_tets(), n = shell.base_vertices, k = shell.layers, F = shell.base_faces;
  TextureVertices out;
  const std::vector<EdgeUse> uses = layer0_edge_uses(shell, TC);
  std::vector<int> chart;
  out.charts = face_charts(uses, F, chart);
  const std::unordered_set<long long> boundary = chart_boundary(uses, chart, n);

  // Texture vertices of the movable layers: one per (chart, layer, base vertex).
  std::unordered_map<long long, int> group_of;
  std::unordered_set<long long> fixed_seen;
  for (int t = 0; t < nt; ++t) {
    const int f = face_of_tet(shell, t);
    for (int q = 0; q < 4; ++q) {
      const int g = shell.T(t, q), l = g / n, i = g % n;
      if (l == 0 || (!all_layers && l != k)) continue;
      const int c = (f >= 0 && f < F) ? chart[f] : -1;
      const long long key = (static_cast<long long>(c) * (k + 1) + l) * n + i;
      if (c < 0 || boundary.count(static_cast<long long>(c) * n + i)) {
        fixed_seen.insert(key);
        continue;
      }
      auto it = group_of.find(key);
      int gid;
      if (it == group_of.end()) {
        gid = static_cast<int>(out.corners.size());
        group_of.emplace(key, gid);
        out.corners.emplace_back();
        out.layer.push_back(l);
      } else {
        gid = it->second;
      }
      out.corners[gid].push_back({t, q});
    }
  }
  const int ng = static_cast<int>(out.corners.size());
  out.fixed_boundary = static_cast<int>(fixed_seen.size());

  // Current position of each texture vertex; its corners must agree.
  out.uv.resize(ng);
  out.radius.assign(ng, 0.0);
  for (int gid = 0; gid < ng; ++gid) {
    const TetCorner c0 = out.corners[gid][0];
    std::array<double, 2>& pos = out.uv[gid];
    pos = {TC(c0.tet, 3 * c0.q), TC(c0.tet, 3 * c0.q + 1)};
    double len = 0;
    int cnt = 0;
    for (const TetCorner& c : out.corners[gid]) {
      const double du = TC(c.tet, 3 * c.q) - pos[0], dv = TC(c.tet, 3 * c.q + 1) - pos[1];
      const double scale = 1e-12 * (1.0 + std::abs(pos[0]) + std::abs(pos[1]));
      if (std::abs(du) > scale || std::abs(dv) > scale) {
        out.status = Status::Error(StatusCode::InvalidArgument,
                                   "texture optimizer: tet " + std::to_string(c.tet) + " disagrees with tet " +
                                       std::to_string(c0.tet) + " on the (u, v) of shell vertex " +
                                       std::to_string(shell.T(c.tet, c.q)) + " within one chart");
        out.status.at_vertex(shell.T(c.tet, c.q) % n);
        return out;
      }
      // Local edge length: UV distances to the other corners of the same layer.
      for (int r = 0; r < 4; ++r) {
        if (r == c.q || shell.T(c.tet, r) / n != out.layer[gid]) continue;
        len += std::hypot(TC(c.tet, 3 * r) - pos[0], TC(c.tet, 3 * r + 1) - pos[1]);
        ++cnt;
      }
    }
    out.radius[gid] = cnt > 0 ? radius * len / cnt : 0.0;
  }
  return out;
}

}  // namespace shellmaps
