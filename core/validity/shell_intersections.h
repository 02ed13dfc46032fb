#pragma once
// Validity of a shell (spec §5): exact detection of
//  - offset-vs-offset triangle intersections (every offset layer 1..k against itself and
//    every other offset layer; triangles of one layer that share a vertex or an edge are
//    judged by triangles_intersect_improperly),
//  - offset-vs-base intersections (every layer 1..k against the base, layer 0),
//  - zero-area offset triangles,
//  - tets whose volume is not positive (orient3d <= 0 on the shell corners; tets are
//    oriented so that their reference volume is positive, core/shell/shell.h).
// Candidate pairs come from core/geometry/triangle_box_pairs.h; pairs within a star certified
// embedded (core/geometry/embedded_stars.h) are proper without a test; tests run on 2 threads; the
// output order is deterministic (sorted).
#include <utility>
#include <vector>

#include "core/base/progress.h"
#include "core/geometry/fixed_box_grid.h"
#include "core/shell/shell.h"
#include "core/base/status.h"

namespace shellmaps {

// One offending pair: face face_a of layer layer_a meets face face_b of layer layer_b.
// layer_a >= layer_b; within one layer face_a < face_b.
struct FacePair {
  int layer_a = 0, face_a = 0, layer_b = 0, face_b = 0;
  bool operator==(const FacePair& o) const {
    return layer_a == o.layer_a && face_a == o.face_a && layer_b == o.layer_b && face_b == o.face_b;
  }
};

struct ShellIntersections {
  Status status;
  std::vector<FacePair> offset_pairs;     // both faces in offset layers (1..k)
  std::vector<FacePair> base_pairs;       // an offset face (layer_a >= 1) against the base (layer_b = 0)
  std::vector<int> degenerate_faces;      // zero-area offset faces, as l * F + f (l >= 1)
  std::vector<int> inverted_tets;         // tets with orient3d <= 0, ascending
  std::vector<int> pinned_tets;           // tets of pinned prism corners (spec §10), not tested, ascending
  // Per layer 0..k: the faces involved in any finding above, ascending. For an inverted
  // tet of prism (f, l), face f of layer l + 1 (the layer that moved) is listed.
  std::vector<std::vector<int>> offending_faces;
  int candidate_pairs = 0;                // box-overlap pairs tested
  double seconds = 0;

  int offset_self_intersections() const { return static_cast<int>(offset_pairs.size()); }
  int offset_base_intersections() const { return static_cast<int>(base_pairs.size()); }
  int num_inverted_tets() const { return static_cast<int>(inverted_tets.size()); }
  bool valid() const {
    return status.ok() && offset_pairs.empty() && base_pairs.empty() && degenerate_faces.empty() &&
           inverted_tets.empty();
  }
};

// The base faces of a shell (F x 3, ids into layer 0) recovered from the tets of the
// layer-0 prisms: each prism's three tets hold exactly its three base vertices. The
// ids are ascending per face (the winding is not recoverable and not needed here).
// Fails, naming the prism, when a prism's tets do not hold three base vertices.
Status shell_base_faces(const Shell& shell, MatrixX3i& faces);

// Detects every finding listed above on `shell`. The base surface itself (layer 0
// against itself) is taken as valid and not tested. threads <= 0 means 2.
// Fails (status) when the shell's arrays are inconsistent; the lists are then empty.
ShellIntersections detect_shell_intersections(const Shell& shell, int threads = 0, const Progress& progress = {});

// Candidate pairs kept across detections of one shell connectivity whose points move (the
// rounds of spec §5's loops): found with boxes grown by `margin`, they hold every pair whose
// boxes overlap while no corner is farther than margin / 2 from `reference`, the points they
// were found at. Faces with a corner moved farther get fresh candidates against every face;
// when those faces are more than a quarter of all, the pairs are found again at the new points.
// The findings are those of detect_shell_intersections(shell) exactly (the same pairs tested).
struct DetectionCache {
  double margin = 0;  // <= 0: a quarter of the mean edge length of the base, set at the first use
  MatrixX3d reference;
  MatrixX3i offset_triangles;  // the triangles the pairs index (another connectivity: found again)
  std::vector<std::pair<int, int>> self, cross;  // grown-box pairs: offset-offset, offset-base
  // The grown boxes of the offset faces at `reference` on a uniform grid, for the moved faces'
  // fresh pairs against the unmoved ones. Built by the first detection that has moved faces.
  FixedBoxGrid moved_grid;
  int rebuilds = 0, reuses = 0;  // detections that found the pairs again / that reused them
  // Lazy keeping (> 0; 0 keeps the rule above): when more than this share of the offset faces
  // moved beyond the reach of `reference`, the pairs are found again at the new points only if
  // no more than that share moved beyond it since the previous detection (`previous`: the points
  // settle, so the grown pairs will serve the next rounds); otherwise this detection finds its
  // pairs with tight boxes, as detect_shell_intersections(shell) does, and keeps nothing (a
  // grown-box search costs more than a tight one, and the points will move again).
  double lazy_share = 0;
  MatrixX3d previous;
  int fresh = 0;  // detections that found tight pairs without keeping them
  // The base faces' boxes on a uniform grid, for the offset-vs-base pairs (the tight ones of those
  // detections, and the grown ones kept): the base does not move, so it is built once (again only
  // if the base changes).
  struct BaseGrid {
    MatrixX3d points;  // the base points (layer 0) and faces it was built for
    MatrixX3i faces;
    FixedBoxGrid grid;
  } base_grid;
};

// detect_shell_intersections with candidate pairs from (and kept in) `cache`.
ShellIntersections detect_shell_intersections(const Shell& shell, DetectionCache& cache, int threads = 0,
                                              const Progress& progress = {});

// The same findings by testing every pair of faces (O(F^2)); for tests on small shells.
ShellIntersections detect_shell_intersections_brute_force(const Shell& shell);

}  // namespace shellmaps
