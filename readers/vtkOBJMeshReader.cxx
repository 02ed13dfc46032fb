#include "vtkOBJMeshReader.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "readers/parse/obj_parse.h"
#include "readers/trimesh_polydata.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkOBJMeshReader);

vtkOBJMeshReader::vtkOBJMeshReader() { this->SetNumberOfInputPorts(0); }

vtkOBJMeshReader::~vtkOBJMeshReader() { this->SetFileName(nullptr); }

int vtkOBJMeshReader::CanReadFile(const char* name) {
  if (!name) return 0;
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::error_code ec;
  return ext == ".obj" && std::filesystem::is_regular_file(name, ec) ? 1 : 0;
}

int vtkOBJMeshReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector) {
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->FileName || !*this->FileName) {
    vtkErrorMacro("no FileName given");
    return 0;
  }
  std::ifstream in(this->FileName, std::ios::binary);
  if (!in) {
    vtkErrorMacro("'" << this->FileName << "': cannot open the file");
    return 0;
  }
  std::ostringstream text;
  text << in.rdbuf();
  this->UpdateProgress(0.3);
  shellmaps::TriMesh mesh;
  std::vector<std::string> warnings;
  const shellmaps::Status s = shellmaps::parse_obj(text.str(), mesh, &warnings);
  if (!s.ok()) {
    vtkErrorMacro("'" << this->FileName << "': " << s.message);
    return 0;
  }
  for (const auto& w : warnings) vtkWarningMacro("'" << this->FileName << "': " << w);
  this->UpdateProgress(0.8);
  output->ShallowCopy(shellmaps::trimesh_to_polydata(mesh));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkOBJMeshReader::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
