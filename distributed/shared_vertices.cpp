#include "distributed/shared_vertices.h"

#include <algorithm>
#include <unordered_map>

#include "distributed/rank_exchange.h"

namespace shellmaps {

SharedVertices find_shared_vertices(MPI_Comm comm, const std::vector<long long>& gid) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  SharedVertices out;
  out.with.resize(static_cast<size_t>(ranks));
  if (ranks == 1) return out;
  // 1. Every global id to its directory rank; 2. the directory sends each holder the others.
  std::vector<std::vector<long long>> to_dir(static_cast<size_t>(ranks));
  for (long long g : gid) to_dir[static_cast<size_t>(g % ranks)].push_back(g);
  const std::vector<std::vector<long long>> at_dir = exchange_with_ranks(comm, to_dir);
  std::unordered_map<long long, std::vector<int>> holders;
  for (int q = 0; q < ranks; ++q)
    for (long long g : at_dir[q]) holders[g].push_back(q);
  std::vector<std::vector<long long>> back(static_cast<size_t>(ranks));  // pairs (g, other holder)
  for (const auto& [g, hs] : holders)
    if (hs.size() > 1)
      for (int a : hs)
        for (int b : hs)
          if (a != b) {
            back[a].push_back(g);
            back[a].push_back(b);
          }
  const std::vector<std::vector<long long>> got = exchange_with_ranks(comm, back);
  std::unordered_map<long long, int> local;
  for (size_t v = 0; v < gid.size(); ++v) local[gid[v]] = static_cast<int>(v);
  for (int q = 0; q < ranks; ++q)
    for (size_t j = 0; j + 1 < got[q].size(); j += 2)
      out.with[static_cast<size_t>(got[q][j + 1])].push_back(local.at(got[q][j]));
  for (auto& list : out.with) {
    std::sort(list.begin(), list.end(), [&](int a, int b) { return gid[a] < gid[b]; });
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return out;
}

void agree_on_shared_flags(MPI_Comm comm, const SharedVertices& shared, std::vector<char>& flags) {
  const int ranks = static_cast<int>(shared.with.size());
  if (ranks <= 1) return;
  std::vector<std::vector<long long>> send(static_cast<size_t>(ranks));
  for (int q = 0; q < ranks; ++q)
    for (int v : shared.with[q]) send[q].push_back(flags[v]);
  const std::vector<std::vector<long long>> recv = exchange_with_ranks(comm, send);
  for (int q = 0; q < ranks; ++q)
    for (size_t j = 0; j < recv[q].size(); ++j) {
      char& f = flags[shared.with[q][j]];
      f = std::max(f, static_cast<char>(recv[q][j]));
    }
}

TriMesh piece_with_halo(MPI_Comm comm, const TriMesh& piece, const std::vector<long long>& gid,
                        const SharedVertices& shared) {
  const int ranks = static_cast<int>(shared.with.size()), n = piece.num_vertices();
  TriMesh out;
  out.V = piece.V;
  out.F = piece.F;
  if (ranks <= 1) return out;
  // A face goes to every rank that holds one of its vertices: 3 global ids and 9 coordinates.
  std::vector<std::vector<char>> shared_with(static_cast<size_t>(ranks), std::vector<char>(static_cast<size_t>(n), 0));
  for (int q = 0; q < ranks; ++q)
    for (int v : shared.with[q]) shared_with[q][v] = 1;
  std::vector<std::vector<double>> send(static_cast<size_t>(ranks));
  for (int q = 0; q < ranks; ++q)
    for (int f = 0; f < piece.num_faces(); ++f) {
      if (!shared_with[q][piece.F(f, 0)] && !shared_with[q][piece.F(f, 1)] && !shared_with[q][piece.F(f, 2)]) continue;
      for (int c = 0; c < 3; ++c) send[q].push_back(static_cast<double>(gid[piece.F(f, c)]));  // exact below 2^53
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) send[q].push_back(piece.V(piece.F(f, c), d));
    }
  const std::vector<std::vector<double>> recv = exchange_with_ranks(comm, send);
  std::unordered_map<long long, int> local;
  for (int v = 0; v < n; ++v) local[gid[v]] = v;
  std::vector<Eigen::RowVector3d> points;
  std::vector<Eigen::RowVector3i> faces;
  for (const std::vector<double>& r : recv)
    for (size_t j = 0; j + 12 <= r.size(); j += 12) {
      Eigen::RowVector3i face;
      for (int c = 0; c < 3; ++c) {
        const auto [it, fresh] = local.emplace(static_cast<long long>(r[j + c]), n + static_cast<int>(points.size()));
        if (fresh) points.emplace_back(r[j + 3 + 3 * c], r[j + 4 + 3 * c], r[j + 5 + 3 * c]);
        face[c] = it->second;
      }
      faces.push_back(face);
    }
  out.V.conservativeResize(n + static_cast<Eigen::Index>(points.size()), 3);
  for (size_t p = 0; p < points.size(); ++p) out.V.row(n + static_cast<Eigen::Index>(p)) = points[p];
  const Eigen::Index nf = piece.num_faces();
  out.F.conservativeResize(nf + static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) out.F.row(nf + static_cast<Eigen::Index>(f)) = faces[f];
  return out;
}

}  // namespace shellmaps
