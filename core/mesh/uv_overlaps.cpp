#include "core/mesh/uv_overlaps.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace shellmaps {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return static_cast<int>(CGAL::orientation(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1])));
}

// True when every point of `other` lies on the closed right side of one edge of the
// counter-clockwise triangle t (the edge's line separates the interiors).
bool separated_by_an_edge_of(const std::array<Eigen::Vector2d, 3>& t, const std::array<Eigen::Vector2d, 3>& other) {
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector2d& p = t[e];
    const Eigen::Vector2d& q = t[(e + 1) % 3];
    bool all_outside = true;
    for (int k = 0; k < 3 && all_outside; ++k) all_outside = orient(p, q, other[k]) <= 0;
    if (all_outside) return true;
  }
  return false;
}

}  // namespace

bool uv_triangles_overlap(const std::array<Eigen::Vector2d, 3>& a_in, const std::array<Eigen::Vector2d, 3>& b_in) {
  std::array<Eigen::Vector2d, 3> a = a_in, b = b_in;
  const int oa = orient(a[0], a[1], a[2]), ob = orient(b[0], b[1], b[2]);
  if (oa == 0 || ob == 0) return false;
  if (oa < 0) std::swap(a[1], a[2]);
  if (ob < 0) std::swap(b[1], b[2]);
  // Two convex polygons have disjoint interiors exactly when a line through an edge of one
  // of them has the other on its closed outer side (separating axis theorem in 2D).
  return !separated_by_an_edge_of(a, b) && !separated_by_an_edge_of(b, a);
}

UVOverlaps find_uv_overlaps(const TriMesh& mesh, std::size_t max_pairs) {
  UVOverlaps out;
  if (!mesh.has_uv()) return out;
  const int F = mesh.num_faces();
  std::vector<std::array<Eigen::Vector2d, 3>> tri(static_cast<size_t>(F));
  std::vector<char> usable(static_cast<size_t>(F), 0);
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int f = 0; f < F; ++f) {
    bool finite = true;
    for (int c = 0; c < 3; ++c) {
      tri[f][c] = Eigen::Vector2d(mesh.UV(f, 2 * c), mesh.UV(f, 2 * c + 1));
      finite = finite && tri[f][c].allFinite();
    }
    if (!finite || orient(tri[f][0], tri[f][1], tri[f][2]) == 0) {
      out.degenerate.push_back(f);
      continue;
    }
    usable[f] = 1;
    for (int c = 0; c < 3; ++c) {
      x0 = std::min(x0, tri[f][c][0]);
      x1 = std::max(x1, tri[f][c][0]);
      y0 = std::min(y0, tri[f][c][1]);
      y1 = std::max(y1, tri[f][c][1]);
    }
  }
  if (!(x1 >= x0)) return out;
  const int n = std::max(1, std::min(4096, static_cast<int>(std::sqrt(static_cast<double>(F)))));
  const double sx = x1 > x0 ? n / (x1 - x0) : 0.0, sy = y1 > y0 ? n / (y1 - y0) : 0.0;
  auto cell = [n](double t, double origin, double scale) {  // monotone in t, so bounding boxes that meet share a cell
    return std::min(n - 1, std::max(0, static_cast<int>((t - origin) * scale)));
  };
  struct Range {
    int ix0, ix1, iy0, iy1;
  };
  std::vector<Range> range(static_cast<size_t>(F));
  std::vector<std::vector<int>> grid(static_cast<size_t>(n) * n);
  for (int f = 0; f < F; ++f) {
    if (!usable[f]) continue;
    double bx0 = INFINITY, by0 = INFINITY, bx1 = -INFINITY, by1 = -INFINITY;
    for (const auto& p : tri[f]) {
      bx0 = std::min(bx0, p[0]);
      bx1 = std::max(bx1, p[0]);
      by0 = std::min(by0, p[1]);
      by1 = std::max(by1, p[1]);
    }
    Range& r = range[f];
    r = {cell(bx0, x0, sx), cell(bx1, x0, sx), cell(by0, y0, sy), cell(by1, y0, sy)};
    for (int iy = r.iy0; iy <= r.iy1; ++iy)
      for (int ix = r.ix0; ix <= r.ix1; ++ix) grid[static_cast<size_t>(iy) * n + ix].push_back(f);
  }
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const auto& bucket = grid[static_cast<size_t>(iy) * n + ix];
      for (size_t i = 0; i < bucket.size(); ++i)
        for (size_t j = i + 1; j < bucket.size(); ++j) {
          const int f = bucket[i], g = bucket[j];
          const Range &a = range[f], &b = range[g];
          // Test each pair once: in the first cell their ranges share.
          if (ix != std::max(a.ix0, b.ix0) || iy != std::max(a.iy0, b.iy0)) continue;
          if (!uv_triangles_overlap(tri[f], tri[g])) continue;
          out.pairs.push_back({std::min(f, g), std::max(f, g)});
          if (out.pairs.size() >= max_pairs) {
            out.truncated = true;
            return out;
          }
        }
    }
  return out;
}

}  // namespace shellmaps
