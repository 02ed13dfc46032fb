#pragma once
// What the OBJ and OFF readers share: CanReadFile by extension and the whole RequestData
// (read the file, parse it with the format's parser, report errors and warnings naming the
// file through the algorithm, fill the vtkPolyData), so each reader only names its format.
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/input_numbering.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

class vtkAlgorithm;
class vtkPolyData;

namespace shellmaps {

using MeshTextParser = Status (*)(std::string_view text, TriMesh& mesh, std::vector<std::string>* warnings,
                                  InputNumbering* numbering);

// 1 when `name` ends in `extension` (e.g. ".obj", any case) and is a regular file, else 0.
int is_mesh_file(const char* name, const char* extension);

// Reads `file` into `output` with `parse`; on failure a vtkErrorMacro of `reader` naming the
// file and 0 (RequestData's return value), else 1. Progress goes through `reader`.
int read_mesh_file(vtkAlgorithm* reader, const char* file, MeshTextParser parse, vtkPolyData* output);

}  // namespace shellmaps
