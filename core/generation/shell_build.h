#pragma once
// One offset of the base mesh and its tet shell (spec §2-§4): checks the mesh, resolves the
// heights (spec §1), offsets the k layers by the chosen method (clamped to the spec §10
// ceiling for the Poisson readings), splits the prisms and adds the texture corners. No
// self-intersection prevention and no Poisson guard: core/generation/shell_generation.h
// adds those around it, core/generation/intersection_prevention.h calls it per height.
#include "core/base/progress.h"
#include "core/generation/shell_options.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// The shell of `mesh` at the heights of `options` (options.prevent_intersections and
// options.barrier_poisson_guard are not read). On failure the status names the problem.
ShellResult build_shell(const TriMesh& mesh, const ShellOptions& options, const Progress& progress = {});

// The same shell around given offset-layer points (k n x 3, row (l - 1) n + i), taken as they
// are (no offset, no ceiling clamp): the spec §5 loop's last valid iterate. Fails
// (InvalidArgument) when their count is not k n.
ShellResult build_shell_at(const TriMesh& mesh, const ShellOptions& options, const MatrixX3d& layer_points,
                           const Progress& progress = {});

// The barrier shell (method Barrier whatever options.method says) offered a start: given layer
// points (k n x 3) that passed the exact detection of spec §5 within the ceiling, e.g. the valid
// Poisson shell's (core/offset/barrier/barrier_offset.h, barrier_offset_from).
ShellResult build_barrier_shell_from(const TriMesh& mesh, const ShellOptions& options, const MatrixX3d& valid_start,
                                     const Progress& progress = {});

}  // namespace shellmaps
