#pragma once
// One entry to read a mesh file into the core TriMesh (picked by extension); writing is in
// readers/write_mesh_file.h. OFF and OBJ go through the project's parsers (shared
// positions, per-corner UVs); PLY, STL, VTP and legacy VTK through VTK's readers.
#include <string>
#include <vector>

#include "core/mesh/input_numbering.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "shellmapsReadersModule.h"

namespace shellmaps {

// The largest coordinate magnitude read_mesh accepts: products of three coordinates
// (volumes, exact predicates) must stay finite.
constexpr double kMaxCoordinate = 1e100;

struct ReadMeshOptions {
  // Drop vertices no face uses (renumbering faces), with a warning. `shellmap info`
  // turns this off to report the file as it is.
  bool drop_unreferenced_vertices = true;
  // Keep faces that repeat a vertex (`f 1 1 2`) as collapsed triangles instead of refusing the
  // file: `shellmap repair` and `generate --repair` remove and count them.
  bool keep_repeated_corners = false;
};

// Reads .off .obj .ply .stl .vtp .vtk (case-insensitive) into `mesh`: polygons are
// fan-triangulated, unreferenced vertices dropped with a warning. Fails with a message
// naming the file and the problem (missing or empty file, unknown extension, parse error
// with its line, non-finite coordinate, face index out of range or repeated, no faces);
// `mesh` is then empty. `numbering`, when given, gets the file's id of each vertex and face
// of `mesh` (empty where they agree); messages already name the file's ids.
SHELLMAPSREADERS_EXPORT Status read_mesh(const std::string& path, TriMesh& mesh,
                                         std::vector<std::string>* warnings = nullptr);
SHELLMAPSREADERS_EXPORT Status read_mesh(const std::string& path, TriMesh& mesh, std::vector<std::string>* warnings,
                                         const ReadMeshOptions& options, InputNumbering* numbering = nullptr);

}  // namespace shellmaps
