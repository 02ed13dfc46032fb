#pragma once
// The settings of the self-intersection prevention loop (spec §5): its iteration and time
// bounds, how far a vertex may be lowered, the bisection tolerance and the ring of vertices
// lowered around offending faces. Nested in ShellOptions (core/generation/shell_options.h),
// read by generate_valid_shell (core/generation/intersection_prevention.h).

namespace shellmaps {

struct PreventionOptions {
  int max_iterations = 40;         // offset solves, the first (full height) included
  // A wall-clock bound, off (0) by default: a shell that depended on the machine's load would
  // differ from run to run. max_iterations bounds the loop.
  double max_seconds = 0;
  double min_fraction = 1.0 / 65536;  // lowest height fraction a vertex may be lowered to
  double tolerance = 1.0 / 32;     // bisection stops when hi - lo <= tolerance (fractions)
  int ring = 1;                    // rings of vertices around the offending faces also lowered
  int threads = 0;                 // detection / assembly threads (0 = 2 for detection, default for assembly)
  int blas_threads = 1;            // BLAS and OpenMP threads under CHOLMOD in the loop (core/base/blas_threads.h; 0 leaves them)
};

}  // namespace shellmaps
