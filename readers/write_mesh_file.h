#pragma once
// Writes the core TriMesh to a mesh file, picked by extension: OBJ and OFF through the
// project's writers (readers/parse/mesh_writers.h), VTP, PLY and STL through VTK's writers.
// It writes straight to the path it is given: the CLI's OutputFiles (apps/shellmap/
// output_files.h) writes into a temporary with it and renames the result into place.
#include <string>

#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "shellmapsReadersModule.h"

namespace shellmaps {

// Writes `mesh` to `path` in the format of `format` (".obj" with per-corner UVs, ".off",
// ".vtp" with a CornerUV cell array, binary ".ply" (VTK's PLY writer: float positions, UVs as
// vertex properties u v on vertices split at UV seams, readers/uv_corner_vertices.h) or ".stl"
// (float positions, no UVs: the format has none); "" = path's extension). Fails naming `path` and the
// cause (unsupported extension, face index out of range, I/O error), before writing for
// the first two; a failed write removes what it wrote.
SHELLMAPSREADERS_EXPORT Status write_mesh_file(const std::string& path, const TriMesh& mesh,
                                               const std::string& format = "");

}  // namespace shellmaps
