#pragma once
// One dataset, mesh or text written on its own through OutputFiles (output_files.h): checked,
// written to a temporary, renamed into place. Commands that write several files, or
// that can check their outputs before computing, use OutputFiles directly.
#include <string>

#include "core/mesh/tri_mesh.h"

class vtkDataObject;

namespace shellmap {

// Any .vtu .vtp .vtk the dataset's type can be written as. Throws InputError naming the path.
void write_dataset_atomically(vtkDataObject* data, const std::string& path);

// A triangle mesh as .obj .off .vtp or .ply (readers/write_mesh_file.h), the same way.
void write_mesh_atomically(const shellmaps::TriMesh& mesh, const std::string& path);

// Writes text (JSON, CSV) the same way.
void write_text_atomically(const std::string& text, const std::string& path);

}  // namespace shellmap
