// vtkTetStretch: a thin adapter from the shell grid to core/stretch/tet_stretch.h (spec §6).
#include "vtkTetStretch.h"

#include <algorithm>
#include <string>

#include "field_data.h"
#include "core/stretch/tet_stretch.h"
#include "shell_array_names.h"
#include "shell_grid.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkTetStretch);

namespace {

vtkSmartPointer<vtkDoubleArray> cell_array(const char* name, const Eigen::VectorXd& v) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(v.size());
  std::copy(v.data(), v.data() + v.size(), a->GetPointer(0));
  return a;
}

}  // namespace

vtkTetStretch::vtkTetStretch() = default;

void vtkTetStretch::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "ReduceAcrossProcesses: " << (this->ReduceAcrossProcesses ? "on" : "off") << "\n";
}

int vtkTetStretch::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                               vtkInformationVector* outputVector) {
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output) {
    vtkErrorMacro(<< "vtkTetStretch needs a vtkUnstructuredGrid input");
    return 0;
  }
  // 1-2. Validate and convert (filters/shell_grid.h, as every shell filter). An empty grid needs
  // no TextureCorners.
  const vtkIdType nt = input->GetNumberOfCells();
  shellmaps::Shell shell;
  if (nt > 0 || input->GetCellData()->GetArray(shellmaps::arrays::TextureCorners)) {
    const shellmaps::Status st = shellmaps::grid_to_shell(input, shell);
    if (!st.ok()) {
      vtkErrorMacro(<< st.message << " (is it a shell from vtkShellGenerator?)");
      return 0;
    }
  }
  this->UpdateProgress(0.1);
  if (this->CheckAbort()) return 1;

  // 3. Run.
  shellmaps::Progress progress;
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.1 + 0.8 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };
  const shellmaps::TetStretch s = shellmaps::compute_tet_stretch(shell, progress, this->NumberOfThreads);
  if (s.aborted) return 1;
  shellmaps::StretchSums sums = shellmaps::stretch_sums(s, this->NumberOfThreads);

  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (this->ReduceAcrossProcesses && controller && controller->GetNumberOfProcesses() > 1) {
    double in_sum[3] = {sums.l2sq_v, sums.v, sums.v_tex}, out_sum[3];
    double in_max = sums.linf_max, out_max = 0;
    vtkIdType in_cnt[2] = {static_cast<vtkIdType>(sums.inverted), static_cast<vtkIdType>(sums.tets)}, out_cnt[2];
    controller->AllReduce(in_sum, out_sum, 3, vtkCommunicator::SUM_OP);
    controller->AllReduce(&in_max, &out_max, 1, vtkCommunicator::MAX_OP);
    controller->AllReduce(in_cnt, out_cnt, 2, vtkCommunicator::SUM_OP);
    sums.l2sq_v = out_sum[0];
    sums.v = out_sum[1];
    sums.v_tex = out_sum[2];
    sums.linf_max = out_max;
    sums.inverted = out_cnt[0];
    sums.tets = out_cnt[1];
  }
  const shellmaps::GlobalStretch g = shellmaps::finalize_stretch(sums);
  this->UpdateProgress(0.9);

  // 4. Convert back.
  output->ShallowCopy(input);
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(cell_array("L2Stretch", s.l2));
  cd->AddArray(cell_array("LinfStretch", s.linf));
  cd->AddArray(cell_array("MinSingularValue", s.min_singular));
  cd->AddArray(cell_array("JacobianDeterminant", s.det_j));
  cd->AddArray(cell_array("ShellVolume", s.shell_volume));
  cd->AddArray(cell_array("TextureVolume", s.texture_volume));
  // Each tet's L2 stretch times the global normalization of spec §6 (GlobalL2Stretch /
  // GlobalL2StretchRaw): scale-free, 1 for a similarity, the array ParaView colours by.
  const double factor = g.l2_raw > 0.0 ? g.l2 / g.l2_raw : 0.0;
  cd->AddArray(cell_array("NormalizedL2Stretch", s.l2 * factor));
  cd->SetActiveScalars("NormalizedL2Stretch");
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData()) fd->DeepCopy(input->GetFieldData());
  shellmaps::set_field_value(fd, "GlobalL2Stretch", g.l2);
  shellmaps::set_field_value(fd, "GlobalL2StretchRaw", g.l2_raw);
  shellmaps::set_field_value(fd, "GlobalLinfStretch", g.linf);
  shellmaps::set_field_value(fd, "GlobalLinfStretchRaw", g.linf_raw);
  shellmaps::set_field_count(fd, "InvertedTetCount", g.inverted);
  shellmaps::set_field_count(fd, "TetCount", g.tets);
  output->SetFieldData(fd);
  this->UpdateProgress(1.0);
  return 1;
}
