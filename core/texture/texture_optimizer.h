#pragma once
// Texture-space optimization (spec §7; Ye et al. 2007 §3.2 after Sander et al. 2001): moves the
// upper-layer texture vertices of a layered (UV) texture space within their planes w = w_l to
// lower the global normalized L2 stretch L2n(M) of spec §6, keeping chart-boundary vertices
// fixed and never inverting a texture tet.
#include <cstdint>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/shell/shell.h"
#include "core/base/status.h"
#include "core/stretch/tet_stretch.h"

namespace shellmaps {

struct TextureOptimizerOptions {
  int iterations = 10;        // passes over the movable vertices (>= 0)
  std::uint64_t seed = 1;     // std::mt19937_64 seed; the result is a function of (shell, options)
  bool all_layers = false;    // move every layer l = 1..k (default: only the top layer l = k)
  int directions = 4;         // random directions tried per vertex and iteration (>= 1)
  int line_search_steps = 12; // bisection (golden-section) steps per direction (>= 1)
  double radius = 0.5;        // search radius, in units of the vertex's mean incident UV edge length
  bool record_moves = false;  // fill TextureOptimizerResult::accepted_l2n
};

struct TextureOptimizerResult {
  Status status;
  MatrixX12d texture_corners;      // the optimized texture corners (same layout as Shell)
  GlobalStretch before, after;     // spec §6 figures of the input and the output
  std::vector<double> l2n_per_iteration;  // L2n recomputed from scratch after each iteration
  std::vector<double> accepted_l2n;       // L2n after every accepted move (record_moves)
  int iterations = 0;              // iterations completed
  long long accepted_moves = 0;    // accepted single-vertex moves
  int movable_vertices = 0;        // texture vertices allowed to move
  int fixed_boundary_vertices = 0; // upper-layer texture vertices kept on a chart boundary
  int moved_vertices = 0;          // distinct texture vertices that moved at least once
  int charts = 0;                  // UV charts found from the base-layer texture corners
  double time_s = 0;               // wall time of the optimization (seconds)
  bool aborted = false;            // progress asked to stop; texture_corners holds the moves so far
};

// Optimizes the texture corners of `shell` (spec §7). Texture vertices are the groups of tet
// corners with one (chart, layer, base vertex); charts are joined across base edges whose two
// layer-0 corners agree in (u, v) exactly. A move is accepted only when the exactly and
// incrementally updated sums sum L2^2 V, sum V, sum V' give a strictly lower L2n and no incident
// texture tet becomes inverted (orientation * det P <= 0). Fails (InvalidArgument) when the
// shell has no texture corners, or its texture space is not layered (w not constant per layer,
// e.g. intrinsic), or the corners of one texture vertex disagree; the failing tet is named. A
// chart meeting itself along a seam (a vertex with two UVs in one chart) holds its seam vertices.
TextureOptimizerResult optimize_texture_space(const Shell& shell, const TextureOptimizerOptions& options = {},
                                              const Progress& progress = {});

}  // namespace shellmaps
