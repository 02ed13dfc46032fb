// Base crossings near a refusal (spec §5, §10).
#include "core/generation/base_crossing.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <Eigen/Geometry>

#include "core/geometry/exact_predicates.h"
#include "core/mesh/crossing_cut.h"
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

// Faces a and b cross (sharing only corners by id is not crossing).
bool faces_cross(const TriMesh& mesh, int a, int b) {
  auto points = [&](int f) {
    return std::array<Eigen::Vector3d, 3>{mesh.V.row(mesh.F(f, 0)).transpose(), mesh.V.row(mesh.F(f, 1)).transpose(),
                                          mesh.V.row(mesh.F(f, 2)).transpose()};
  };
  auto ids = [&](int f) { return std::array<int, 3>{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)}; };
  return triangles_intersect_improperly(points(a), ids(a), points(b), ids(b));
}

}  // namespace

std::array<int, 2> base_crossing_near(const TriMesh& mesh, const std::vector<int>& vertices, int rings,
                                      int max_faces) {
  const std::vector<char> near = near_vertices(mesh, vertices, rings);
  std::vector<int> faces;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (near[mesh.F(f, 0)] || near[mesh.F(f, 1)] || near[mesh.F(f, 2)]) faces.push_back(f);
  if (static_cast<int>(faces.size()) > max_faces) return {-1, -1};
  for (size_t a = 0; a < faces.size(); ++a)
    for (size_t b = a + 1; b < faces.size(); ++b)
      if (faces_cross(mesh, faces[a], faces[b])) return {faces[a], faces[b]};
  return {-1, -1};
}

std::array<int, 2> base_crossing_anywhere(const TriMesh& mesh, const std::vector<char>& first_at, int max_faces) {
  const std::vector<char> flagged = crossing_faces(mesh);
  std::vector<int> faces;  // the flagged faces, those with a corner first_at marks first
  for (int pass = 0; pass < 2; ++pass)
    for (int f = 0; f < static_cast<int>(flagged.size()); ++f) {
      bool at = false;
      for (int c = 0; c < 3; ++c) at = at || (mesh.F(f, c) < static_cast<int>(first_at.size()) && first_at[mesh.F(f, c)]);
      if (flagged[f] && at == (pass == 0)) faces.push_back(f);
    }
  if (static_cast<int>(faces.size()) > max_faces) return {-1, -1};
  for (size_t a = 0; a < faces.size(); ++a)
    for (size_t b = a + 1; b < faces.size(); ++b)
      if (faces_cross(mesh, faces[a], faces[b])) return {faces[a], faces[b]};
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
  std::array<int, 2> crossing = base_crossing_near(mesh, where);
  bool elsewhere = false;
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
    // Not near the refusal: another part of the base may pass through it (the start fails at
    // the first face it meets, which need not be one of the crossing pair).
    crossing = base_crossing_anywhere(mesh, near);
    if (crossing[0] < 0) return status;
    elsewhere = true;  // unless one face of the pair is at the refusal
    for (int f : crossing)
      for (int c = 0; c < 3; ++c) elsewhere = elsewhere && !near[mesh.F(f, c)];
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
  status.message += std::string("; the base surface crosses itself ") + (elsewhere ? "" : "there ") + "(faces " +
                    std::to_string(crossing[0]) + " and " + std::to_string(crossing[1]) + winds + touch +
                    "), so no shell can be valid until that is repaired (generate --repair, or shellmap repair "
                    "--self-intersections)";
  return status;
}

}  // namespace shellmaps
