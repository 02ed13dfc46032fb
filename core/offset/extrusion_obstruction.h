#pragma once
// Why no shell can be valid at a base vertex without an extrusion direction (every unit d has
// d . n_t <= 0 for some incident face t, so some corner tet is flat or inverted at any height).
// Spec §10 (pinned vertices).
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// How many times the fan of `faces` around v (each face in its own winding) turns around the
// unit `axis`: the signed angles from a - v to b - v (face (v, a, b)), projected on the plane
// normal to axis, summed and divided by 2 pi, rounded (1 for a flat disk; for an open fan at a
// boundary its turns, rounded).
int fan_winding(const TriMesh& mesh, int v, const std::vector<int>& faces, const Eigen::Vector3d& axis);

// InvalidMesh naming the first of `vertices`, its position and what obstructs there, in this
// order: its fan winding twice or more around the area-weighted normal; two of its `faces`
// nearly opposite (normals >= 170 degrees apart); else its normals spanning more than a
// hemisphere (with the most opposite pair and their angle); then the other vertices (up to 9).
// unit_normals: per face. The status's vertex is vertices[0], its face one of the named pair.
Status extrusion_obstruction(const TriMesh& mesh, const MatrixX3d& unit_normals, const std::vector<int>& faces,
                             const std::vector<int>& vertices);

}  // namespace shellmaps
