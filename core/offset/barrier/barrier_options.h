#pragma once
// The options of the barrier offset (core/offset/barrier/barrier_offset.h; spec §5 certification,
// §6 energies, §10 extrusion start): the energy it descends, the descent direction, the iteration
// budget, the start and the certification rounds. Apart from the offset itself so that
// ShellOptions (core/generation/shell_options.h) nests them without the algorithm. The height
// ceiling's ratio is not here: it holds for every method (ShellOptions::max_height_ratio).
#include <string>

namespace shellmaps {

enum class BarrierEnergy {
  // Symmetric as-rigid-as-possible: sum_i (sigma_i - 1)^2 + w sum_i (1 / sigma_i - 1)^2
  // = |J - R|_F^2 + w |J^-1 - R^T|_F^2 (R the rotation of J's polar decomposition):
  // ARAP plus a small weight on |J^-1|_F^2, with the barrier shifted so that a
  // rigid J is the exact minimizer (a planar patch keeps v + h n).
  ArapInverse,
  // Symmetric Dirichlet: |J|_F^2 + |J^-1|_F^2 = sum_i sigma_i^2 + sigma_i^-2 (minimum 6 at rotations).
  SymmetricDirichlet,
  // Conformal (MIPS, the per-tet L2 stretch of spec §6 normalized by its volume change) plus a
  // volume term: |J|_F^2 / (3 det(J)^(2/3)) + w (det J + 1 / det J - 2); minimum 1 at rotations.
  Conformal,
  // The metric itself: V' L2n(M)^2 (spec §6, intrinsic texture space: a global ratio of sums)
  // plus the barrier w sum_i (1 / sigma_i - 1)^2 per tet. Newton steps freeze the ratio's
  // coefficients at the iterate (exact gradient, per-tet Hessians without the global
  // rank-one terms); minimum V' (1 at every tet a rotation).
  Stretch,
};

// The descent direction: projected Newton (per-tet Hessians made positive semidefinite, one
// CHOLMOD factorization per step on a fixed pattern) or the Sobolev gradient (the Poisson matrix
// L_UU factored once, as SLIM does; cheaper steps, many more of them).
enum class BarrierSolver { Newton, Sobolev };

// "arap" / "symmetric-dirichlet" / "conformal" / "stretch".
const char* to_string(BarrierEnergy e);
bool parse_barrier_energy(const std::string& s, BarrierEnergy& e);

struct BarrierOptions {
  BarrierEnergy energy = BarrierEnergy::ArapInverse;
  double inverse_weight = 0.02;  // w of ArapInverse, Conformal and Stretch
  BarrierSolver solver = BarrierSolver::Newton;
  // After the descent of `energy` (a warm start, stopped at warm_tolerance) is certified,
  // continue with the Stretch energy (the metric itself) from there, in the same iteration
  // budget. ARAP alone keeps less thickness, Stretch alone from the thin start is slow and
  // self-intersects early; the two stages keep more thickness at a lower L2n (bench/bench_barrier).
  bool stretch_refinement = true;
  // The warm stage's tolerance (as `tolerance`, relative to the energy above its floor): its
  // last steps gain what the Stretch stage gains anyway (3e-2 ends it 1-2 steps earlier than
  // 1e-2 at the same L2n, bench/bench_barrier).
  double warm_tolerance = 3e-2;
  int max_iterations = 60;       // descent iterations in all, over every round
  // Stop when the energy drops by less than tolerance * (energy - its floor) in one step. 1e-2
  // rather than 3e-3: the steps it drops are worth at most 2e-4 of L2n (bench/bench_barrier).
  double tolerance = 1e-2;
  double start_margin = 0.9;     // the start uses this fraction of each vertex's largest valid thickness
  double start_ratio = 2.0;      // start thicknesses of neighbouring vertices differ by at most this factor
  double start_lower_factor = 0.8;  // start thickness factor per lowering round (inverted tets, findings)
  bool certify = true;           // exact self-intersection detection (spec §5) and height lowering
  int max_rounds = 8;            // detection rounds (each lowers the target of offending vertices)
  double lower_factor = 0.7;     // target height factor applied to offending vertices per round
  int ring = 1;                  // vertex rings around offending faces also lowered
  int threads = 0;               // 0 = default_thread_count()
  // Threads of the BLAS and OpenMP under CHOLMOD during the descent (core/base/blas_threads.h);
  // 0 leaves them. One: their spinning threads cost more than they gain on these systems.
  int blas_threads = 1;
};

}  // namespace shellmaps
