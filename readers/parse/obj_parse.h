#pragma once
// Wavefront OBJ text from an in-memory buffer into a TriMesh that keeps shared
// positions and per-corner texture coordinates (so UV seams survive).
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/input_numbering.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Parses `v`, `vt` and `f` statements (corners v, v/vt, v/vt/vn, v//vn; negative
// indices count back from the latest v / vt); other statements are ignored. One mesh
// vertex per `v` line (none split at seams); polygons are fan-triangulated; per-corner
// UVs are kept when every face has vt (if only some do, the UVs are dropped with a
// warning). Fails, naming the line, on binary data, a non-finite coordinate (also naming
// the vertex), an index out of range or repeated, a face mixing corners with and without
// vt, or no faces; `mesh` is then empty.
// `numbering`, when given, gets each triangle's polygon (face) of the file when polygons were split.
// keep_repeated_corners: a face that repeats a vertex is kept, fan-split as written (its
// triangles with a repeated corner are collapsed faces for core/mesh/mesh_repair.h to remove).
Status parse_obj(std::string_view text, TriMesh& mesh, std::vector<std::string>* warnings = nullptr,
                 InputNumbering* numbering = nullptr);
Status parse_obj(std::string_view text, TriMesh& mesh, std::vector<std::string>* warnings, InputNumbering* numbering,
                 bool keep_repeated_corners);

}  // namespace shellmaps
