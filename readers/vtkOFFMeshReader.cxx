#include "vtkOFFMeshReader.h"

#include "readers/parse/off_parse.h"
#include "readers/mesh_file_request.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkOFFMeshReader);

vtkOFFMeshReader::vtkOFFMeshReader() { this->SetNumberOfInputPorts(0); }

vtkOFFMeshReader::~vtkOFFMeshReader() { this->SetFileName(nullptr); }

int vtkOFFMeshReader::CanReadFile(const char* name) { return shellmaps::is_mesh_file(name, ".off"); }

int vtkOFFMeshReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector) {
  return shellmaps::read_mesh_file(this, this->FileName, &shellmaps::parse_off, vtkPolyData::GetData(outputVector, 0));
}

void vtkOFFMeshReader::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
