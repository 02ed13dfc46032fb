// Stars certified embedded by one projection (spec §5), ahead of the pair tests.
#include "core/geometry/embedded_stars.h"

#include <array>
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/base/parallel_for.h"
#include "core/base/point_incidence.h"
#include "core/geometry/orient3d_filter.h"

namespace shellmaps {
namespace {

// Links of at most this many points are certified (a vertex of higher valence keeps its tests).
constexpr int kMaxLink = 32;

// The star of v: the triangles tris[0..m) of `triangles`. True when it is certified embedded.
bool star_embedded(const MatrixX3d& X, const MatrixX3i& triangles, int v, const int* tris, int m) {
  if (m < 3 || m > kMaxLink) return false;
  // The link edges {a, b}: the two other ids of each triangle.
  std::array<std::array<int, 2>, kMaxLink> edge;
  for (int e = 0; e < m; ++e) {
    int count = 0, other[3];
    for (int c = 0; c < 3; ++c) {
      const int id = triangles(tris[e], c);
      if (id == v) ++count;
      else other[c - count] = id;
    }
    if (count != 1 || other[0] == other[1]) return false;
    edge[e] = {other[0], other[1]};
  }
  // Walk the link: from edge 0, each step takes the one other edge holding the current point.
  // One closed cycle through all m edges (each link point in exactly two edges) or nothing.
  std::array<int, kMaxLink> ring;  // a_1 .. a_m
  std::array<char, kMaxLink> used{};
  used[0] = 1;
  ring[0] = edge[0][0];
  int current = edge[0][1];
  for (int i = 1; i < m; ++i) {
    ring[i] = current;
    int next_edge = -1;
    for (int e = 0; e < m; ++e) {
      if (edge[e][0] != current && edge[e][1] != current) continue;
      if (used[e]) continue;
      if (next_edge >= 0) return false;  // a link point in three or more edges
      next_edge = e;
    }
    if (next_edge < 0) return false;
    used[next_edge] = 1;
    current = edge[next_edge][0] == current ? edge[next_edge][1] : edge[next_edge][0];
  }
  // The last edge must close the cycle. Then the ring's points are distinct: a point met twice
  // would hold four of the edges, and its first visit would have found more than one unused.
  if (current != ring[0]) return false;
  // The direction d: the sum of the triangles' normals in ring order, scaled to an edge's length.
  const Eigen::RowVector3d p = X.row(v);
  Eigen::RowVector3d d = Eigen::RowVector3d::Zero();
  for (int i = 0; i < m; ++i)
    d += (X.row(ring[i]) - p).cross(X.row(ring[(i + 1) % m]) - p);
  const double dn = d.norm(), len = (X.row(ring[0]) - p).norm();
  if (!(dn > 0) || !(len > 0) || !std::isfinite(dn)) return false;
  const Eigen::RowVector3d top = p + d * (len / dn);
  // Every projected triangle of one strict orientation s.
  int s = 0;
  for (int i = 0; i < m; ++i) {
    const int o = orient3d_filtered(p.data(), X.row(ring[i]).data(), X.row(ring[(i + 1) % m]).data(), top.data());
    if (o == 0 || (s != 0 && o != s)) return false;
    s = o;
  }
  // Winding one: a ray from v through a point q of the segment a_1 a_2 (through no link point:
  // symmetric stars put a link point opposite the midpoint, so a few points are tried) lies in
  // exactly one sector i, the one with orient(v, a_i, q) = s and orient(v, a_i+1, q) = -s.
  for (const double w : {0.5, 0.381966, 0.723607}) {
    const Eigen::RowVector3d q = (1 - w) * X.row(ring[0]) + w * X.row(ring[1]);
    std::array<int, kMaxLink> side;
    bool clear = true;
    for (int i = 0; i < m && clear; ++i) {
      side[i] = orient3d_filtered(p.data(), X.row(ring[i]).data(), q.data(), top.data());
      clear = side[i] != 0;
    }
    if (!clear) continue;
    int winding = 0;
    for (int i = 0; i < m; ++i) winding += side[i] == s && side[(i + 1) % m] == -s;
    return winding == 1;
  }
  return false;
}

}  // namespace

std::vector<char> embedded_stars(const MatrixX3d& X, const MatrixX3i& triangles, int num_points, int threads) {
  std::vector<char> out(static_cast<size_t>(std::max(num_points, 0)), 0);
  if (num_points <= 0) return out;
  const PointIncidence star = triangles_at_points(triangles, num_points);
  parallel_for_blocks(num_points, 4096, threads > 0 ? threads : 2, [&](long long, long long lo, long long hi) {
    for (long long v = lo; v < hi; ++v) {
      const int p = static_cast<int>(v), m = star.count(p);
      out[v] = m > 0 && star_embedded(X, triangles, p, star.begin(p), m);
    }
  });
  return out;
}

}  // namespace shellmaps
