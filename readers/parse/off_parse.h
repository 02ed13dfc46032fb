#pragma once
// OFF text (Geomview's Object File Format) from an in-memory buffer into a TriMesh.
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/input_numbering.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Parses OFF / COFF / NOFF / CNOFF / STOFF text ('#' comments, counts on the header
// line or the next one, polygons of any size fan-triangulated, per-vertex colours,
// normals and texture coordinates ignored). Fails, naming the line, on a bad header,
// a truncated file, binary data, a non-finite coordinate (also naming the vertex), a
// face index out of range or repeated, or no faces; `mesh` is then empty. Header counts
// larger than the buffer could hold are rejected before anything is allocated.
// `numbering`, when given, gets each triangle's polygon (face) of the file when polygons were split.
// keep_repeated_corners: as parse_obj's (readers/parse/obj_parse.h).
Status parse_off(std::string_view text, TriMesh& mesh, std::vector<std::string>* warnings = nullptr,
                 InputNumbering* numbering = nullptr);
Status parse_off(std::string_view text, TriMesh& mesh, std::vector<std::string>* warnings, InputNumbering* numbering,
                 bool keep_repeated_corners);

}  // namespace shellmaps
