// Shell validity detection (spec §5).
#include "core/validity/shell_intersections.h"

#include <algorithm>
#include <atomic>
#include <string>
#include <thread>

#include "core/base/stopwatch.h"
#include "core/geometry/exact_predicates.h"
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
  std::vector<char> inverted(static_cast<size_t>(s.T.rows()), 0);
  const std::vector<char> pinned = pinned_tet_mask(s);  // spec §10: left out, counted apart
  for (int t = 0; t < s.T.rows(); ++t)
    if (pinned[t]) r.pinned_tets.push_back(t);
  parallel_for(static_cast<int>(s.T.rows()), threads, [&](int t, int) {
    inverted[t] = !pinned[t] && orient3d(s.X.row(s.T(t, 0)).transpose(), s.X.row(s.T(t, 1)).transpose(),
                           s.X.row(s.T(t, 2)).transpose(), s.X.row(s.T(t, 3)).transpose()) <= 0;
  });
  for (int t = 0; t < s.T.rows(); ++t)
    if (inverted[t]) r.inverted_tets.push_back(t);
}

}  // namespace

Status shell_base_faces(const Shell& shell, MatrixX3i& faces) {
  const int n = shell.base_vertices, F = shell.base_faces;
  faces.resize(F, 3);
  for (int f = 0; f < F; ++f) {
    std::vector<int> v;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Index t = 3 * static_cast<Eigen::Index>(f) + j;  // prism (f, 0)
      if (t >= shell.T.rows()) return Status::Error(StatusCode::InvalidArgument, "shell has too few tets").at_face(f);
      for (int c = 0; c < 4; ++c)
        if (shell.T(t, c) < n) v.push_back(shell.T(t, c));
    }
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    if (v.size() != 3)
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

ShellIntersections detect_shell_intersections(const Shell& shell, int threads, const Progress& progress) {
  const auto t0 = SteadyClock::now();
  ShellIntersections r;
  if (threads <= 0) threads = 2;
  MatrixX3i base, off;
  r.status = shell_triangles(shell, base, off);
  if (!r.status.ok()) return r;
  const int F = shell.base_faces;
  progress(0.0, "finding candidate pairs");

  // Offset layers against themselves and each other (rows (l-1)F+f -> layer l).
  const auto self = overlapping_box_pairs(shell.X, off);
  // Offset layers against the base.
  const auto cross = overlapping_box_pairs(shell.X, off, base);
  r.candidate_pairs = static_cast<int>(self.size() + cross.size());
  progress(0.3, "testing candidate pairs");

  std::atomic<bool> aborted{false};
  std::vector<char> hit_self(self.size(), 0), hit_cross(cross.size(), 0);
  parallel_for(static_cast<int>(self.size()), threads, [&](int c, int thread) {
    if (thread == 0 && (c & 4095) == 0 && progress.should_abort()) aborted = true;
    if (aborted) return;
    const auto [i, j] = self[c];
    hit_self[c] = triangles_intersect_improperly(corners(shell.X, off, i), ids(off, i), corners(shell.X, off, j),
                                                 ids(off, j));
  });
  parallel_for(static_cast<int>(cross.size()), threads, [&](int c, int thread) {
    if (thread == 0 && (c & 4095) == 0 && progress.should_abort()) aborted = true;
    if (aborted) return;
    const auto [i, j] = cross[c];
    hit_cross[c] = triangles_intersect_improperly(corners(shell.X, off, i), ids(off, i), corners(shell.X, base, j),
                                                  ids(base, j));
  });
  if (aborted) {
    r.status = Status::Error(StatusCode::Aborted, "intersection detection aborted");
    return r;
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
