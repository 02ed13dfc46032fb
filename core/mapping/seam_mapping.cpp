// Mapping triangles whole across chart seams (spec §10).
#include "core/mapping/seam_mapping.h"

#include "core/mesh/face_rings.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace shellmaps {
namespace {

// How far apart on the surface the corners of a triangle carried whole may land: on base faces
// at most this many face rings from each other (faces sharing a vertex are one ring apart).
// Tile triangles are split to about the texture tets' size, so a whole one spans a ring or two,
// across a seam or around a chart corner too. A corner carried over a seam that is nearest to
// it in UV but not the one its triangle continues across (deep in a gap between charts, where
// the nearest seams of the reference chart lead to different charts) lands elsewhere on the
// surface; that triangle is torn, not a slab across the mesh.
constexpr int kMaxRingsApart = 3;

}  // namespace

SeamMappedTriangles map_across_seams(const ShellMap& map, const SeamTransitions& seams, const MatrixX3d& P,
                                     const MatrixX3i& F, const MappedPoints& plain, int max_hops,
                                     const Progress& progress, int threads) {
  SeamMappedTriangles r;
  const Eigen::Index n = P.rows();
  if (plain.tet.size() != n || plain.points.rows() != n) {
    r.status = Status::Error(StatusCode::InvalidArgument, "the plain map does not match the texture points");
    return r;
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= n) {
        r.status = Status::Error(StatusCode::InvalidArgument,
                                 "triangle " + std::to_string(f) + " has point index " + std::to_string(F(f, k)) +
                                     " out of range")
                       .at_face(static_cast<int>(f));
        return r;
      }
  auto chart_of = [&](int tet) { return tet < 0 || tet >= seams.chart_of_tet.size() ? -1 : seams.chart_of_tet[tet]; };
  const Eigen::Index nf = F.rows();
  r.F = F;
  r.torn = Eigen::VectorXi::Zero(nf);
  std::vector<int> ref(static_cast<size_t>(nf), -1);
  std::vector<char> gap(static_cast<size_t>(nf), 0);  // no corner in any chart
  // Queries: (point, reference chart) -> the query's slot; each is carried over seams below.
  std::map<std::pair<int, int>, int> slot_of;
  struct Query {
    int point, chart;        // the input point, the chart whose frame it is read in
    Eigen::Vector3d p;       // its texture position, carried across seams hop by hop
    int tet = -1;            // where it was finally located, -1 not (yet)
    Eigen::RowVector3d image = Eigen::RowVector3d::Zero();
  };
  std::vector<Query> queries;
  for (Eigen::Index f = 0; f < nf; ++f) {
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = chart_of(plain.tet[F(f, k)]);
    if (c[0] >= 0 && c[0] == c[1] && c[1] == c[2]) continue;
    ++r.torn_before;
    // The reference chart: the one most located corners lie in (ties: the first corner's); for
    // a triangle between charts, the chart with the seam nearest to its centroid.
    int best = -1, votes = 0;
    for (int k = 0; k < 3; ++k) {
      if (c[k] < 0) continue;
      const int v = (c[0] == c[k]) + (c[1] == c[k]) + (c[2] == c[k]);
      if (v > votes) best = c[k], votes = v;
    }
    if (best < 0) {  // between charts: its chart comes from a neighbour below, if any
      gap[static_cast<size_t>(f)] = 1;
      continue;
    }
    ref[static_cast<size_t>(f)] = best;
  }
  // A triangle between charts joined (through shared points, over other such triangles) to one
  // with a reference chart takes that chart: a copy straddling a seam continues whole across
  // it, while copies wholly between charts stay outside (they would only repeat the surface).
  std::vector<std::vector<int>> around(static_cast<size_t>(n));
  for (Eigen::Index f = 0; f < nf; ++f)
    if (gap[static_cast<size_t>(f)])
      for (int k = 0; k < 3; ++k) around[static_cast<size_t>(F(f, k))].push_back(static_cast<int>(f));
  std::vector<int> queue;
  for (Eigen::Index f = 0; f < nf; ++f)
    if (ref[static_cast<size_t>(f)] >= 0) queue.push_back(static_cast<int>(f));
  for (size_t at = 0; at < queue.size(); ++at) {
    const int f = queue[at];
    for (int k = 0; k < 3; ++k)
      for (int g : around[static_cast<size_t>(F(f, k))])
        if (ref[static_cast<size_t>(g)] < 0) {
          ref[static_cast<size_t>(g)] = ref[static_cast<size_t>(f)];
          queue.push_back(g);
        }
  }
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int best = ref[static_cast<size_t>(f)];
    if (gap[static_cast<size_t>(f)] && best < 0) {
      ++r.outside_triangles;
      r.torn[f] = 1;
    }
    if (best < 0) continue;
    for (int k = 0; k < 3; ++k) {
      if (chart_of(plain.tet[F(f, k)]) == best) continue;
      const auto key = std::make_pair(F(f, k), best);
      if (slot_of.count(key)) continue;
      slot_of[key] = static_cast<int>(queries.size());
      Query q;
      q.point = F(f, k);
      q.chart = best;
      q.p = P.row(F(f, k)).transpose();
      queries.push_back(q);
    }
  }
  // Carry each pending query over the nearest seam edge of its current chart and locate it
  // there; accept it when it lands in the chart across, else carry it on from there.
  std::vector<int> current(queries.size()), came_over(queries.size(), -1);  // chart; edge not to go back over
  for (size_t q = 0; q < queries.size(); ++q) current[q] = queries[q].chart;
  std::vector<int> pending(queries.size());
  for (size_t q = 0; q < queries.size(); ++q) pending[q] = static_cast<int>(q);
  for (int hop = 0; hop < max_hops && !pending.empty(); ++hop) {
    MatrixX3d Q(static_cast<Eigen::Index>(pending.size()), 3);
    std::vector<int> target(pending.size(), -1);
    for (size_t i = 0; i < pending.size(); ++i) {
      Query& q = queries[static_cast<size_t>(pending[i])];
      const int chart = current[static_cast<size_t>(pending[i])];
      const int e = seams.nearest_edge(chart, q.p.head<2>(), came_over[static_cast<size_t>(pending[i])]);
      if (e >= 0) {
        const SeamEdge& edge = seams.edges[static_cast<size_t>(chart)][static_cast<size_t>(e)];
        if (edge.to_chart >= 0) {
          q.p.head<2>() = edge.apply(q.p.head<2>());
          target[i] = edge.to_chart;
          came_over[static_cast<size_t>(pending[i])] = edge.twin;
        }
      }
      Q.row(static_cast<Eigen::Index>(i)) = q.p.transpose();
    }
    const MappedPoints m = map.to_shell(Q, progress.sub(0.1 + 0.8 * hop / max_hops, 0.1 + 0.8 * (hop + 1) / max_hops),
                                        threads);
    if (m.aborted) {
      r = SeamMappedTriangles();
      r.aborted = true;
      return r;
    }
    std::vector<int> next;
    for (size_t i = 0; i < pending.size(); ++i) {
      if (target[i] < 0) continue;  // the mesh boundary is nearest: nothing continues there
      const int t = m.tet[static_cast<Eigen::Index>(i)];
      Query& q = queries[static_cast<size_t>(pending[i])];
      if (t >= 0 && chart_of(t) == target[i]) {
        q.tet = t;
        q.image = m.points.row(static_cast<Eigen::Index>(i));
      } else {
        current[static_cast<size_t>(pending[i])] = target[i];
        next.push_back(pending[i]);
      }
    }
    pending.swap(next);
  }
  // Output: the plain images first, then one copy per located query.
  std::vector<int> copy_row(queries.size(), -1);
  Eigen::Index rows = n;
  for (size_t q = 0; q < queries.size(); ++q)
    if (queries[q].tet >= 0) copy_row[q] = static_cast<int>(rows++);
  r.points.resize(rows, 3);
  r.points.topRows(n) = plain.points;
  r.tet.resize(rows);
  r.tet.head(n) = plain.tet;
  r.source.resize(rows);
  for (Eigen::Index i = 0; i < n; ++i) r.source[i] = static_cast<int>(i);
  for (size_t q = 0; q < queries.size(); ++q)
    if (copy_row[q] >= 0) {
      r.points.row(copy_row[q]) = queries[q].image;
      r.tet[copy_row[q]] = queries[q].tet;
      r.source[copy_row[q]] = queries[q].point;
    }
  FaceRings rings(seams.face_vertices);
  auto face_of = [&](int tet) { return tet < 0 || tet >= seams.face_of_tet.size() ? -1 : seams.face_of_tet[tet]; };
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int best = ref[static_cast<size_t>(f)];
    if (best < 0) continue;
    bool whole = true;
    for (int k = 0; k < 3; ++k) {
      if (chart_of(plain.tet[F(f, k)]) == best) continue;
      const int q = slot_of.at({F(f, k), best});
      if (copy_row[static_cast<size_t>(q)] < 0) whole = false;
      else r.F(f, k) = copy_row[static_cast<size_t>(q)];
    }
    if (whole) {  // its corners on nearby base faces, or torn (see kMaxRingsApart)
      int face[3];
      for (int k = 0; k < 3; ++k) face[k] = face_of(r.tet[r.F(f, k)]);
      if (!rings.within(face[0], face[1], kMaxRingsApart) || !rings.within(face[0], face[2], kMaxRingsApart) ||
          !rings.within(face[1], face[2], kMaxRingsApart)) {
        whole = false;
        ++r.far_apart;
      }
    }
    if (whole) {
      ++r.crossed;
    } else {
      for (int k = 0; k < 3; ++k) r.F(f, k) = F(f, k);
      ++(gap[static_cast<size_t>(f)] ? r.outside_triangles : r.torn_after);
      r.torn[f] = 1;
    }
  }
  progress(1.0, "seams");
  return r;
}

}  // namespace shellmaps
