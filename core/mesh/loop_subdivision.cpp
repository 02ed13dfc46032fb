#include "core/mesh/loop_subdivision.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/edge_key.h"

namespace shellmaps {

namespace {

struct Side {
  std::uint64_t key;
  int face;
  int corner;
};

// One level. Returns false (and fills *status) on input it cannot subdivide.
bool subdivide_once(const TriMesh& in, TriMesh& out, Status* status) {
  const int n = in.num_vertices();
  const int m = in.num_faces();
  for (int f = 0; f < m; ++f) {
    for (int k = 0; k < 3; ++k)
      if (in.F(f, k) < 0 || in.F(f, k) >= n) {
        if (status)
          *status = Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(f) + " uses vertex index " +
                                                               std::to_string(in.F(f, k)) + ", outside [0, " +
                                                               std::to_string(n) + ")")
                        .at_face(f);
        return false;
      }
    if (in.F(f, 0) == in.F(f, 1) || in.F(f, 1) == in.F(f, 2) || in.F(f, 2) == in.F(f, 0)) {
      if (status)
        *status = Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(f) + " repeats a vertex").at_face(f);
      return false;
    }
  }
  std::vector<Side> sides;
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      sides.push_back({edge_key(in.F(f, k), in.F(f, (k + 1) % 3)), f, k});
    }
  std::sort(sides.begin(), sides.end(),
            [](const Side& x, const Side& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });

  // Edge table: endpoints, opposite vertices (-1 on the boundary), and per face side its edge.
  std::vector<std::array<int, 4>> edges;  // a, b, opposite 0, opposite 1
  std::vector<int> side_edge(static_cast<size_t>(3) * static_cast<size_t>(m), -1);
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const int a = static_cast<int>(sides[i].key >> 32), b = static_cast<int>(sides[i].key & 0xffffffffu);
    if (j - i > 2) {
      if (status)
        *status = Status::Error(StatusCode::InvalidMesh, "edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                                             ") is shared by " + std::to_string(j - i) +
                                                             " faces (non-manifold)")
                      .at_edge(a, b);
      return false;
    }
    std::array<int, 4> e{a, b, -1, -1};
    for (size_t k = i; k < j; ++k) {
      e[2 + (k - i)] = in.F(sides[k].face, (sides[k].corner + 2) % 3);
      side_edge[3 * sides[k].face + sides[k].corner] = static_cast<int>(edges.size());
    }
    edges.push_back(e);
    i = j;
  }
  const int ne = static_cast<int>(edges.size());

  // Vertex rule: sums of all neighbours and of boundary neighbours.
  out.V.resize(n + ne, 3);
  std::vector<int> valence(static_cast<size_t>(n), 0), boundary_valence(static_cast<size_t>(n), 0);
  MatrixX3d nsum = MatrixX3d::Zero(n, 3), bsum = MatrixX3d::Zero(n, 3);
  for (const auto& e : edges) {
    ++valence[e[0]];
    ++valence[e[1]];
    nsum.row(e[0]) += in.V.row(e[1]);
    nsum.row(e[1]) += in.V.row(e[0]);
    if (e[3] < 0) {
      ++boundary_valence[e[0]];
      ++boundary_valence[e[1]];
      bsum.row(e[0]) += in.V.row(e[1]);
      bsum.row(e[1]) += in.V.row(e[0]);
    }
  }
  const double pi = std::acos(-1.0);
  for (int v = 0; v < n; ++v) {
    if (boundary_valence[v] > 0) {
      // Boundary (crease) rule; with more than two boundary neighbours (a pinched
      // boundary) their mean takes the place of the two.
      out.V.row(v) = 0.75 * in.V.row(v) + 0.25 * bsum.row(v) / boundary_valence[v];
    } else if (valence[v] > 0) {
      const double k = valence[v];
      const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * pi / k);
      const double beta = (5.0 / 8.0 - c * c) / k;
      out.V.row(v) = (1.0 - k * beta) * in.V.row(v) + beta * nsum.row(v);
    } else {
      out.V.row(v) = in.V.row(v);  // isolated vertex: kept where it is
    }
  }
  for (int i = 0; i < ne; ++i) {
    const auto& e = edges[i];
    if (e[3] < 0)
      out.V.row(n + i) = 0.5 * (in.V.row(e[0]) + in.V.row(e[1]));
    else
      out.V.row(n + i) = 0.375 * (in.V.row(e[0]) + in.V.row(e[1])) + 0.125 * (in.V.row(e[2]) + in.V.row(e[3]));
  }

  // Faces: corner triangles then the middle one, same orientation as the parent.
  const bool uv = in.has_uv();
  out.F.resize(4 * m, 3);
  out.UV.resize(uv ? 4 * m : 0, 6);
  for (int f = 0; f < m; ++f) {
    const int a = in.F(f, 0), b = in.F(f, 1), c = in.F(f, 2);
    const int ab = n + side_edge[3 * f + 0], bc = n + side_edge[3 * f + 1], ca = n + side_edge[3 * f + 2];
    out.F.row(4 * f + 0) << a, ab, ca;
    out.F.row(4 * f + 1) << b, bc, ab;
    out.F.row(4 * f + 2) << c, ca, bc;
    out.F.row(4 * f + 3) << ab, bc, ca;
    if (uv) {
      const Eigen::Vector2d ua(in.UV(f, 0), in.UV(f, 1)), ub(in.UV(f, 2), in.UV(f, 3)), uc(in.UV(f, 4), in.UV(f, 5));
      const Eigen::Vector2d uab = 0.5 * (ua + ub), ubc = 0.5 * (ub + uc), uca = 0.5 * (uc + ua);
      auto put = [&](int row, const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
        out.UV.row(row) << p[0], p[1], q[0], q[1], r[0], r[1];
      };
      put(4 * f + 0, ua, uab, uca);
      put(4 * f + 1, ub, ubc, uab);
      put(4 * f + 2, uc, uca, ubc);
      put(4 * f + 3, uab, ubc, uca);
    }
  }
  return true;
}

}  // namespace

TriMesh loop_subdivide(const TriMesh& mesh, int levels, Status* status) {
  if (status) *status = Status::Success();
  if (levels < 0) {
    if (status) *status = Status::Error(StatusCode::InvalidArgument, "levels must be >= 0, got " + std::to_string(levels));
    return mesh;
  }
  TriMesh cur = mesh;
  for (int l = 0; l < levels; ++l) {
    TriMesh next;
    if (!subdivide_once(cur, next, status)) return mesh;
    cur = std::move(next);
  }
  return cur;
}

}  // namespace shellmaps
