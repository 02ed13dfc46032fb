#include "distributed/edge_sides.h"

#include <algorithm>
#include <array>

#include "distributed/rank_exchange.h"

namespace shellmaps {

namespace {

// The directory rank of edge (lo, hi): a mix of both ids, so that the edges of one vertex spread.
int directory_of(long long lo, long long hi, int ranks) {
  unsigned long long x = static_cast<unsigned long long>(lo) * 0x9E3779B97F4A7C15ull ^ static_cast<unsigned long long>(hi);
  x ^= x >> 29;
  return static_cast<int>(x % static_cast<unsigned long long>(ranks));
}

}  // namespace

bool usable_face(const TriMesh& piece, int f) {
  const int n = piece.num_vertices(), a = piece.F(f, 0), b = piece.F(f, 1), c = piece.F(f, 2);
  return a >= 0 && b >= 0 && c >= 0 && a < n && b < n && c < n && a != b && b != c && a != c;
}

std::vector<EdgeSide> match_edge_sides(MPI_Comm comm, const TriMesh& piece, const std::vector<long long>& gid,
                                       const std::vector<long long>& face_gid) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const int nf = piece.num_faces();
  // 1. Every side to its edge's directory: lo, hi, face id, forward, side.
  std::vector<std::vector<long long>> to_dir(static_cast<size_t>(ranks));
  for (int f = 0; f < nf; ++f) {
    if (!usable_face(piece, f)) continue;
    for (int j = 0; j < 3; ++j) {
      const long long a = gid[piece.F(f, j)], b = gid[piece.F(f, (j + 1) % 3)];
      const long long lo = std::min(a, b), hi = std::max(a, b);
      auto& out = to_dir[static_cast<size_t>(directory_of(lo, hi, ranks))];
      out.insert(out.end(), {lo, hi, face_gid[f], a < b ? 1LL : 0LL, 3LL * f + j});
    }
  }
  const std::vector<std::vector<long long>> at_dir = exchange_with_ranks(comm, to_dir);
  // 2. The directory groups the sides by edge (faces by id) and answers each side.
  struct Side { long long lo, hi, face, forward, side; int rank; };
  std::vector<Side> sides;
  for (int q = 0; q < ranks; ++q)
    for (size_t i = 0; i + 4 < at_dir[q].size(); i += 5)
      sides.push_back({at_dir[q][i], at_dir[q][i + 1], at_dir[q][i + 2], at_dir[q][i + 3], at_dir[q][i + 4], q});
  std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
    return std::array<long long, 3>{a.lo, a.hi, a.face} < std::array<long long, 3>{b.lo, b.hi, b.face};
  });
  std::vector<std::vector<long long>> back(static_cast<size_t>(ranks));  // side, faces, other, rank, row, same
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) ++j;
    const long long count = static_cast<long long>(j - i);
    for (size_t s = i; s < j; ++s) {
      const Side* o = count == 2 ? &sides[s == i ? i + 1 : i] : nullptr;
      back[static_cast<size_t>(sides[s].rank)].insert(
          back[static_cast<size_t>(sides[s].rank)].end(),
          {sides[s].side, count, o ? o->face : -1, o ? o->rank : -1, o ? o->side / 3 : -1,
           o && o->forward == sides[s].forward ? 1LL : 0LL});
    }
    i = j;
  }
  const std::vector<std::vector<long long>> got = exchange_with_ranks(comm, back);
  std::vector<EdgeSide> out(static_cast<size_t>(3) * nf);
  for (const auto& from : got)
    for (size_t i = 0; i + 5 < from.size(); i += 6) {
      EdgeSide& e = out[static_cast<size_t>(from[i])];
      e.faces = static_cast<int>(from[i + 1]);
      e.other_face = from[i + 2];
      e.other_rank = static_cast<int>(from[i + 3]);
      e.other_local = static_cast<int>(from[i + 4]);
      e.same_direction = from[i + 5] != 0;
    }
  return out;
}

}  // namespace shellmaps
