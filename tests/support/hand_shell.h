#pragma once
// A one-or-more-layer Shell built by hand from a base mesh and the positions of its
// layers, independent of core/shell_generation: tets of the spec §2 split, each oriented
// so that its volume on the detached right prism (base face raised along its normal) is
// positive. For the validity tests (tests/core/shell_intersections_test.cpp and others).
#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/shell/shell.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps::test {

inline double hand_volume6(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                           const Eigen::Vector3d& d) {
  return (b - a).cross(c - a).dot(d - a);
}

// layers[l] (l = 1..k) holds the n x 3 positions of layer l; layer 0 is mesh.V.
inline Shell hand_shell(const TriMesh& mesh, const std::vector<MatrixX3d>& layers) {
  Shell s;
  const int n = mesh.num_vertices(), F = mesh.num_faces(), k = static_cast<int>(layers.size());
  s.base_vertices = n;
  s.base_faces = F;
  s.layers = k;
  s.X.resize(static_cast<Eigen::Index>(k + 1) * n, 3);
  s.X.topRows(n) = mesh.V;
  for (int l = 1; l <= k; ++l) s.X.middleRows(static_cast<Eigen::Index>(l) * n, n) = layers[l - 1];
  s.T.resize(3 * k * F, 4);
  s.prism_id.resize(3 * k * F);
  s.layer.resize(3 * k * F);
  for (int l = 0; l < k; ++l)
    for (int f = 0; f < F; ++f) {
      std::array<int, 3> v{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
      const Eigen::Vector3d p0 = mesh.V.row(v[0]), p1 = mesh.V.row(v[1]), p2 = mesh.V.row(v[2]);
      const Eigen::Vector3d nrm = (p1 - p0).cross(p2 - p0).normalized();
      std::sort(v.begin(), v.end());
      const int a = v[0], b = v[1], c = v[2];
      // (vertex, up) corners of the three tets (spec §2).
      const std::array<std::array<std::pair<int, int>, 4>, 3> tets{{{{{a, 0}, {b, 0}, {c, 0}, {c, 1}}},
                                                                     {{{a, 0}, {b, 0}, {b, 1}, {c, 1}}},
                                                                     {{{a, 0}, {a, 1}, {b, 1}, {c, 1}}}}};
      for (int j = 0; j < 3; ++j) {
        std::array<int, 4> id;
        std::array<Eigen::Vector3d, 4> ref;
        for (int q = 0; q < 4; ++q) {
          const auto [vi, up] = tets[j][q];
          id[q] = (l + up) * n + vi;
          ref[q] = mesh.V.row(vi).transpose() + up * nrm;
        }
        if (hand_volume6(ref[0], ref[1], ref[2], ref[3]) < 0) std::swap(id[0], id[1]);
        const int t = 3 * (l * F + f) + j;
        s.T.row(t) << id[0], id[1], id[2], id[3];
        s.prism_id(t) = f;
        s.layer(t) = l;
      }
    }
  return s;
}

}  // namespace shellmaps::test
