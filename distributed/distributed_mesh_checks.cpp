// validate_for_shell (core/mesh/mesh_checks.cpp) over MPI ranks: per check each rank proposes its
// first violation, the proposals are gathered on every rank, and the first check with one names it.
#include "distributed/distributed_mesh_checks.h"

#include <algorithm>
#include <array>
#include <climits>
#include <string>
#include <unordered_map>

#include "core/base/disjoint_sets.h"
#include "core/mesh/mesh_check_messages.h"
#include "core/mesh/mesh_checks.h"
#include "distributed/edge_sides.h"
#include "distributed/rank_exchange.h"

namespace shellmaps {

namespace {

// The checks in validate_for_shell's order.
enum Check { NonFinite, OutOfRange, Repeated, ZeroArea, Duplicate, NonManifoldEdge, NonManifoldVertex, Inconsistent, Checks };

// A violation: ordered by (key0, key1) within its check (the serial first: lowest vertex, face
// or edge); p0, p1, p2 what its message needs.
struct Finding {
  long long key0 = LLONG_MAX, key1 = LLONG_MAX, p0 = -1, p1 = -1, p2 = -1;
  bool found() const { return key0 != LLONG_MAX; }
  void keep_lower(const Finding& o) {
    if (std::make_pair(o.key0, o.key1) < std::make_pair(key0, key1)) *this = o;
  }
};
constexpr int kFindingValues = 5;

Status message_of(Check check, const Finding& x) {
  switch (check) {
    case NonFinite: return non_finite_vertex_error(x.key0);
    case OutOfRange:
      return Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(x.key0) + " uses a vertex index outside its piece")
          .at_face(static_cast<int>(x.key0));
    case Repeated: return repeated_vertex_error(x.key0, x.p0, x.p1, x.p2);
    case ZeroArea: return zero_area_error(x.key0);
    case Duplicate: return duplicate_face_error(x.key0, x.p0);
    case NonManifoldEdge: return non_manifold_edge_error(x.key0, x.key1, x.p0);
    case NonManifoldVertex: return non_manifold_vertex_error(x.key0);
    default:
      // The orientation step runs before these checks and refuses a non-orientable mesh.
      return inconsistent_edge_error(x.key0, x.key1, std::to_string(x.p0) + " and " + std::to_string(x.p1), true)
          .at_face(static_cast<int>(x.p1));
  }
}

// Duplicates (same vertex set, at the directory of the lowest vertex) and non-manifold
// vertices (the faces around a vertex, at its directory, joined through shared edges).
void find_at_directories(MPI_Comm comm, const TriMesh& piece, const std::vector<long long>& gid,
                         const std::vector<long long>& face_gid, std::array<Finding, Checks>& mine) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  std::vector<std::vector<long long>> sets(static_cast<size_t>(ranks)), fans(static_cast<size_t>(ranks));
  for (int f = 0; f < piece.num_faces(); ++f) {
    if (!usable_face(piece, f)) continue;
    std::array<long long, 3> s{gid[piece.F(f, 0)], gid[piece.F(f, 1)], gid[piece.F(f, 2)]};
    for (int j = 0; j < 3; ++j)
      fans[static_cast<size_t>(s[j] % ranks)].insert(fans[static_cast<size_t>(s[j] % ranks)].end(),
                                                      {s[j], face_gid[f], s[(j + 1) % 3], s[(j + 2) % 3]});
    std::sort(s.begin(), s.end());
    sets[static_cast<size_t>(s[0] % ranks)].insert(sets[static_cast<size_t>(s[0] % ranks)].end(), {s[0], s[1], s[2], face_gid[f]});
  }
  std::vector<std::array<long long, 4>> got;
  for (const auto& from : exchange_with_ranks(comm, sets))
    for (size_t i = 0; i + 3 < from.size(); i += 4) got.push_back({from[i], from[i + 1], from[i + 2], from[i + 3]});
  std::sort(got.begin(), got.end());
  for (size_t i = 0; i < got.size();) {  // sorted: the first of a group is its lowest face
    size_t j = i + 1;
    for (; j < got.size() && std::equal(got[j].begin(), got[j].begin() + 3, got[i].begin()); ++j)
      mine[Duplicate].keep_lower({got[j][3], LLONG_MIN, got[i][3]});
    i = j;
  }
  got.clear();
  for (const auto& from : exchange_with_ranks(comm, fans))
    for (size_t i = 0; i + 3 < from.size(); i += 4) got.push_back({from[i], from[i + 1], from[i + 2], from[i + 3]});
  std::sort(got.begin(), got.end());
  std::unordered_map<long long, int> first_with;  // neighbour vertex -> the first face listing it
  for (size_t i = 0; i < got.size();) {
    size_t j = i;
    while (j < got.size() && got[j][0] == got[i][0]) ++j;
    DisjointSets fan(static_cast<int>(j - i));
    first_with.clear();
    for (size_t s = i; s < j; ++s)
      for (int c = 2; c < 4; ++c) {
        auto [it, fresh] = first_with.emplace(got[s][c], static_cast<int>(s - i));
        if (!fresh) fan.unite(it->second, static_cast<int>(s - i));
      }
    for (size_t s = i + 1; s < j; ++s)
      if (fan.find(static_cast<int>(s - i)) != fan.find(0)) {
        mine[NonManifoldVertex].keep_lower({got[i][0], LLONG_MIN});
        break;
      }
    i = j;
  }
}

}  // namespace

Status distributed_validate_for_shell(MPI_Comm comm, const TriMesh& piece, const std::vector<long long>& gid,
                                      const std::vector<long long>& face_gid) {
  std::array<Finding, Checks> mine;
  for (int v = 0; v < piece.num_vertices(); ++v)
    if (!piece.V.row(v).allFinite()) mine[NonFinite].keep_lower({gid[v], LLONG_MIN});
  for (int f = 0; f < piece.num_faces(); ++f) {
    bool in_range = true;
    for (int c = 0; c < 3; ++c) in_range = in_range && piece.F(f, c) >= 0 && piece.F(f, c) < piece.num_vertices();
    if (!in_range)
      mine[OutOfRange].keep_lower({face_gid[f], LLONG_MIN});
    else if (!usable_face(piece, f))
      mine[Repeated].keep_lower({face_gid[f], LLONG_MIN, gid[piece.F(f, 0)], gid[piece.F(f, 1)], gid[piece.F(f, 2)]});
    else if (has_zero_area(piece, f))
      mine[ZeroArea].keep_lower({face_gid[f], LLONG_MIN});
  }
  const std::vector<EdgeSide> sides = match_edge_sides(comm, piece, gid, face_gid);
  for (int f = 0; f < piece.num_faces(); ++f)
    for (int j = 0; j < 3 && usable_face(piece, f); ++j) {
      const EdgeSide& e = sides[static_cast<size_t>(3 * f + j)];
      const long long a = gid[piece.F(f, j)], b = gid[piece.F(f, (j + 1) % 3)];
      if (e.faces > 2) mine[NonManifoldEdge].keep_lower({std::min(a, b), std::max(a, b), e.faces});
      if (e.faces == 2 && e.same_direction)
        mine[Inconsistent].keep_lower({std::min(a, b), std::max(a, b), std::min(face_gid[f], e.other_face),
                                       std::max(face_gid[f], e.other_face)});
    }
  find_at_directories(comm, piece, gid, face_gid, mine);

  std::vector<long long> flat;
  for (const Finding& x : mine) flat.insert(flat.end(), {x.key0, x.key1, x.p0, x.p1, x.p2});
  const std::vector<long long> all = gather_on_every_rank(comm, flat);
  std::array<Finding, Checks> first;
  for (size_t i = 0; i + kFindingValues <= all.size(); i += kFindingValues) {
    const int check = static_cast<int>((i / kFindingValues) % Checks);
    first[check].keep_lower({all[i], all[i + 1], all[i + 2], all[i + 3], all[i + 4]});
  }
  for (int c = 0; c < Checks; ++c)
    if (first[c].found()) return message_of(static_cast<Check>(c), first[c]);
  return Status::Success();
}

}  // namespace shellmaps
