#pragma once
// The settings of the self-intersection prevention loop (spec §5): its iteration and time
// bounds, how far a vertex may be lowered, the bisection tolerance, the raising's stop rule and the
// rings of vertices lowered around offending faces. Nested in ShellOptions (core/generation/shell_options.h),
// read by generate_valid_shell (core/generation/intersection_prevention.h).

namespace shellmaps {

struct PreventionOptions {
  int max_iterations = 40;         // offset solves, the first (full height) included
  // A wall-clock bound, off (0) by default: a shell that depended on the machine's load would
  // differ from run to run. max_iterations bounds the loop.
  double max_seconds = 0;
  double min_fraction = 1.0 / 65536;  // lowest height fraction a vertex may be lowered to
  double tolerance = 1.0 / 32;     // bisection stops when hi - lo <= tolerance (fractions)
  // The raising stops when a valid round raised the mean fraction (over vertices) by less than
  // this since the previous valid one (0: raise until every bracket is within the tolerance).
  double min_gain = 0.01;
  int ring = 1;                    // rings of vertices around the offending faces also lowered
  // After a valid round: rings around the offending faces of a failed trial whose raised
  // vertices return to their valid level (wider: the next round is then valid more often).
  int trial_ring = 3;
  // When none of those is above its valid level (the solve couples vertices), the raised
  // vertices within up to this many more rings take the blame before every raised vertex does.
  int blame_reach = 3;
  // The Poisson (energy reading) re-solves: a vertex lowered to a fraction phi < 1 is also held
  // near v + phi (x - v), x its point in the full-height solve, by a spring of `hold` times its
  // own stiffness (the diagonal of L_UU) added to the energy, in every layer. The offset then
  // follows the lowered height instead of being pulled back up by its unlowered neighbours, so
  // fewer rounds find a valid shell, at a larger mean height and far smaller Linf. 0: lowering
  // acts through the guidance heights alone (the shell is the Poisson shell of the achieved
  // heights). The distributed loop holds the same way; the other methods do not hold.
  double hold = 0.3;
  int threads = 0;                 // detection / assembly threads (0 = 2 for detection, default for assembly)
  int blas_threads = 1;            // BLAS and OpenMP threads under CHOLMOD in the loop (core/base/blas_threads.h; 0 leaves them)
};

}  // namespace shellmaps
