#pragma once
// Per-vertex UV formats (glTF, PLY's vertex properties u v) against the per-corner UVs of the
// core TriMesh: to write, a vertex is split where its corners carry different UVs (one point
// per distinct (vertex, u, v), the UVs as point texture coordinates); to read, points at the
// very same position with different UVs are welded back into one vertex with a UV per corner,
// so that a mesh written with UV seams reads back closed.
#include "core/mesh/input_numbering.h"
#include "core/mesh/tri_mesh.h"
#include "vtkSmartPointer.h"

class vtkPolyData;

namespace shellmaps {

// The polydata of `mesh` with one point per distinct (vertex, u, v) corner: double points,
// triangles, point texture coordinates "TCoords" (none when the mesh has no UVs).
vtkSmartPointer<vtkPolyData> uv_split_polydata(const TriMesh& mesh);

// Undoes uv_split_polydata on a mesh read back (per-corner UVs from point texture coordinates):
// a vertex at exactly the position of an earlier one with another UV is welded into it (faces
// re-pointed, the vertex dropped, `numbering` following), unless a face would get a vertex twice
// or an earlier vertex there has its very UV (then they are two vertices of the file). Returns
// the number of vertices welded away.
int weld_uv_split_vertices(TriMesh& mesh, InputNumbering& numbering);

}  // namespace shellmaps
