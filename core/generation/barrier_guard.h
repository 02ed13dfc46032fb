#pragma once
// The default shell's guard (issue 18, "never worse than the paper's method"): the barrier
// offset (core/offset/barrier/barrier_offset.h) beside Poisson with the prevention of spec §5,
// the shell of the lower L2n kept. Where the valid Poisson shell is valid at full height it is
// offered to the barrier as its start; the barrier from the thin start runs on a worker thread
// meanwhile (below a size where both runs' memory could matter). Reports and abort polls come
// from the calling thread.
#include "core/base/progress.h"
#include "core/generation/shell_options.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// generate_shell (core/generation/shell_generation.h) for method Barrier with
// barrier_poisson_guard, the pinned vertices and the texture space already resolved by it:
// the barrier shell, or the valid Poisson shell where its L2n is lower (guard_kept_poisson),
// with both L2n in guard_barrier_l2n / guard_poisson_l2n.
ShellResult generate_guarded_barrier_shell(const TriMesh& mesh, const ShellOptions& options, const Progress& progress);

}  // namespace shellmaps
