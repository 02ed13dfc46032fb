#pragma once
// Shells of meshes with pinned vertices (spec §10): where a base vertex has no valid
// extrusion direction, the faces around it are refined (core/mesh/pinned_refinement.h) and the
// shell is built on the refined mesh with that vertex at height 0 (core/shell/pinned_corners.h).
#include "core/base/progress.h"
#include "core/generation/shell_generation.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Looks for vertices without a valid extrusion direction (core/offset/extrusion_directions.h) and
// records the answer in options.pinned (n flags; all 0 when there is none). When there are
// some, builds the shell on the refined mesh into `out` (fields pinned_vertices, refined_faces
// and refined_base say so) and returns true; every method, the barrier too, keeps the pinned
// corners at their base points (spec §10). Fails (out.status) when the refined mesh still
// has a vertex without a direction besides the pinned ones (two faces exactly opposite).
bool generate_pinned_shell(const TriMesh& mesh, ShellOptions& options, const Progress& progress, ShellResult& out);

}  // namespace shellmaps
