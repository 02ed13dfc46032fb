// Base crossings near a refusal (spec §5, §10).
#include "core/generation/base_crossing.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <Eigen/Geometry>

#include "core/geometry/exact_predicates.h"
#include "core/offset/extrusion_obstruction.h"

namespace shellmaps {
namespace {

// Per vertex: within `rings` vertex rings of `vertices`.
std::vector<char> near_vertices(const TriMesh& mesh, const std::vector<int>& vertices, int rings) {
  const int n = mesh.num_vertices();
  std::vector<char> near(static_cast<size_t>(n), 0);
  for (int p : vertices)
    if (p >= 0 && p < n) near[p] = 1;
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<char> grown = near;
    for (int f = 0; f < mesh.num_faces(); ++f)
      if (near[mesh.F(f, 0)] || near[mesh.F(f, 1)] || near[mesh.F(f, 2)])
        for (int c = 0; c < 3; ++c) grown[mesh.F(f, c)] = 1;
    near.swap(grown);
  }
  return near;
}

}  // namespace

std::array<int, 2> base_crossing_near(const TriMesh& mesh, const std::vector<int>& vertices, int rings,
                                      int max_faces) {
  const std::vector<char> near = near_vertices(mesh, vertices, rings);
  std::vector<int> faces;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (near[mesh.F(f, 0)] || near[mesh.F(f, 1)] || near[mesh.F(f, 2)]) faces.push_back(f);
  if (static_cast<int>(faces.size()) > max_faces) return {-1, -1};
  auto points = [&](int f) {
    return std::array<Eigen::Vector3d, 3>{mesh.V.row(mesh.F(f, 0)).transpose(), mesh.V.row(mesh.F(f, 1)).transpose(),
                                          mesh.V.row(mesh.F(f, 2)).transpose()};
  };
  auto ids = [&](int f) { return std::array<int, 3>{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)}; };
  for (size_t a = 0; a < faces.size(); ++a)
    for (size_t b = a + 1; b < faces.size(); ++b)
      if (triangles_intersect_improperly(points(faces[a]), ids(faces[a]), points(faces[b]), ids(faces[b])))
        return {faces[a], faces[b]};
  return {-1, -1};
}

Status name_base_crossing(const TriMesh& mesh, Status status) {
  if (status.ok() || status.code != StatusCode::InvalidMesh) return status;
  if (status.message.find("crosses itself") != std::string::npos) return status;
  std::vector<int> where;
  if (status.vertex >= 0 && status.vertex < mesh.num_vertices()) where.push_back(status.vertex);
  if (status.face >= 0 && status.face < mesh.num_faces())
    for (int c = 0; c < 3; ++c) where.push_back(mesh.F(status.face, c));
  if (where.empty()) return status;
  const std::array<int, 2> crossing = base_crossing_near(mesh, where);
  if (crossing[0] < 0) {
    // Two distinct vertices at one point near it (as `repair` leaves the copies of a split
    // non-manifold vertex or edge): the base touches itself there.
    const std::vector<char> near = near_vertices(mesh, where, 2);
    std::map<std::array<double, 3>, int> at;
    for (int v = 0; v < mesh.num_vertices(); ++v) at.emplace(std::array<double, 3>{mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)}, v);
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      if (!near[v]) continue;
      const int w = at.at({mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)});
      if (w == v) continue;
      char text[96];
      std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
      status.message += "; the base surface touches itself there: vertices " + std::to_string(w) + " and " +
                        std::to_string(v) + " are at the same point " + text +
                        " (copies of a non-manifold vertex or edge split apart), so no shell can be valid until "
                        "they are moved apart";
      return status;
    }
    return status;
  }
  // The fan that winds twice or more around its vertex, among the corners of the pair.
  std::string winds;
  for (int f : crossing)
    for (int c = 0; c < 3 && winds.empty(); ++c) {
      const int v = mesh.F(f, c);
      std::vector<int> fan;
      Eigen::Vector3d area = Eigen::Vector3d::Zero();
      for (int g = 0; g < mesh.num_faces(); ++g)
        if (mesh.F(g, 0) == v || mesh.F(g, 1) == v || mesh.F(g, 2) == v) {
          fan.push_back(g);
          const Eigen::Vector3d a = mesh.V.row(mesh.F(g, 0)), b = mesh.V.row(mesh.F(g, 1)), d = mesh.V.row(mesh.F(g, 2));
          area += (b - a).cross(d - a);
        }
      if (!(area.norm() > 0)) continue;
      const int w = std::abs(fan_winding(mesh, v, fan, area.normalized()));
      if (w >= 2)
        winds = "; the fan of vertex " + std::to_string(v) + " winds " + std::to_string(w) +
                " times around it, which no embedded fan does";
    }
  // Two distinct vertices at one point (as `repair` leaves the copies of a split non-manifold
  // vertex or edge): the faces touch there rather than cross.
  std::string touch;
  for (int c = 0; c < 3 && touch.empty(); ++c)
    for (int d = 0; d < 3 && touch.empty(); ++d) {
      const int u = mesh.F(crossing[0], c), w = mesh.F(crossing[1], d);
      if (u != w && mesh.V.row(u) == mesh.V.row(w))
        touch = "; they touch where vertices " + std::to_string(u) + " and " + std::to_string(w) +
                " are at the same point (copies of a non-manifold vertex or edge split apart)";
    }
  status.message += "; the base surface crosses itself there (faces " + std::to_string(crossing[0]) + " and " +
                    std::to_string(crossing[1]) + winds + touch +
                    "), so no shell can be valid until that is repaired (shellmap repair --self-intersections)";
  return status;
}

}  // namespace shellmaps
