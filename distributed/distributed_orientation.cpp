// orient_faces (core/mesh/mesh_orientation.cpp) over MPI ranks: local components, joined across
// the piece boundaries into the components of the whole mesh on a small gathered graph.
#include "distributed/distributed_orientation.h"

#include <algorithm>
#include <array>
#include <climits>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "core/mesh/mesh_check_messages.h"
#include "distributed/edge_sides.h"
#include "distributed/rank_exchange.h"

namespace shellmaps {

namespace {

// An edge (global vertex ids) where the windings contradict each other, between two faces.
struct Contradiction {
  long long lo = LLONG_MAX, hi = LLONG_MAX, face = -1, other = -1;
  bool found() const { return face >= 0; }
  void keep_lower(const Contradiction& c) {
    if (c.found() && std::make_pair(c.lo, c.hi) < std::make_pair(lo, hi)) *this = c;
  }
  Status status() const { return not_orientable_error(lo, hi, face, other); }
};

// A component of this rank's faces (joined through edges whose two faces it holds), as the
// whole-mesh decision needs it: faces, those flipped against its seed (parity 1), closed or not,
// the signed volume of its parity-0 and parity-1 faces as given, and its lowest face.
constexpr int kNodeInts = 5;  // faces, ones, closed, lowest face, parity of the lowest face
constexpr int kNodeReals = 2; // volume of the parity-0 faces, of the parity-1 faces

}  // namespace

OrientationRepair distributed_orient_faces(MPI_Comm comm, TriMesh& piece, const std::vector<long long>& gid,
                                           const std::vector<long long>& face_gid) {
  OrientationRepair out;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const int nf = piece.num_faces();
  const std::vector<EdgeSide> sides = match_edge_sides(comm, piece, gid, face_gid);
  auto edge_of = [&](int f, int j) {
    const long long a = gid[piece.F(f, j)], b = gid[piece.F(f, (j + 1) % 3)];
    return std::make_pair(std::min(a, b), std::max(a, b));
  };

  // 1. Local components, breadth-first from the lowest row; parity relative to the seed.
  std::vector<int> comp(static_cast<size_t>(nf), -1), queue;
  std::vector<char> parity(static_cast<size_t>(nf), 0);
  std::vector<long long> node_ints;
  std::vector<double> node_reals;
  Contradiction local_bad;
  int nodes = 0;
  for (int seed = 0; seed < nf; ++seed) {
    if (comp[seed] >= 0 || !usable_face(piece, seed)) continue;
    queue.assign(1, seed);
    comp[seed] = nodes;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      for (int j = 0; j < 3; ++j) {
        const EdgeSide& e = sides[static_cast<size_t>(3 * f + j)];
        if (e.faces != 2 || e.other_rank != rank) continue;
        const char want = static_cast<char>(parity[f] ^ (e.same_direction ? 1 : 0));
        if (comp[e.other_local] < 0) {
          comp[e.other_local] = nodes;
          parity[e.other_local] = want;
          queue.push_back(e.other_local);
        } else if (parity[e.other_local] != want) {
          const auto [lo, hi] = edge_of(f, j);
          local_bad.keep_lower({lo, hi, face_gid[f], e.other_face});
        }
      }
    }
    long long ones = 0, closed = 1, lowest = LLONG_MAX, lowest_parity = 0;
    double volume[2] = {0, 0};
    for (int f : queue) {
      ones += parity[f];
      for (int j = 0; j < 3; ++j) closed = closed && sides[static_cast<size_t>(3 * f + j)].faces == 2;
      if (face_gid[f] < lowest) {
        lowest = face_gid[f];
        lowest_parity = parity[f];
      }
      const Eigen::Vector3d a = piece.V.row(piece.F(f, 0)).transpose(), b = piece.V.row(piece.F(f, 1)).transpose(),
                            c = piece.V.row(piece.F(f, 2)).transpose();
      volume[parity[f] ? 1 : 0] += a.dot(b.cross(c));
    }
    node_ints.insert(node_ints.end(), {static_cast<long long>(queue.size()), ones, closed, lowest, lowest_parity});
    node_reals.insert(node_reals.end(), {volume[0], volume[1]});
    ++nodes;
  }

  // 2. The graph of every rank's components, on every rank: nodes, and the two halves of each
  // link across a piece boundary (faces, edge, node, parity of the face, same direction).
  std::vector<int> first;
  const std::vector<long long> all_ints = gather_on_every_rank(comm, node_ints, &first);
  const std::vector<double> all_reals = gather_on_every_rank(comm, node_reals);
  const int my_first = first[rank] / kNodeInts, total = static_cast<int>(all_ints.size()) / kNodeInts;
  std::vector<long long> halves;
  for (int f = 0; f < nf; ++f)
    for (int j = 0; j < 3 && comp[f] >= 0; ++j) {
      const EdgeSide& e = sides[static_cast<size_t>(3 * f + j)];
      if (e.faces != 2 || e.other_rank == rank) continue;
      const auto [lo, hi] = edge_of(f, j);
      halves.insert(halves.end(), {std::min(face_gid[f], e.other_face), std::max(face_gid[f], e.other_face), lo, hi,
                                   static_cast<long long>(my_first + comp[f]), parity[f], e.same_direction ? 1LL : 0LL});
    }
  const std::vector<long long> all_halves = gather_on_every_rank(comm, halves);
  const std::vector<long long> bad_ranks =
      gather_on_every_rank(comm, std::vector<long long>{local_bad.lo, local_bad.hi, local_bad.face, local_bad.other});
  Contradiction bad;
  for (size_t i = 0; i + 3 < bad_ranks.size(); i += 4)
    bad.keep_lower({bad_ranks[i], bad_ranks[i + 1], bad_ranks[i + 2], bad_ranks[i + 3]});

  // Links: flip(a) xor flip(b) must equal `relation` (both faces turned alike when they run the
  // edge oppositely, relative to their components' seeds).
  struct Link { int other; char relation; long long lo, hi, face, other_face; };
  std::vector<std::vector<Link>> links(static_cast<size_t>(total));
  {
    std::vector<std::array<long long, 7>> h;
    for (size_t i = 0; i + 6 < all_halves.size(); i += 7)
      h.push_back({all_halves[i], all_halves[i + 1], all_halves[i + 2], all_halves[i + 3], all_halves[i + 4],
                   all_halves[i + 5], all_halves[i + 6]});
    std::sort(h.begin(), h.end());
    for (size_t i = 0; i + 1 < h.size(); ++i) {
      if (h[i][0] != h[i + 1][0] || h[i][1] != h[i + 1][1] || h[i][2] != h[i + 1][2] || h[i][3] != h[i + 1][3]) continue;
      const char relation = static_cast<char>(h[i][6] ^ h[i][5] ^ h[i + 1][5]);
      const int a = static_cast<int>(h[i][4]), b = static_cast<int>(h[i + 1][4]);
      links[a].push_back({b, relation, h[i][2], h[i][3], h[i][0], h[i][1]});
      links[b].push_back({a, relation, h[i][2], h[i][3], h[i][0], h[i][1]});
      ++i;
    }
  }

  // 3. Components of the whole mesh over the graph; per component the serial decision.
  std::vector<int> whole(static_cast<size_t>(total), -1);
  std::vector<char> node_parity(static_cast<size_t>(total), 0), node_flip(static_cast<size_t>(total), 0);
  auto ints = [&](int node, int i) { return all_ints[static_cast<size_t>(kNodeInts) * node + i]; };
  auto reals = [&](int node, int i) { return all_reals[static_cast<size_t>(kNodeReals) * node + i]; };
  int components = 0;
  for (int seed = 0; seed < total && !bad.found(); ++seed) {
    if (whole[seed] >= 0) continue;
    std::vector<int> members(1, seed);
    whole[seed] = components;
    for (size_t q = 0; q < members.size(); ++q)
      for (const Link& l : links[members[q]]) {
        const char want = static_cast<char>(node_parity[members[q]] ^ l.relation);
        if (whole[l.other] < 0) {
          whole[l.other] = components;
          node_parity[l.other] = want;
          members.push_back(l.other);
        } else if (node_parity[l.other] != want) {
          bad.keep_lower({l.lo, l.hi, l.face, l.other_face});
        }
      }
    ++components;
    // The lowest face's winding relative to the component's root, the faces against it, closed.
    int lowest_node = seed;
    for (int m : members)
      if (ints(m, 3) < ints(lowest_node, 3)) lowest_node = m;
    const char s = static_cast<char>(node_parity[lowest_node] ^ ints(lowest_node, 4));
    long long size = 0, against = 0;
    bool closed = true;
    for (int m : members) {
      size += ints(m, 0);
      against += (node_parity[m] ^ s) ? ints(m, 0) - ints(m, 1) : ints(m, 1);
      closed = closed && ints(m, 2);
    }
    const bool invert = 2 * against > size;  // keep the majority (a tie keeps the lowest face's)
    out.minority_faces += static_cast<int>(invert ? size - against : against);
    double volume = 0;
    for (int m : members) {
      node_flip[m] = static_cast<char>(node_parity[m] ^ s ^ (invert ? 1 : 0));
      volume += node_flip[m] ? reals(m, 1) - reals(m, 0) : reals(m, 0) - reals(m, 1);
    }
    if (closed && volume < 0) {  // turned outward (right-hand rule)
      ++out.inverted_components;
      for (int m : members) node_flip[m] ^= 1;
    }
  }
  if (bad.found()) {
    out = OrientationRepair();
    out.status = bad.status();
    return out;
  }
  for (int m = 0; m < total; ++m) out.flipped_faces += static_cast<int>(node_flip[m] ? ints(m, 0) - ints(m, 1) : ints(m, 1));

  // 4. This rank's faces: flipped when their component's turn and their own parity say so.
  for (int f = 0; f < nf; ++f)
    if (comp[f] >= 0 && (node_flip[my_first + comp[f]] ^ parity[f])) flip_face(piece, f);
  return out;
}

}  // namespace shellmaps
