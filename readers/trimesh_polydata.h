#pragma once
// Conversion between vtkPolyData and the core TriMesh. Polygons are fan-triangulated
// and triangle strips split; per-corner UVs come from the 6-component cell array
// "CornerUV" (written by the OFF/OBJ readers), or else from point texture coordinates.
#include <string>
#include <vector>

#include "core/mesh/input_numbering.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "shellmapsReadersModule.h"
#include "vtkSmartPointer.h"

class vtkPolyData;

namespace shellmaps {

namespace arrays {
// Per-corner UVs of a triangle on vtkPolyData (6 doubles per cell: u0 v0 u1 v1 u2 v2),
// written by the OFF/OBJ readers so UV seams survive with shared positions.
inline constexpr const char* CornerUV = "CornerUV";
// Point and cell arrays "InputVertexId" / "InputFaceId": each point's and triangle's id in the
// file it was read from, present only where the readers renumbered (see core/mesh/input_numbering.h).
inline constexpr const char* InputVertexId = "InputVertexId";
inline constexpr const char* InputFaceId = "InputFaceId";
}  // namespace arrays

// Fails on a non-finite coordinate (naming the vertex) or on a cell with fewer than
// three points (naming the cell). Vertices and lines are skipped with a warning.
// `numbering`, when given, gets each vertex's and triangle's input id: the InputVertexId /
// InputFaceId arrays when the polydata has them, else its point ids and polygon numbers.
SHELLMAPSREADERS_EXPORT Status polydata_to_trimesh(vtkPolyData* poly, TriMesh& mesh,
                                                   std::vector<std::string>* warnings = nullptr,
                                                   InputNumbering* numbering = nullptr);

// The polydata of `mesh`: double points, triangles, and "CornerUV" when it has UVs; with a
// `numbering` that is not the identity, also InputVertexId / InputFaceId.
SHELLMAPSREADERS_EXPORT vtkSmartPointer<vtkPolyData> trimesh_to_polydata(const TriMesh& mesh,
                                                                        const InputNumbering* numbering = nullptr);

}  // namespace shellmaps
