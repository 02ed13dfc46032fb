#pragma once
// Where no shell can be valid because the base itself is not embedded (spec §5: the shell's
// base triangles must not cross): two faces near some vertices that cross each other, and the
// refusal message that names them. Spec §10: a fan that winds twice around its vertex always
// crosses itself (its radial image is a closed curve turning twice in an annulus of the sphere,
// which no simple curve does), so such a crossing is what a "winds twice" refusal meets.
#include <array>
#include <vector>

#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Two faces within `rings` vertex rings of `vertices` that cross each other (exactly, as the
// shell detection judges base contact: sharing only corners is not crossing), or {-1, -1};
// also {-1, -1} when more than max_faces faces are near (a local question).
std::array<int, 2> base_crossing_near(const TriMesh& mesh, const std::vector<int>& vertices, int rings = 2,
                                      int max_faces = 2000);

// Two faces anywhere in the base that cross each other (exactly, as base_crossing_near judges),
// or {-1, -1}: CGAL's self-intersection test flags the faces, and the pair is sought among them,
// first among those with a corner that first_at (per vertex; may be empty) marks; also {-1, -1}
// when more than max_faces faces are flagged.
std::array<int, 2> base_crossing_anywhere(const TriMesh& mesh, const std::vector<char>& first_at = {},
                                          int max_faces = 2000);

// For an InvalidMesh refusal at a vertex or face: when the base crosses itself near it, the
// status with "; the base surface crosses itself there (faces a and b[, the fan of vertex v
// winds w times around it]), so no shell can be valid ... (generate --repair, or shellmap repair --self-intersections)"
// appended (without "there" when the crossing found is not near it: another part of the base
// passing through); otherwise the status unchanged.
Status name_base_crossing(const TriMesh& mesh, Status status);

}  // namespace shellmaps
