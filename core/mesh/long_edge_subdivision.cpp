// Red-green refinement of long edges (spec §8).
#include "core/mesh/long_edge_subdivision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/base/edge_key.h"

namespace shellmaps {
namespace {

struct Origin {
  std::array<int, 3> id{-1, -1, -1};
  std::array<double, 3> w{0, 0, 0};
};

// The midpoint's origin: half of each endpoint's combination, merged by input id; at most
// three ids occur (both endpoints lie in one input triangle), more are trimmed to the largest.
Origin mid_origin(const Origin& a, const Origin& b) {
  std::array<int, 6> id{};
  std::array<double, 6> w{};
  int n = 0;
  for (const Origin* o : {&a, &b})
    for (int k = 0; k < 3; ++k) {
      if (o->id[k] < 0) continue;
      int j = 0;
      while (j < n && id[j] != o->id[k]) ++j;
      if (j == n) {
        id[n] = o->id[k];
        w[n++] = 0;
      }
      w[j] += 0.5 * o->w[k];
    }
  // Largest weight first (ties to the lower id), by insertion over at most six entries.
  int order[6] = {0, 1, 2, 3, 4, 5};
  for (int a = 1; a < n; ++a)
    for (int b = a; b > 0; --b) {
      const int x = order[b], y = order[b - 1];
      if (!(w[x] > w[y] || (w[x] == w[y] && id[x] < id[y]))) break;
      order[b] = y;
      order[b - 1] = x;
    }
  Origin m;
  double sum = 0;
  for (int k = 0; k < std::min(n, 3); ++k) sum += w[order[k]];
  for (int k = 0; k < std::min(n, 3); ++k) {
    m.id[k] = id[order[k]];
    m.w[k] = w[order[k]] / sum;
  }
  return m;
}

}  // namespace

SubdividedMesh subdivide_long_edges(const MatrixX3d& V, const MatrixX3i& F, double tolerance, long long max_triangles) {
  SubdividedMesh r;
  if (!(tolerance > 0) || !std::isfinite(tolerance)) {
    r.status = Status::Error(StatusCode::InvalidArgument,
                             "edge tolerance must be a positive length, got " + std::to_string(tolerance));
    return r;
  }
  const int n = static_cast<int>(V.rows());
  for (int f = 0; f < F.rows(); ++f)
    for (int j = 0; j < 3; ++j)
      if (F(f, j) < 0 || F(f, j) >= n) {
        r.status = Status::Error(StatusCode::InvalidArgument, "face " + std::to_string(f) + " has vertex index " +
                                                                  std::to_string(F(f, j)) + " out of range [0, " +
                                                                  std::to_string(n) + ")")
                       .at_face(f);
        return r;
      }
  std::vector<Eigen::Vector3d> pos(n);
  std::vector<Origin> origin(n);
  for (int i = 0; i < n; ++i) {
    pos[i] = V.row(i).transpose();
    origin[i].id[0] = i;
    origin[i].w[0] = 1.0;
  }
  std::vector<std::array<int, 3>> tris(F.rows());
  std::vector<int> tri_face(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    tris[f] = {F(f, 0), F(f, 1), F(f, 2)};
    tri_face[f] = f;
  }
  const double tol2 = tolerance * tolerance;
  auto too_long = [&](int a, int b) { return (pos[a] - pos[b]).squaredNorm() > tol2; };

  for (;;) {
    std::unordered_map<std::uint64_t, int> mid;  // split edge (lo, hi) -> midpoint vertex
    auto key = [](int a, int b) { return edge_key(a, b); };
    for (const auto& t : tris)
      for (int e = 0; e < 3; ++e) {
        const int a = t[e], b = t[(e + 1) % 3];
        if (too_long(a, b) && !mid.count(key(a, b))) {
          mid.emplace(key(a, b), static_cast<int>(pos.size()));
          pos.push_back(0.5 * (pos[a] + pos[b]));
          origin.push_back(mid_origin(origin[a], origin[b]));
        }
      }
    if (mid.empty()) break;
    ++r.rounds;
    std::vector<std::array<int, 3>> next;
    std::vector<int> next_face;
    next.reserve(tris.size() * 2);
    next_face.reserve(tris.size() * 2);
    for (size_t ti = 0; ti < tris.size(); ++ti) {
      const auto& t = tris[ti];
      int m[3], count = 0;
      for (int e = 0; e < 3; ++e) {
        auto it = mid.find(key(t[e], t[(e + 1) % 3]));
        m[e] = it == mid.end() ? -1 : it->second;
        count += m[e] >= 0;
      }
      if (count == 0) {
        next.push_back(t);
      } else if (count == 3) {
        next.push_back({t[0], m[0], m[2]});
        next.push_back({m[0], t[1], m[1]});
        next.push_back({m[2], m[1], t[2]});
        next.push_back({m[0], m[1], m[2]});
      } else {
        // Rotate the corners so that, for one split, edge 0 is split; for two, edge 2 is not.
        int rot = 0;
        for (int k = 0; k < 3; ++k)
          if ((count == 1 && m[k] >= 0) || (count == 2 && m[(k + 2) % 3] < 0)) rot = k;
        const int v0 = t[rot], v1 = t[(rot + 1) % 3], v2 = t[(rot + 2) % 3];
        const int m0 = m[rot], m1 = m[(rot + 1) % 3];
        if (count == 1) {
          next.push_back({v0, m0, v2});
          next.push_back({m0, v1, v2});
        } else {
          next.push_back({m0, v1, m1});
          if ((pos[v0] - pos[m1]).squaredNorm() <= (pos[m0] - pos[v2]).squaredNorm()) {
            next.push_back({v0, m0, m1});
            next.push_back({v0, m1, v2});
          } else {
            next.push_back({v0, m0, v2});
            next.push_back({m0, m1, v2});
          }
        }
      }
      next_face.resize(next.size(), tri_face[ti]);
      if (static_cast<long long>(next.size()) > max_triangles) {
        r.status = Status::Error(StatusCode::InvalidArgument,
                                 "edge tolerance " + std::to_string(tolerance) + " would make more than " +
                                     std::to_string(max_triangles) + " triangles; choose a larger tolerance");
        return r;
      }
    }
    tris.swap(next);
    tri_face.swap(next_face);
  }

  const int nv = static_cast<int>(pos.size());
  r.V.resize(nv, 3);
  r.origin.ids.resize(nv, 3);
  r.origin.weights.resize(nv, 3);
  r.origin.nearest.resize(nv);
  for (int i = 0; i < nv; ++i) {
    r.V.row(i) = pos[i].transpose();
    for (int k = 0; k < 3; ++k) {
      r.origin.ids(i, k) = origin[i].id[k];
      r.origin.weights(i, k) = origin[i].w[k];
    }
    r.origin.nearest[i] = origin[i].id[0];  // sorted by weight, largest first
  }
  r.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  r.face_origin.resize(static_cast<Eigen::Index>(tris.size()));
  for (size_t f = 0; f < tris.size(); ++f) {
    for (int k = 0; k < 3; ++k) r.F(static_cast<Eigen::Index>(f), k) = tris[f][k];
    r.face_origin[static_cast<Eigen::Index>(f)] = tri_face[f];
  }
  return r;
}

}  // namespace shellmaps
