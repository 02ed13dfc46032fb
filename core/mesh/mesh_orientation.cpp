#include "core/mesh/mesh_orientation.h"

#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/mesh/mesh_check_messages.h"

namespace shellmaps {
namespace {

struct HalfEdge {
  int lo, hi, face;
  bool forward;  // the face traverses lo -> hi
  bool operator<(const HalfEdge& o) const { return lo != o.lo ? lo < o.lo : (hi != o.hi ? hi < o.hi : face < o.face); }
};

bool usable(const TriMesh& mesh, int f) {
  const int n = mesh.num_vertices();
  const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
  return a >= 0 && b >= 0 && c >= 0 && a < n && b < n && c < n && a != b && b != c && a != c;
}

}  // namespace

void flip_face(TriMesh& mesh, int f) {
  std::swap(mesh.F(f, 1), mesh.F(f, 2));
  if (mesh.has_uv()) {
    std::swap(mesh.UV(f, 2), mesh.UV(f, 4));
    std::swap(mesh.UV(f, 3), mesh.UV(f, 5));
  }
}

OrientationRepair orient_faces(TriMesh& mesh) {
  OrientationRepair out;
  const int m = mesh.num_faces();
  std::vector<HalfEdge> he;
  he.reserve(3 * static_cast<size_t>(m));
  for (int f = 0; f < m; ++f) {
    if (!usable(mesh, f)) continue;
    for (int j = 0; j < 3; ++j) {
      const int a = mesh.F(f, j), b = mesh.F(f, (j + 1) % 3);
      he.push_back({std::min(a, b), std::max(a, b), f, a < b});
    }
  }
  std::sort(he.begin(), he.end());
  // Per face its (up to 3) neighbours across two-face edges, and whether the pair agrees.
  struct Link { int other; bool same_direction; int lo, hi; };
  std::vector<std::vector<Link>> links(static_cast<size_t>(m));
  std::vector<char> closed_face(static_cast<size_t>(m), 1);
  for (size_t i = 0; i < he.size();) {
    size_t j = i;
    while (j < he.size() && he[j].lo == he[i].lo && he[j].hi == he[i].hi) ++j;
    if (j - i == 2 && he[i].face != he[i + 1].face) {
      const bool same = he[i].forward == he[i + 1].forward;
      links[he[i].face].push_back({he[i + 1].face, same, he[i].lo, he[i].hi});
      links[he[i + 1].face].push_back({he[i].face, same, he[i].lo, he[i].hi});
    } else {
      for (size_t q = i; q < j; ++q) closed_face[he[q].face] = 0;
    }
    i = j;
  }
  // Breadth-first over each component: parity 1 = flipped relative to its first face.
  std::vector<int> comp(static_cast<size_t>(m), -1);
  std::vector<char> parity(static_cast<size_t>(m), 0);
  std::vector<char> turn(static_cast<size_t>(m), 0);  // per face: flipped at the end
  std::vector<int> queue;
  int nc = 0;
  for (int seed = 0; seed < m; ++seed) {
    if (comp[seed] >= 0 || !usable(mesh, seed)) continue;
    queue.assign(1, seed);
    comp[seed] = nc;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      for (const Link& l : links[f]) {
        const char want = static_cast<char>(parity[f] ^ (l.same_direction ? 1 : 0));
        if (comp[l.other] < 0) {
          comp[l.other] = nc;
          parity[l.other] = want;
          queue.push_back(l.other);
        } else if (parity[l.other] != want) {
          out.status = not_orientable_error(l.lo, l.hi, f, l.other);
          out.flipped_faces = out.minority_faces = out.inverted_components = 0;
          return out;
        }
      }
    }
    // Majority: keep the winding most faces have (a tie keeps the seed's, the lowest face).
    size_t flipped = 0;
    for (int f : queue) flipped += parity[f];
    const bool invert_parity = 2 * flipped > queue.size();
    bool closed = true;
    for (int f : queue) {
      turn[f] = static_cast<char>(parity[f] ^ (invert_parity ? 1 : 0));
      closed = closed && closed_face[f];
    }
    out.minority_faces += static_cast<int>(invert_parity ? queue.size() - flipped : flipped);
    if (closed) {  // signed volume with the majority winding (right-hand rule)
      double volume = 0;
      for (int f : queue) {
        const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
        Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose(), c = mesh.V.row(mesh.F(f, 2)).transpose();
        if (turn[f]) std::swap(b, c);
        volume += a.dot(b.cross(c));
      }
      if (volume < 0) {
        ++out.inverted_components;
        for (int f : queue) turn[f] ^= 1;
      }
    }
    ++nc;
  }
  for (int f = 0; f < m; ++f)
    if (turn[f]) {
      flip_face(mesh, f);
      ++out.flipped_faces;
    }
  return out;
}

}  // namespace shellmaps
