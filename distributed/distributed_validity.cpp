#include "distributed/distributed_validity.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <string>

#include "core/shell/prism_split.h"
#include "distributed/collective_status.h"
#include "distributed/rank_exchange.h"

namespace shellmaps {

namespace {

struct Box {
  double lo[3], hi[3];
  Box() {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::numeric_limits<double>::infinity();
      hi[d] = -std::numeric_limits<double>::infinity();
    }
  }
  void add(const Eigen::RowVector3d& p) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  bool meets(const Box& o) const {
    for (int d = 0; d < 3; ++d)
      if (hi[d] < o.lo[d] || o.hi[d] < lo[d]) return false;
    return true;
  }
};

}  // namespace

DistributedValidity distributed_shell_validity(MPI_Comm comm, const Shell& local, const MatrixX3i& faces,
                                               const std::vector<long long>& point_gid,
                                               const std::vector<long long>& face_gid, long long global_faces) {
  const auto t0 = std::chrono::steady_clock::now();
  DistributedValidity out;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const int n = local.base_vertices, nf = local.base_faces, k = local.layers;
  Status st;
  if (static_cast<int>(point_gid.size()) != n || static_cast<int>(face_gid.size()) != nf || faces.rows() != nf ||
      local.X.rows() != static_cast<Eigen::Index>(k + 1) * n)
    st = Status::Error(StatusCode::InvalidArgument, "rank " + std::to_string(rank) +
                                                        ": the shell, its faces and their global ids disagree in size");
  out.status = agree_across_ranks(comm, st);
  if (!out.status.ok()) return out;

  // 1. Every rank's box (all its shell points), and the box of each of its prisms.
  const int per = 4 + 3 * 3 * (k + 1);  // face id, 3 vertex ids, 3 (k + 1) points
  Box mine;
  std::vector<Box> prism(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c)
      for (int l = 0; l <= k; ++l) prism[f].add(local.X.row(static_cast<Eigen::Index>(l) * n + faces(f, c)));
  for (const Box& b : prism)
    for (int d = 0; d < 3; ++d) {
      mine.lo[d] = std::min(mine.lo[d], b.lo[d]);
      mine.hi[d] = std::max(mine.hi[d], b.hi[d]);
    }
  std::vector<Box> boxes(static_cast<size_t>(ranks));
  MPI_Allgather(&mine, 6, MPI_DOUBLE, boxes.data(), 6, MPI_DOUBLE, comm);

  // 2. Send each prism to every other rank whose box it reaches (ids exact in doubles < 2^53).
  std::vector<std::vector<double>> send(static_cast<size_t>(ranks));
  for (int f = 0; f < nf; ++f)
    for (int q = 0; q < ranks; ++q) {
      if (q == rank || !prism[f].meets(boxes[q])) continue;
      std::vector<double>& b = send[q];
      b.push_back(static_cast<double>(face_gid[f]));
      for (int c = 0; c < 3; ++c) b.push_back(static_cast<double>(point_gid[faces(f, c)]));
      for (int c = 0; c < 3; ++c)
        for (int l = 0; l <= k; ++l)
          for (int d = 0; d < 3; ++d) b.push_back(local.X(static_cast<Eigen::Index>(l) * n + faces(f, c), d));
      ++out.prisms_sent;
    }
  const std::vector<std::vector<double>> recv = exchange_with_ranks(comm, send);
  std::vector<int> rcount(static_cast<size_t>(ranks));
  std::vector<double> rbuf;
  for (int q = 0; q < ranks; ++q) {
    rcount[q] = static_cast<int>(recv[q].size());
    rbuf.insert(rbuf.end(), recv[q].begin(), recv[q].end());
  }
  const int total = static_cast<int>(rbuf.size());

  // 3. The augmented shell: own prisms, then received ones; vertices merged by global id and
  // numbered in ascending global id, so that the split (spec §2) is the serial one.
  const int received = total / per;
  std::vector<long long> gid(point_gid.begin(), point_gid.end());
  for (int r = 0; r < received; ++r)
    for (int c = 0; c < 3; ++c) gid.push_back(static_cast<long long>(rbuf[static_cast<size_t>(r) * per + 1 + c]));
  std::vector<long long> uniq = gid;
  std::sort(uniq.begin(), uniq.end());
  uniq.erase(std::unique(uniq.begin(), uniq.end()), uniq.end());
  auto index_of = [&](long long g) { return static_cast<int>(std::lower_bound(uniq.begin(), uniq.end(), g) - uniq.begin()); };
  const int na = static_cast<int>(uniq.size()), fa = nf + received;
  Shell aug;
  aug.base_vertices = na;
  aug.base_faces = fa;
  aug.layers = k;
  aug.X.resize(static_cast<Eigen::Index>(k + 1) * na, 3);
  MatrixX3i F(fa, 3);
  std::vector<long long> fgid(static_cast<size_t>(fa));
  std::vector<int> owner(static_cast<size_t>(fa), rank);
  for (int v = 0; v < n; ++v)
    for (int l = 0; l <= k; ++l)
      aug.X.row(static_cast<Eigen::Index>(l) * na + index_of(point_gid[v])) = local.X.row(static_cast<Eigen::Index>(l) * n + v);
  for (int f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) F(f, c) = index_of(point_gid[faces(f, c)]);
    fgid[f] = face_gid[f];
  }
  for (int q = 0, r = 0; q < ranks; ++q)
    for (int e = 0; e < rcount[q] / per; ++e, ++r) {
      const double* p = rbuf.data() + static_cast<size_t>(r) * per;
      const int f = nf + r;
      fgid[f] = static_cast<long long>(p[0]);
      owner[f] = q;
      for (int c = 0; c < 3; ++c) {
        const int v = index_of(static_cast<long long>(p[1 + c]));
        F(f, c) = v;
        for (int l = 0; l <= k; ++l)
          for (int d = 0; d < 3; ++d) aug.X(static_cast<Eigen::Index>(l) * na + v, d) = p[4 + 3 * (c * (k + 1) + l) + d];
      }
    }
  aug.T = split_prisms(F, na, k, &aug.prism_id, &aug.layer);

  // 4. Exact detection (core), each finding kept by one rank.
  const ShellIntersections found = detect_shell_intersections(aug);
  st = found.status;
  out.status = agree_across_ranks(comm, st);
  if (!out.status.ok()) return out;
  auto keep = [&](const FacePair& p, std::vector<GlobalFacePair>& into, long long& cross) {
    int a = p.face_a, b = p.face_b, la = p.layer_a, lb = p.layer_b;
    if (owner[a] != rank) {
      std::swap(a, b);
      std::swap(la, lb);
    }
    if (owner[a] != rank || (owner[b] != rank && owner[b] < rank)) return;  // not this rank's to count
    into.push_back({la, fgid[a], lb, fgid[b], owner[b]});
    if (owner[b] != rank) ++cross;
  };
  long long cross = 0;
  for (const FacePair& p : found.offset_pairs) keep(p, out.offset_pairs, cross);
  for (const FacePair& p : found.base_pairs) keep(p, out.base_pairs, cross);
  for (int g : found.degenerate_faces)
    if (owner[g % fa] == rank) out.degenerate_faces.push_back((g / fa) * global_faces + fgid[g % fa]);
  for (int t : found.inverted_tets) {
    const int f = aug.prism_id[t];
    if (owner[f] == rank) out.inverted_tets.push_back(3 * (aug.layer[t] * global_faces + fgid[f]) + t % 3);
  }
  long long counts[5] = {static_cast<long long>(out.offset_pairs.size()), static_cast<long long>(out.base_pairs.size()),
                         static_cast<long long>(out.inverted_tets.size()),
                         static_cast<long long>(out.degenerate_faces.size()), cross};
  long long sums[5];
  MPI_Allreduce(counts, sums, 5, MPI_LONG_LONG, MPI_SUM, comm);
  out.offset_self_intersections = sums[0];
  out.offset_base_intersections = sums[1];
  out.inverted = sums[2];
  out.degenerate = sums[3];
  out.cross_rank_pairs = sums[4];
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace shellmaps
