// vtkShellValidity: a thin adapter from the shell grid to core/validity/shell_intersections.h (spec §5).
#include "vtkShellValidity.h"

#include <string>

#include "core/validity/shell_intersections.h"
#include "field_data.h"
#include "shell_grid.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkShellValidity);

namespace {

vtkSmartPointer<vtkUnsignedCharArray> flag_array(const char* name, vtkIdType n) {
  auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  a->FillValue(0);
  return a;
}

// Flags the three tets of the prism whose top is face f of layer l (l >= 1).
void flag_top_face(vtkUnsignedCharArray* a, const shellmaps::Shell& s, int l, int f) {
  const vtkIdType prism = static_cast<vtkIdType>(l - 1) * s.base_faces + f;
  for (int j = 0; j < 3; ++j) a->SetValue(3 * prism + j, 1);
}

}  // namespace

vtkShellValidity::vtkShellValidity() = default;

void vtkShellValidity::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}

int vtkShellValidity::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                  vtkInformationVector* outputVector) {
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output) {
    vtkErrorMacro(<< "vtkShellValidity needs a vtkUnstructuredGrid input");
    return 0;
  }
  // 1-2. Validate and convert (grid_to_shell names the first bad cell or missing array).
  shellmaps::Shell shell;
  shellmaps::Status st = shellmaps::grid_to_shell(input, shell);
  if (!st.ok()) {
    vtkErrorMacro(<< "not a shell grid: " << st.message);
    return 0;
  }
  // Without the BaseVertices / BaseFaces field data, the contract's layout still fixes them.
  if (shell.layers < 1) shell.layers = 1;
  if (shell.base_faces <= 0 && shell.num_tets() % (3 * shell.layers) == 0)
    shell.base_faces = shell.num_tets() / (3 * shell.layers);
  if (shell.base_vertices <= 0 && shell.num_points() % (shell.layers + 1) == 0)
    shell.base_vertices = shell.num_points() / (shell.layers + 1);
  this->UpdateProgress(0.1);
  if (this->CheckAbort()) return 1;
  // 3. Run.
  shellmaps::Progress progress;
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.1 + 0.8 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };
  const shellmaps::ShellIntersections r = shellmaps::detect_shell_intersections(shell, this->NumberOfThreads, progress);
  if (r.status.code == shellmaps::StatusCode::Aborted) return 1;
  if (!r.status.ok()) {
    vtkErrorMacro(<< "validity check failed: " << r.status.message);
    return 0;
  }
  // 4. Convert back.
  const vtkIdType nt = shell.num_tets();
  auto inverted = flag_array("InvertedTet", nt), self = flag_array("SelfIntersectingFace", nt),
       base = flag_array("BaseIntersectingFace", nt), degenerate = flag_array("DegenerateFace", nt),
       any = flag_array("Offending", nt);
  for (int t : r.inverted_tets) inverted->SetValue(t, 1);
  for (const shellmaps::FacePair& p : r.offset_pairs) {
    flag_top_face(self, shell, p.layer_a, p.face_a);
    flag_top_face(self, shell, p.layer_b, p.face_b);
  }
  for (const shellmaps::FacePair& p : r.base_pairs) flag_top_face(base, shell, p.layer_a, p.face_a);
  for (int g : r.degenerate_faces) flag_top_face(degenerate, shell, g / shell.base_faces, g % shell.base_faces);
  for (vtkIdType t = 0; t < nt; ++t)
    any->SetValue(t, inverted->GetValue(t) | self->GetValue(t) | base->GetValue(t) | degenerate->GetValue(t));
  output->ShallowCopy(input);
  vtkCellData* cd = output->GetCellData();
  for (auto* a : {inverted.Get(), self.Get(), base.Get(), degenerate.Get(), any.Get()}) {
    cd->RemoveArray(a->GetName());
    cd->AddArray(a);
  }
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData()) fd->DeepCopy(input->GetFieldData());
  shellmaps::set_field_count(fd, "OffsetSelfIntersections", static_cast<vtkIdType>(r.offset_self_intersections()));
  shellmaps::set_field_count(fd, "OffsetBaseIntersections", static_cast<vtkIdType>(r.offset_base_intersections()));
  shellmaps::set_field_count(fd, "InvertedTets", static_cast<vtkIdType>(r.num_inverted_tets()));
  shellmaps::set_field_count(fd, "DegenerateFaces", static_cast<vtkIdType>(r.degenerate_faces.size()));
  shellmaps::set_field_count(fd, "PinnedTets", static_cast<vtkIdType>(r.pinned_tets.size()));  // spec §10
  shellmaps::set_field_flag(fd, "Valid", r.valid());
  shellmaps::set_field_value(fd, "DetectionSeconds", r.seconds);
  output->SetFieldData(fd);
  this->UpdateProgress(1.0);
  return 1;
}
