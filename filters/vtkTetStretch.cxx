// vtkTetStretch: a thin adapter from the shell grid to core/stretch/tet_stretch.h (spec §6).
#include "vtkTetStretch.h"

#include "core/validity/finite_values.h"

#include <algorithm>
#include <string>

#include "field_data.h"
#include "core/stretch/tet_stretch.h"
#include "shell_array_names.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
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
  // 1. Validate.
  const vtkIdType nt = input->GetNumberOfCells(), np = input->GetNumberOfPoints();
  vtkDataArray* tc = input->GetCellData()->GetArray(shellmaps::arrays::TextureCorners);
  if (nt > 0 && (!tc || tc->GetNumberOfComponents() != 12 || tc->GetNumberOfTuples() != nt)) {
    vtkErrorMacro(<< "the input has no cell array '" << shellmaps::arrays::TextureCorners
                  << "' of 12 components per cell (is it a shell from vtkShellGenerator?)");
    return 0;
  }
  // 2. Convert to plain arrays.
  shellmaps::MatrixX3d X(np, 3);
  for (vtkIdType i = 0; i < np; ++i) input->GetPoint(i, &X(i, 0));
  shellmaps::MatrixX4i T(nt, 4);
  for (vtkIdType t = 0; t < nt; ++t) {
    if (input->GetCellType(t) != VTK_TETRA) {
      vtkErrorMacro(<< "cell " << t << " is not a tetrahedron (VTK cell type " << input->GetCellType(t)
                    << "); vtkTetStretch measures tet shells only");
      return 0;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    input->GetCellPoints(t, npts, pts);
    if (npts != 4) {  // a file's cell type and its offsets may disagree
      vtkErrorMacro(<< "tet " << t << " has " << npts << " points, not 4");
      return 0;
    }
    for (int j = 0; j < 4; ++j) {
      if (pts[j] < 0 || pts[j] >= np) {
        vtkErrorMacro(<< "tet " << t << " has point index " << pts[j] << " out of range [0, " << np << ")");
        return 0;
      }
      T(t, j) = static_cast<int>(pts[j]);
    }
  }
  shellmaps::MatrixX12d TC(nt, 12);
  for (vtkIdType t = 0; t < nt; ++t) tc->GetTuple(t, &TC(t, 0));
  if (const shellmaps::Status finite = shellmaps::check_shell_finite(X, TC); !finite.ok()) {
    vtkErrorMacro(<< finite.message);
    return 0;
  }
  Eigen::VectorXi orientation;
  if (vtkDataArray* o = input->GetCellData()->GetArray(shellmaps::arrays::TextureOrientation)) {
    if (o->GetNumberOfTuples() == nt) {
      orientation.resize(nt);
      for (vtkIdType t = 0; t < nt; ++t) orientation[t] = o->GetTuple1(t) < 0 ? -1 : 1;
    }
  }
  this->UpdateProgress(0.1);
  if (this->CheckAbort()) return 1;

  // 3. Run.
  shellmaps::Progress progress;
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.1 + 0.8 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };
  const shellmaps::TetStretch s = shellmaps::compute_tet_stretch(X, T, TC, orientation, progress, this->NumberOfThreads);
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
