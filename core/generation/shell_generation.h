#pragma once
// Shell generation (spec §2-§5): the offset surface S' of a base mesh by one of the
// methods, k stacked layers, and the tet shell with texture corners; with the spec §5
// prevention of self-intersections when asked, and the barrier's Poisson guard.
#include "core/base/progress.h"
#include "core/generation/shell_options.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Builds the shell of `mesh` (which must pass validate_for_shell). On failure the
// status names the problem and the shell is empty.
ShellResult generate_shell(const TriMesh& mesh, const ShellOptions& options, const Progress& progress = {});

}  // namespace shellmaps
