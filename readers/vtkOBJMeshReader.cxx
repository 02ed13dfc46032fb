#include "vtkOBJMeshReader.h"

#include "readers/parse/obj_parse.h"
#include "readers/mesh_file_request.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkOBJMeshReader);

vtkOBJMeshReader::vtkOBJMeshReader() { this->SetNumberOfInputPorts(0); }

vtkOBJMeshReader::~vtkOBJMeshReader() { this->SetFileName(nullptr); }

int vtkOBJMeshReader::CanReadFile(const char* name) { return shellmaps::is_mesh_file(name, ".obj"); }

int vtkOBJMeshReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector) {
  return shellmaps::read_mesh_file(this, this->FileName, &shellmaps::parse_obj, vtkPolyData::GetData(outputVector, 0));
}

void vtkOBJMeshReader::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
