#pragma once
// The figures of the distributed prevention loop (distributed/distributed_prevention.h), apart
// from the loop so that the filters can nest them without MPI or PETSc.
#include <string>

namespace shellmaps {

// What the loop reports besides the shell (the filter's field data, the benchmark's table).
struct DistributedPreventionFigures {
  int iterations = 0;           // offset solves, the first (full height) included
  int redirected_vertices = 0;  // over all ranks, most in one solve
  long long lowered_vertices = 0;  // distinct vertices below the full height, over all ranks
  int ceiling_clamped = 0;      // this piece's points moved back onto the ceiling (last solve)
  long long cg_iterations = 0;  // summed over the solves and x, y, z
  int multigrid_setups = 0;     // solves that set the multigrid up (the others reused it)
  long long unknowns = 0;       // k times the distinct vertices over all ranks
  // Wall-clock seconds: all, and summed over the rounds per phase (numbering and assembly,
  // multigrid set-up, CG, detection across the ranks).
  double seconds = 0, seconds_assemble = 0, seconds_setup = 0, seconds_solve = 0, seconds_detect = 0;
  std::string stop_reason;      // as the serial loop's: "valid at full height", "converged", ...
};

}  // namespace shellmaps
