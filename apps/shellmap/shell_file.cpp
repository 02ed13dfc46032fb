#include "shell_file.h"

#include <filesystem>

#include "command.h"
#include "vtkUnstructuredGrid.h"

namespace shellmap {

vtkSmartPointer<vtkXMLUnstructuredGridReader> read_shell_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(path.c_str());
  if (!reader->CanReadFile(path.c_str())) throw InputError(path + ": not a VTK XML unstructured grid (.vtu)");
  reader->Update();
  if (reader->GetErrorCode() != 0 || !reader->GetOutput())
    throw InputError(path + ": could not be read as a .vtu file");
  if (reader->GetOutput()->GetNumberOfCells() == 0) throw InputError(path + ": the grid has no cells");
  return reader;
}

}  // namespace shellmap
