#pragma once
// Surfaces for the tools graphics users take them to (Blender, Houdini, game engines): a
// polydata written as .obj (positions, triangles, texture coordinates: the CornerUV cell array,
// else point texture coordinates), .ply (the same, UVs as vertex properties u v, vertices split
// at UV seams: readers/uv_corner_vertices.h), .off and .stl (positions and triangles), or binary glTF
// .glb through VTK's vtkGLTFWriter (float positions, triangles, TEXCOORD_0 with v stored as
// 1 - v, glTF's texture origin being top-left; a vertex is split where its corners carry
// different UVs, as glTF keeps UVs per vertex).
#include <string>

#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "shellmapsReadersModule.h"

class vtkPolyData;

namespace shellmaps {

// The extensions write_surface_file takes.
inline constexpr const char* kSurfaceFormats = ".obj, .off, .ply, .stl, .glb";

// Writes `surface` straight to `path` in `format` (".obj" ...; "" = path's extension). Points
// flagged in a point array "Outside" (a mapped tile's points in no tet, still at their texture
// positions) are left out with the triangles using them: these formats cannot flag them. Fails
// naming `path` on no triangle to write, a non-finite point, an unknown format or an I/O error;
// a failed write removes what it wrote.
SHELLMAPSREADERS_EXPORT Status write_surface_file(const std::string& path, vtkPolyData* surface,
                                                  const std::string& format = "");

// Binary glTF of `mesh` (per-corner UVs become TEXCOORD_0 on split vertices).
SHELLMAPSREADERS_EXPORT Status write_glb(const std::string& path, const TriMesh& mesh);

}  // namespace shellmaps
