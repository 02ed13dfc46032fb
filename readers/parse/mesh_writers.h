#pragma once
// TriMesh to OBJ and OFF text, exact to the last bit (17 significant digits), so that
// parse(write(mesh)) gives the same arrays back.
#include <string>

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// OBJ: one `v` per vertex, one `vt` per distinct per-corner (u, v) when the mesh has
// UVs (so seams stay seams and positions stay shared), and `f v/vt` (or `f v`) faces.
// Indices in F are assumed in range (see check_mesh).
std::string write_obj(const TriMesh& mesh);

// OFF: header, vertices, triangles; UVs are not representable in OFF and are left out.
std::string write_off(const TriMesh& mesh);

}  // namespace shellmaps
