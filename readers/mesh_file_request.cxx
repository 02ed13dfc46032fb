#include "mesh_file_request.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "readers/trimesh_polydata.h"
#include "vtkAlgorithm.h"
#include "vtkPolyData.h"
#include "vtkSetGet.h"

namespace shellmaps {

int is_mesh_file(const char* name, const char* extension) {
  if (!name) return 0;
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::error_code ec;
  return ext == extension && std::filesystem::is_regular_file(name, ec) ? 1 : 0;
}

int read_mesh_file(vtkAlgorithm* reader, const char* file, MeshTextParser parse, vtkPolyData* output) {
  if (!file || !*file) {
    vtkErrorWithObjectMacro(reader, "no FileName given");
    return 0;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    vtkErrorWithObjectMacro(reader, "'" << file << "': cannot open the file");
    return 0;
  }
  std::ostringstream text;
  text << in.rdbuf();
  reader->UpdateProgress(0.3);
  TriMesh mesh;
  std::vector<std::string> warnings;
  InputNumbering numbering;  // the file's faces, when polygons were split
  const Status s = parse(text.str(), mesh, &warnings, &numbering);
  if (!s.ok()) {
    vtkErrorWithObjectMacro(reader, "'" << file << "': " << s.message);
    return 0;
  }
  for (const auto& w : warnings) vtkWarningWithObjectMacro(reader, "'" << file << "': " << w);
  reader->UpdateProgress(0.8);
  output->ShallowCopy(trimesh_to_polydata(mesh, &numbering));
  reader->UpdateProgress(1.0);
  return 1;
}

}  // namespace shellmaps
