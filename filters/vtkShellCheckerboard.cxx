// vtkShellCheckerboard: a thin adapter from VTK data to core/mapping/shell_map.h and core/mapping/checkerboard.h.
#include "vtkShellCheckerboard.h"

#include <algorithm>
#include <string>

#include "core/mapping/checkerboard.h"
#include "core/mapping/geometric_texture.h"
#include "core/mapping/shell_map.h"
#include "shell_grid.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkShellCheckerboard);

vtkShellCheckerboard::vtkShellCheckerboard() { this->SetNumberOfInputPorts(2); }

void vtkShellCheckerboard::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CellSize: " << this->CellSize << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}

int vtkShellCheckerboard::FillInputPortInformation(int port, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkDataSet" : "vtkUnstructuredGrid");
  return 1;
}

int vtkShellCheckerboard::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector) {
  // 1. Validate.
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::GetData(inputVector[1], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  if (!input || !output) {
    vtkErrorMacro(<< "input 0 must be a dataset lying in the shell");
    return 0;
  }
  if (!grid) {
    vtkErrorMacro(<< "input 1 must be the shell grid (vtkUnstructuredGrid)");
    return 0;
  }
  shellmaps::Shell shell;
  shellmaps::Status st = shellmaps::grid_to_shell(grid, shell);
  if (st.ok() && shell.num_tets() == 0) st = shellmaps::Status::Error(shellmaps::StatusCode::InvalidMesh, "it has no tets");
  if (!st.ok()) {
    vtkErrorMacro(<< "input 1 is not a shell grid: " << st.message);
    return 0;
  }
  // 2. Convert.
  shellmaps::ShellMap map;
  st = map.build(shell, false, true);
  if (!st.ok()) {
    vtkErrorMacro(<< "input 1 is not a usable shell: " << st.message);
    return 0;
  }
  const vtkIdType np = input->GetNumberOfPoints();
  shellmaps::MatrixX3d Q(np, 3);
  for (vtkIdType i = 0; i < np; ++i) input->GetPoint(i, &Q(i, 0));
  this->UpdateProgress(0.2);
  if (this->CheckAbort()) return 1;
  // 3. Run: inverse map, then the checkerboard of the texture points.
  shellmaps::Progress progress;
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.2 + 0.7 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };
  const shellmaps::MappedPoints m = map.to_texture(Q, progress, this->NumberOfThreads);
  if (m.aborted) return 1;
  const shellmaps::TextureDomain d = shellmaps::texture_domain(shell.texture_corners);
  double cell = this->CellSize;
  if (!(cell > 0)) {
    const double H = d.hi[2] - d.lo[2];
    cell = H > 0 ? 0.5 * H : 0.1 * std::min(d.hi[0] - d.lo[0], d.hi[1] - d.lo[1]);
  }
  const Eigen::Vector3d origin(d.lo[0], d.lo[1], d.lo[2] - 0.5 * cell);
  Eigen::VectorXi parity;
  st = shellmaps::checkerboard(m.points, cell, parity, origin);
  if (!st.ok()) {
    vtkErrorMacro(<< st.message);
    return 0;
  }
  // 4. Convert back.
  output->ShallowCopy(input);
  vtkNew<vtkIntArray> board;
  board->SetName("Checkerboard");
  board->SetNumberOfTuples(np);
  vtkNew<vtkDoubleArray> tex;
  tex->SetName("TexturePoint");
  tex->SetNumberOfComponents(3);
  tex->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i) {
    board->SetValue(i, m.tet[i] < 0 ? -1 : parity[i]);
    tex->SetTuple(i, &m.points(i, 0));
  }
  vtkPointData* pd = output->GetPointData();
  pd->RemoveArray("Checkerboard");
  pd->RemoveArray("TexturePoint");
  pd->AddArray(board);
  pd->AddArray(tex);
  pd->SetActiveScalars("Checkerboard");
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData()) fd->DeepCopy(input->GetFieldData());
  vtkNew<vtkDoubleArray> size;
  size->SetName("CheckerboardCellSize");
  size->InsertNextValue(cell);
  fd->RemoveArray("CheckerboardCellSize");
  fd->AddArray(size);
  vtkNew<vtkIdTypeArray> outside;
  outside->SetName("OutsidePoints");
  outside->InsertNextValue(static_cast<vtkIdType>(m.outside));
  fd->RemoveArray("OutsidePoints");
  fd->AddArray(outside);
  output->SetFieldData(fd);
  this->UpdateProgress(1.0);
  return 1;
}
