#pragma once
// Preventing self-intersection (spec §5, the paper's section 2.5), for every offset
// method: offset at the full height, detect (core/validity/shell_intersections.h), lower the
// height of the offending faces' vertices (and a ring around them) only, re-solve, and
// step adaptively back toward the requested height (per-vertex bisection between the
// highest valid and the lowest invalid fraction) as far as validity allows. Stops when
// no vertex can move, when a valid round raised the mean fraction by less than
// options.prevention.min_gain, or at the iteration / time bound. A vertex whose displacement u_i is
// invalid at every height (u_i . n_t <= 0 for an incident face t, e.g. an angle-weighted
// normal facing away from a face at a fold) keeps its length but is moved along a valid
// extrusion direction (core/offset/extrusion_directions.h) instead. The returned shell always passes
// detection with zero findings, or the status says why none was found.
// Poisson ("energy") re-solves reuse one symbolic CHOLMOD analysis (core/solve/sparse_cholesky.h):
// only the numeric factorization changes with the heights. Other methods re-run the offset.
#include <string>

#include "core/base/progress.h"
#include "core/generation/achieved_height.h"
#include "core/generation/shell_options.h"
#include "core/validity/shell_intersections.h"

namespace shellmaps {

struct PreventionResult {
  ShellResult result;               // the valid shell (status not ok when none was found)
  AchievedHeight achieved;
  ShellIntersections initial;       // findings at the full height
  ShellIntersections final_check;   // findings on the returned shell (empty when valid)
  int iterations = 0;               // offset solves made
  // The offset solves up to the first valid shell, and its mean height fraction: the lowering's
  // share of the rounds (the rest raised it, options.prevention.min_gain); 0 when none was valid.
  int first_valid_iteration = 0;
  double first_valid_mean_fraction = 0;
  int redirected_vertices = 0;      // moved along a valid direction instead of the method's (most in one solve)
  double seconds = 0;
  double solve_seconds = 0;         // in the re-solves (rounds 1..), the full-height solve excluded
  double detect_seconds = 0;        // in the exact detections, the first included
  std::string stop_reason;          // "valid at full height", "converged", "iteration limit", "time limit", ...
};

// A valid shell of `mesh` with `options` (options.prevent_intersections is ignored here; the
// loop's settings are options.prevention).
// Requested heights are resolved as generate_shell does; each offset is one build_shell
// (core/generation/shell_build.h), without the barrier's Poisson guard. Fails (status) when the offset
// fails, when a face stays invalid at min_fraction (InvalidMesh, naming the face: e.g. a
// base surface that touches itself), or when the limits stop it before any valid shell.
PreventionResult generate_valid_shell(const TriMesh& mesh, const ShellOptions& options,
                                      const Progress& progress = {});

}  // namespace shellmaps
