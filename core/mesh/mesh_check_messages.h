#pragma once
// The one-line refusals of validate_for_shell and orient_faces (spec §1), written once: the
// serial checks (core/mesh/mesh_checks.cpp, mesh_orientation.cpp) and the distributed ones
// (distributed/distributed_mesh_checks.cpp, distributed_orientation.cpp) name the same violation
// in the same words (ids are the mesh's, or global ids across ranks).
#include <string>

#include "core/base/status.h"

namespace shellmaps {

Status non_finite_vertex_error(long long v);
Status repeated_vertex_error(long long f, long long a, long long b, long long c);
Status zero_area_error(long long f);
Status duplicate_face_error(long long f, long long first);
Status non_manifold_edge_error(long long a, long long b, long long faces);
Status non_manifold_vertex_error(long long v);
// `faces`: "f0 and f1" (or "?" where not found); the caller adds the face it names.
Status inconsistent_edge_error(long long a, long long b, const std::string& faces, bool orientable);
// No winding of faces `face` and `other` agrees along edge (lo, hi) (orient_faces' refusal).
Status not_orientable_error(long long lo, long long hi, long long face, long long other);

}  // namespace shellmaps
