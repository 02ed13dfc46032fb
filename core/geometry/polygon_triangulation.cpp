#include "core/geometry/polygon_triangulation.h"

#include <array>
#include <cmath>

namespace shellmaps {

namespace {

using P2 = std::array<double, 2>;

double cross(const P2& a, const P2& b, const P2& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Whether segments ab and cd cross at a point inside both (touching ends excluded).
bool segments_cross(const P2& a, const P2& b, const P2& c, const P2& d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// p inside or on triangle abc (counter-clockwise).
bool in_triangle(const P2& p, const P2& a, const P2& b, const P2& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

Status triangulate_polygon(const double* positions, const int* ids, int n, std::vector<int>& corners) {
  auto fan = [&] {
    for (int j = 1; j + 1 < n; ++j) corners.insert(corners.end(), {0, j, j + 1});
    return Status::Success();
  };
  if (n <= 3) return fan();
  // Newell normal: its largest component picks the projection plane, its sign the turn.
  double N[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const double* p = positions + 3 * static_cast<long long>(ids[i]);
    const double* q = positions + 3 * static_cast<long long>(ids[(i + 1) % n]);
    N[0] += (p[1] - q[1]) * (p[2] + q[2]);
    N[1] += (p[2] - q[2]) * (p[0] + q[0]);
    N[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  int axis = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(N[c]) > std::abs(N[axis])) axis = c;
  if (!(std::abs(N[axis]) > 0)) return fan();
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double sign = N[axis] > 0 ? 1.0 : -1.0;
  std::vector<P2> q(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double* p = positions + 3 * static_cast<long long>(ids[i]);
    q[static_cast<size_t>(i)] = {p[u], sign * p[v]};  // counter-clockwise in (u, v)
  }
  // Convex: every turn to the left, and once around in all (a pentagram turns twice).
  bool convex = true;
  double turning = 0;
  for (int i = 0; i < n && convex; ++i) {
    const P2 &a = q[static_cast<size_t>(i)], &b = q[static_cast<size_t>((i + 1) % n)], &c = q[static_cast<size_t>((i + 2) % n)];
    const double turn = cross(a, b, c);
    convex = turn >= 0;
    turning += std::atan2(turn, (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]));
  }
  if (convex && turning < 3 * M_PI) return fan();
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours share a corner
      if (segments_cross(q[static_cast<size_t>(i)], q[static_cast<size_t>(i + 1)], q[static_cast<size_t>(j)],
                         q[static_cast<size_t>((j + 1) % n)]))
        return Status::Error(StatusCode::InvalidMesh, "the polygon crosses itself");
    }
  std::vector<int> left(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) left[static_cast<size_t>(i)] = i;
  std::vector<int> out;
  // Walk round the polygon cutting ears; after a cut, look again at the corner before it
  // (the usual O(n^2) walk). A full round without a cut: no ear exists.
  size_t k = 0, misses = 0;
  while (left.size() > 3) {
    const size_t m = left.size();
    k %= m;
    const int a = left[(k + m - 1) % m], b = left[k], c = left[(k + 1) % m];
    const P2 &pa = q[static_cast<size_t>(a)], &pb = q[static_cast<size_t>(b)], &pc = q[static_cast<size_t>(c)];
    bool ear = cross(pa, pb, pc) > 0;  // reflex or flat corners are not ears
    for (size_t o = 0; o < m && ear; ++o) {
      const int w = left[o];
      if (w == a || w == b || w == c) continue;
      const P2& pw = q[static_cast<size_t>(w)];
      if (pw == pa || pw == pb || pw == pc) continue;
      ear = !in_triangle(pw, pa, pb, pc);
    }
    if (ear) {
      out.insert(out.end(), {a, b, c});
      left.erase(left.begin() + static_cast<long>(k));
      k = k == 0 ? 0 : k - 1;
      misses = 0;
    } else if (++misses >= m) {
      return Status::Error(StatusCode::InvalidMesh, "the polygon cannot be cut into triangles (degenerate)");
    } else {
      ++k;
    }
  }
  out.insert(out.end(), {left[0], left[1], left[2]});
  corners.insert(corners.end(), out.begin(), out.end());
  return Status::Success();
}

}  // namespace shellmaps
