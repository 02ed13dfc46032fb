// Shell validity detection (spec §5).
#include "core/validity/shell_intersections.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <utility>

#include "core/base/stopwatch.h"
#include "core/geometry/embedded_stars.h"
#include "core/geometry/exact_predicates.h"
#include "core/geometry/orient3d_filter.h"
#include "core/geometry/triangle_pair_filter.h"
#include "core/shell/pinned_corners.h"
#include "core/geometry/triangle_box_pairs.h"

namespace shellmaps {
namespace {

Status check_shell(const Shell& s) {
  const int n = s.base_vertices, F = s.base_faces, k = s.layers;
  if (n <= 0 || F <= 0 || k < 1) return Status::Error(StatusCode::InvalidArgument, "shell has no vertices, faces or layers");
  if (s.X.rows() != static_cast<Eigen::Index>(k + 1) * n)
    return Status::Error(StatusCode::InvalidArgument,
                         "shell has " + std::to_string(s.X.rows()) + " points, expected (k+1) n = " +
                             std::to_string((k + 1) * n));
  if (s.T.rows() != static_cast<Eigen::Index>(3) * k * F)
    return Status::Error(StatusCode::InvalidArgument,
                         "shell has " + std::to_string(s.T.rows()) + " tets, expected 3 k F = " +
                             std::to_string(3 * k * F));
  for (Eigen::Index t = 0; t < s.T.rows(); ++t)
    for (int c = 0; c < 4; ++c)
      if (s.T(t, c) < 0 || s.T(t, c) >= s.X.rows())
        return Status::Error(StatusCode::InvalidArgument,
                             "tet " + std::to_string(t) + " has point id " + std::to_string(s.T(t, c)) +
                                 " out of range")
            .at_face(static_cast<int>(t / 3) % F);
  return Status::Success();
}

// Offset triangles of layers 1..k, row (l - 1) F + f, global shell ids.
MatrixX3i offset_triangles(const Shell& s, const MatrixX3i& base) {
  const int F = s.base_faces, n = s.base_vertices;
  MatrixX3i tri(static_cast<Eigen::Index>(s.layers) * F, 3);
  for (int l = 1; l <= s.layers; ++l)
    for (int f = 0; f < F; ++f)
      for (int c = 0; c < 3; ++c) {
        const int g = base(f, c) + l * n;  // a pinned point (spec §10) is the base point: same id
        tri((l - 1) * F + f, c) = s.X.row(g) == s.X.row(base(f, c)) ? base(f, c) : g;
      }
  return tri;
}

std::array<Eigen::Vector3d, 3> corners(const MatrixX3d& X, const MatrixX3i& tri, Eigen::Index r) {
  return {X.row(tri(r, 0)).transpose(), X.row(tri(r, 1)).transpose(), X.row(tri(r, 2)).transpose()};
}

std::array<int, 3> ids(const MatrixX3i& tri, Eigen::Index r) { return {tri(r, 0), tri(r, 1), tri(r, 2)}; }

// The exact improper-intersection test (core/geometry/exact_predicates.h) behind the sound
// floating-point reject (core/geometry/triangle_pair_filter.h): the same answer, fewer exact calls.
bool improper_hit(const std::array<Eigen::Vector3d, 3>& pa, const std::array<int, 3>& ia,
                  const std::array<Eigen::Vector3d, 3>& pb, const std::array<int, 3>& ib) {
  return !triangles_certainly_apart(pa, ia, pb, ib) && triangles_intersect_improperly(pa, ia, pb, ib);
}

// Tet t of T (rows of X) has certainly positive orient3d (double arithmetic, certain sign).
bool tet_certainly_positive(const MatrixX3d& X, const MatrixX4i& T, Eigen::Index t) {
  double p[4][3];
  for (int c = 0; c < 4; ++c)
    for (int d = 0; d < 3; ++d) p[c][d] = X(T(t, c), d);
  return orient3d_filtered(p[0], p[1], p[2], p[3]) > 0;
}

// Runs body(i) for i in [0, count) on `threads` threads (contiguous chunks).
template <typename Body>
void parallel_for(int count, int threads, const Body& body) {
  threads = std::max(1, std::min(threads, count / 2048 + 1));
  if (threads == 1) {
    for (int i = 0; i < count; ++i) body(i, 0);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    const int lo = static_cast<int>(static_cast<long long>(count) * t / threads);
    const int hi = static_cast<int>(static_cast<long long>(count) * (t + 1) / threads);
    pool.emplace_back([lo, hi, t, &body] {
      for (int i = lo; i < hi; ++i) body(i, t);
    });
  }
  for (auto& th : pool) th.join();
}

// Fills the per-layer offending face lists from the findings, sorted and unique.
void collect_offending(const Shell& s, ShellIntersections& r) {
  const int F = s.base_faces;
  r.offending_faces.assign(static_cast<size_t>(s.layers) + 1, {});
  for (const auto* list : {&r.offset_pairs, &r.base_pairs})
    for (const FacePair& p : *list) {
      r.offending_faces[p.layer_a].push_back(p.face_a);
      r.offending_faces[p.layer_b].push_back(p.face_b);
    }
  for (int g : r.degenerate_faces) r.offending_faces[g / F].push_back(g % F);
  for (int t : r.inverted_tets) {
    const int prism = t / 3;  // l F + f
    r.offending_faces[prism / F + 1].push_back(prism % F);
  }
  for (auto& v : r.offending_faces) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
}

FacePair make_pair_from_rows(int F, int row_a_layer_offset, int i, int row_b_layer_offset, int j) {
  // Rows i, j with their layer offsets; ordered so that layer_a >= layer_b.
  FacePair p{i / F + row_a_layer_offset, i % F, j / F + row_b_layer_offset, j % F};
  if (p.layer_a < p.layer_b || (p.layer_a == p.layer_b && p.face_a > p.face_b)) {
    std::swap(p.layer_a, p.layer_b);
    std::swap(p.face_a, p.face_b);
  }
  if (p.layer_a == p.layer_b && p.face_a > p.face_b) std::swap(p.face_a, p.face_b);
  return p;
}

bool pair_less(const FacePair& x, const FacePair& y) {
  return std::tie(x.layer_a, x.face_a, x.layer_b, x.face_b) < std::tie(y.layer_a, y.face_a, y.layer_b, y.face_b);
}

// Whether two points of one base vertex (any layers) coincide: only then can a tet be pinned
// (is_pinned_tet needs two such corners).
bool any_coincident_points(const Shell& s) {
  const Eigen::Index n = s.base_vertices;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index a = i; a < s.X.rows(); a += n)
      for (Eigen::Index b = a + n; b < s.X.rows(); b += n)
        if (s.X.row(a) == s.X.row(b)) return true;
  return false;
}

// Shared tail of both detectors: degenerate faces and inverted tets.
void detect_faces_and_tets(const Shell& s, const MatrixX3i& off, int threads, ShellIntersections& r) {
  const int F = s.base_faces;
  std::vector<char> degenerate(static_cast<size_t>(off.rows()), 0);
  parallel_for(static_cast<int>(off.rows()), threads, [&](int i, int) {
    degenerate[i] = collinear(s.X.row(off(i, 0)).transpose(), s.X.row(off(i, 1)).transpose(),
                              s.X.row(off(i, 2)).transpose());
  });
  for (int i = 0; i < off.rows(); ++i)
    if (degenerate[i]) r.degenerate_faces.push_back(i + F);  // row (l-1)F+f -> l F + f
  std::vector<char> inverted(static_cast<size_t>(s.T.rows()), 0), pinned(static_cast<size_t>(s.T.rows()), 0);
  const bool may_pin = any_coincident_points(s);
  parallel_for(static_cast<int>(s.T.rows()), threads, [&](int t, int) {
    pinned[t] = may_pin && is_pinned_tet(s, t);  // spec §10: left out, counted apart
    inverted[t] = !pinned[t] && !tet_certainly_positive(s.X, s.T, t) &&
                  orient3d(s.X.row(s.T(t, 0)).transpose(), s.X.row(s.T(t, 1)).transpose(),
                           s.X.row(s.T(t, 2)).transpose(), s.X.row(s.T(t, 3)).transpose()) <= 0;
  });
  for (int t = 0; t < s.T.rows(); ++t) {
    if (pinned[t]) r.pinned_tets.push_back(t);
    if (inverted[t]) r.inverted_tets.push_back(t);
  }
}

}  // namespace

Status shell_base_faces(const Shell& shell, MatrixX3i& faces) {
  const int n = shell.base_vertices, F = shell.base_faces;
  faces.resize(F, 3);
  for (int f = 0; f < F; ++f) {
    std::array<int, 12> v;  // the base ids of the prism's three tets (no allocation per face)
    int count = 0;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Index t = 3 * static_cast<Eigen::Index>(f) + j;  // prism (f, 0)
      if (t >= shell.T.rows()) return Status::Error(StatusCode::InvalidArgument, "shell has too few tets").at_face(f);
      for (int c = 0; c < 4; ++c)
        if (shell.T(t, c) < n) v[count++] = shell.T(t, c);
    }
    std::sort(v.begin(), v.begin() + count);
    count = static_cast<int>(std::unique(v.begin(), v.begin() + count) - v.begin());
    if (count != 3)
      return Status::Error(StatusCode::InvalidArgument,
                           "prism " + std::to_string(f) + " of layer 0 does not have three base vertices")
          .at_face(f);
    faces.row(f) << v[0], v[1], v[2];
  }
  return Status::Success();
}

namespace {

// The checks both detections start with, then the base and offset triangles they test.
Status shell_triangles(const Shell& shell, MatrixX3i& base, MatrixX3i& off) {
  Status st = check_shell(shell);
  if (st.ok()) st = shell_base_faces(shell, base);
  if (st.ok()) off = offset_triangles(shell, base);
  return st;
}

}  // namespace

namespace {

using Pairs = std::vector<std::pair<int, int>>;

// The exact tests of the candidate pairs (self: offset-offset, cross: offset-base), then the
// faces and tets; fills r (sorted findings, offending faces, seconds from t0).
void test_candidates(const Shell& shell, const MatrixX3i& base, const MatrixX3i& off, const Pairs& self,
                     const Pairs& cross, int threads, const Progress& progress, SteadyClock::time_point t0,
                     ShellIntersections& r) {
  const int F = shell.base_faces;
  r.candidate_pairs = static_cast<int>(self.size() + cross.size());
  progress(0.3, "testing candidate pairs");
  std::atomic<bool> aborted{false};
  std::vector<char> hit_self(self.size(), 0), hit_cross(cross.size(), 0);
  // Pairs of one certified star (core/geometry/embedded_stars.h) meet only in their shared
  // corner or edge: most candidates on a surface are such neighbours (about 96% on bunny 10k).
  const std::vector<char> embedded =
      self.empty() ? std::vector<char>() : embedded_stars(shell.X, off, static_cast<int>(shell.X.rows()), threads);
  parallel_for(static_cast<int>(self.size()), threads, [&](int c, int thread) {
    if (thread == 0 && (c & 4095) == 0 && progress.should_abort()) aborted = true;
    if (aborted) return;
    const auto [i, j] = self[c];
    for (int a = 0; a < 3; ++a)
      if (embedded[off(i, a)] && (off(i, a) == off(j, 0) || off(i, a) == off(j, 1) || off(i, a) == off(j, 2))) return;
    hit_self[c] = improper_hit(corners(shell.X, off, i), ids(off, i), corners(shell.X, off, j), ids(off, j));
  });
  parallel_for(static_cast<int>(cross.size()), threads, [&](int c, int thread) {
    if (thread == 0 && (c & 4095) == 0 && progress.should_abort()) aborted = true;
    if (aborted) return;
    const auto [i, j] = cross[c];
    hit_cross[c] = improper_hit(corners(shell.X, off, i), ids(off, i), corners(shell.X, base, j), ids(base, j));
  });
  if (aborted) {
    r.status = Status::Error(StatusCode::Aborted, "intersection detection aborted");
    return;
  }
  for (size_t c = 0; c < self.size(); ++c)
    if (hit_self[c]) r.offset_pairs.push_back(make_pair_from_rows(F, 1, self[c].first, 1, self[c].second));
  for (size_t c = 0; c < cross.size(); ++c)
    if (hit_cross[c]) r.base_pairs.push_back(make_pair_from_rows(F, 1, cross[c].first, 0, cross[c].second));
  std::sort(r.offset_pairs.begin(), r.offset_pairs.end(), pair_less);
  std::sort(r.base_pairs.begin(), r.base_pairs.end(), pair_less);
  progress(0.8, "testing tets");
  detect_faces_and_tets(shell, off, threads, r);
  collect_offending(shell, r);
  r.seconds = seconds_since(t0);
  progress(1.0, "done");
}

// Closed axis-aligned boxes of triangles (6 values per row: lo xyz, hi xyz).
std::vector<double> triangle_boxes(const MatrixX3d& X, const MatrixX3i& tri) {
  std::vector<double> b(static_cast<size_t>(tri.rows()) * 6);
  for (Eigen::Index t = 0; t < tri.rows(); ++t)
    for (int d = 0; d < 3; ++d) {
      const double x0 = X(tri(t, 0), d), x1 = X(tri(t, 1), d), x2 = X(tri(t, 2), d);
      b[6 * t + d] = std::min(x0, std::min(x1, x2));
      b[6 * t + 3 + d] = std::max(x0, std::max(x1, x2));
    }
  return b;
}

bool boxes_overlap(const std::vector<double>& a, int i, const std::vector<double>& b, int j) {
  for (int d = 0; d < 3; ++d)
    if (a[6 * i + d] > b[6 * j + 3 + d] || b[6 * j + d] > a[6 * i + 3 + d]) return false;
  return true;
}

double mean_base_edge(const MatrixX3d& X, const MatrixX3i& base) {
  double sum = 0;
  for (Eigen::Index f = 0; f < base.rows(); ++f)
    for (int c = 0; c < 3; ++c) sum += (X.row(base(f, c)) - X.row(base(f, (c + 1) % 3))).norm();
  return base.rows() > 0 ? sum / (3.0 * base.rows()) : 0.0;
}

// The boxes b (6 values per box) widened by g on every side.
std::vector<double> grown(std::vector<double> b, double g) {
  for (size_t t = 0; t < b.size() / 6; ++t)
    for (int d = 0; d < 3; ++d) b[6 * t + d] -= g, b[6 * t + 3 + d] += g;
  return b;
}

// The kept grid of the base faces' (tight) boxes, built again only when the base changed.
const FixedBoxGrid& base_grid(const MatrixX3d& X, const MatrixX3i& base, int n, DetectionCache& cache) {
  DetectionCache::BaseGrid& g = cache.base_grid;
  if (!g.grid.built() || g.faces.rows() != base.rows() || g.faces != base || g.points.rows() != n ||
      g.points != X.topRows(n)) {
    g.points = X.topRows(n);
    g.faces = base;
    build_fixed_box_grid(triangle_boxes(X, base), g.grid);
  }
  return g.grid;
}

// The pairs of the moved offset faces whose current boxes overlap: against unmoved offset faces
// from the grid of their grown boxes at the reference (their current boxes lie in those), against
// the base from its grid, among themselves from their current boxes; appended to the sorted kept
// pairs (none of which holds a moved face), all sorted at the end.
void moved_face_pairs(const MatrixX3d& X, const MatrixX3i& off, const MatrixX3i& base, int n,
                      const std::vector<double>& bo, const std::vector<int>& moved, const std::vector<char>& is_moved,
                      int threads, DetectionCache& c, Pairs& self, Pairs& cross) {
  const size_t kept_self = self.size(), kept_cross = cross.size();  // sorted: only the fresh tails are sorted
  std::vector<double> query(6 * moved.size());
  for (size_t m = 0; m < moved.size(); ++m)
    std::copy_n(&bo[6 * static_cast<size_t>(moved[m])], 6, &query[6 * m]);
  if (!c.moved_grid.built()) build_fixed_box_grid(grown(triangle_boxes(c.reference, off), c.margin), c.moved_grid);
  for (const auto& [m, j] : fixed_box_grid_pairs(c.moved_grid, query, threads)) {
    const int i = moved[static_cast<size_t>(m)];
    if (!is_moved[j] && boxes_overlap(bo, i, bo, j)) self.emplace_back(std::min(i, j), std::max(i, j));
  }
  for (const auto& [m, j] : fixed_box_grid_pairs(base_grid(X, base, n, c), query, threads))
    cross.emplace_back(moved[static_cast<size_t>(m)], j);
  MatrixX3i mt(static_cast<Eigen::Index>(moved.size()), 3);
  for (size_t m = 0; m < moved.size(); ++m) mt.row(static_cast<Eigen::Index>(m)) = off.row(moved[m]);
  for (const auto& [a, b] : overlapping_box_pairs(X, mt)) self.emplace_back(moved[a], moved[b]);  // moved ascending
  for (auto [v, kept] : {std::make_pair(&self, kept_self), std::make_pair(&cross, kept_cross)}) {
    const auto mid = v->begin() + static_cast<std::ptrdiff_t>(kept);
    std::sort(mid, v->end());
    std::inplace_merge(v->begin(), mid, v->end());
  }
}

// The offset faces (rows of off, ascending) with a corner farther than reach from its point in Y
// (any coordinate).
std::vector<int> faces_moved_beyond(const MatrixX3d& X, const MatrixX3d& Y, const MatrixX3i& off, double reach) {
  std::vector<char> far(static_cast<size_t>(X.rows()), 0);
  for (Eigen::Index p = 0; p < X.rows(); ++p) far[p] = (X.row(p) - Y.row(p)).cwiseAbs().maxCoeff() > reach;
  std::vector<int> moved;
  for (Eigen::Index t = 0; t < off.rows(); ++t)
    if (far[off(t, 0)] || far[off(t, 1)] || far[off(t, 2)]) moved.push_back(static_cast<int>(t));
  return moved;
}

// The pairs (offset row i, base face j) whose closed boxes overlap, sorted: those of
// overlapping_box_pairs(X, off, base), found on the kept grid of the base faces (rebuilt when the
// base changed); grow > 0 widens the offset boxes by that much.
Pairs base_grid_pairs(const MatrixX3d& X, const MatrixX3i& off, const MatrixX3i& base, int n, int threads,
                      DetectionCache& cache, double grow = 0) {
  const FixedBoxGrid& grid = base_grid(X, base, n, cache);
  return fixed_box_grid_pairs(grid, grow > 0 ? grown(triangle_boxes(X, off), grow) : triangle_boxes(X, off), threads);
}

// The checks and triangles both detections start with; false when r.status holds an error.
bool start_detection(const Shell& shell, int& threads, const Progress& progress, MatrixX3i& base, MatrixX3i& off,
                     ShellIntersections& r) {
  if (threads <= 0) threads = 2;
  r.status = shell_triangles(shell, base, off);
  if (!r.status.ok()) return false;
  progress(0.0, "finding candidate pairs");
  return true;
}

}  // namespace

ShellIntersections detect_shell_intersections(const Shell& shell, int threads, const Progress& progress) {
  const auto t0 = SteadyClock::now();
  ShellIntersections r;
  MatrixX3i base, off;
  if (!start_detection(shell, threads, progress, base, off, r)) return r;
  // Offset layers against themselves and each other (rows (l-1)F+f -> layer l), and against the base.
  test_candidates(shell, base, off, overlapping_box_pairs(shell.X, off), overlapping_box_pairs(shell.X, off, base),
                  threads, progress, t0, r);
  return r;
}

ShellIntersections detect_shell_intersections(const Shell& shell, DetectionCache& cache, int threads,
                                              const Progress& progress) {
  const auto t0 = SteadyClock::now();
  ShellIntersections r;
  MatrixX3i base, off;
  if (!start_detection(shell, threads, progress, base, off, r)) return r;
  if (!(cache.margin > 0)) cache.margin = 0.25 * mean_base_edge(shell.X, base);
  const double reach = 0.5 * cache.margin;  // the movement the grown boxes absorb (rounding aside)
  // Offset faces with a corner farther than reach from the reference points.
  std::vector<int> moved;
  const bool same = cache.reference.rows() == shell.X.rows() && cache.offset_triangles.rows() == off.rows() &&
                    cache.offset_triangles == off;
  if (same) moved = faces_moved_beyond(shell.X, cache.reference, off, reach);
  const bool lazy = cache.lazy_share > 0;
  const double share_limit = lazy ? cache.lazy_share : 0.25;
  const bool too_many = !same || static_cast<double>(moved.size()) > share_limit * static_cast<double>(off.rows());
  if (lazy && too_many) {
    // Settled since the previous detection (same connectivity, few faces moved beyond reach)?
    const bool settled =
        cache.previous.rows() == shell.X.rows() && cache.offset_triangles.rows() == off.rows() &&
        cache.offset_triangles == off &&
        static_cast<double>(faces_moved_beyond(shell.X, cache.previous, off, reach).size()) <=
            share_limit * static_cast<double>(off.rows());
    cache.previous = shell.X;
    cache.offset_triangles = off;
    if (!settled) {
      ++cache.fresh;
      cache.reference.resize(0, 3);  // nothing kept
      test_candidates(shell, base, off, overlapping_box_pairs(shell.X, off),
                      base_grid_pairs(shell.X, off, base, shell.base_vertices, threads, cache), threads, progress, t0, r);
      return r;
    }
  }
  if (lazy) cache.previous = shell.X;
  if (too_many) {
    cache.reference = shell.X;
    cache.offset_triangles = off;
    cache.self = overlapping_box_pairs(shell.X, off, cache.margin);
    // The base does not move: the offset boxes grown by twice the margin against its own boxes hold
    // every pair the grown boxes of both would, found on the kept grid of the base in both modes
    // (the one-shot grid over offset and base boxes together declined on lion 8k at 10%, whose
    // cells are crowded, and CGAL's sweep took the pairs: 30% of the barrier's detection time).
    cache.cross = base_grid_pairs(shell.X, off, base, shell.base_vertices, threads, cache, 2 * cache.margin);
    cache.moved_grid = FixedBoxGrid{};  // the grid of these boxes: built when a later detection needs it
    moved.clear();
    ++cache.rebuilds;
  } else {
    ++cache.reuses;
  }
  // The pairs whose current boxes overlap: the kept ones, and the moved faces' fresh ones.
  const std::vector<double> bo = triangle_boxes(shell.X, off), bb = triangle_boxes(shell.X, base);
  std::vector<char> is_moved(static_cast<size_t>(off.rows()), 0);
  for (int t : moved) is_moved[t] = 1;
  Pairs self, cross;
  for (const auto& p : cache.self)
    if (!is_moved[p.first] && !is_moved[p.second] && boxes_overlap(bo, p.first, bo, p.second)) self.push_back(p);
  for (const auto& p : cache.cross)
    if (!is_moved[p.first] && boxes_overlap(bo, p.first, bb, p.second)) cross.push_back(p);
  if (!moved.empty()) moved_face_pairs(shell.X, off, base, shell.base_vertices, bo, moved, is_moved, threads, cache, self, cross);
  test_candidates(shell, base, off, self, cross, threads, progress, t0, r);
  return r;
}

ShellIntersections detect_shell_intersections_brute_force(const Shell& shell) {
  ShellIntersections r;
  MatrixX3i base, off;
  r.status = shell_triangles(shell, base, off);
  if (!r.status.ok()) return r;
  const int F = shell.base_faces;
  for (int i = 0; i < off.rows(); ++i) {
    for (int j = i + 1; j < off.rows(); ++j)
      if (triangles_intersect_improperly(corners(shell.X, off, i), ids(off, i), corners(shell.X, off, j), ids(off, j)))
        r.offset_pairs.push_back(make_pair_from_rows(F, 1, i, 1, j));
    for (int j = 0; j < base.rows(); ++j)
      if (triangles_intersect(shell.X.row(off(i, 0)), shell.X.row(off(i, 1)), shell.X.row(off(i, 2)),
                              shell.X.row(base(j, 0)), shell.X.row(base(j, 1)), shell.X.row(base(j, 2))))
        r.base_pairs.push_back(make_pair_from_rows(F, 1, i, 0, j));
  }
  std::sort(r.offset_pairs.begin(), r.offset_pairs.end(), pair_less);
  std::sort(r.base_pairs.begin(), r.base_pairs.end(), pair_less);
  detect_faces_and_tets(shell, off, 1, r);
  collect_offending(shell, r);
  return r;
}

}  // namespace shellmaps
