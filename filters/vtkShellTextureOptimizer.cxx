// vtkShellTextureOptimizer: a thin adapter from the shell grid to core/texture_optimizer.h (spec §7).
#include "vtkShellTextureOptimizer.h"

#include <string>

#include "core/texture_optimizer.h"
#include "shell_array_names.h"
#include "shell_grid.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkShellTextureOptimizer);

namespace {

void set_field(vtkFieldData* fd, const char* name, double value) {
  fd->RemoveArray(name);
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void set_field_id(vtkFieldData* fd, const char* name, long long value) {
  fd->RemoveArray(name);
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(static_cast<vtkIdType>(value));
  fd->AddArray(a);
}

}  // namespace

vtkShellTextureOptimizer::vtkShellTextureOptimizer() = default;

void vtkShellTextureOptimizer::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "AllLayers: " << (this->AllLayers ? "on" : "off") << "\n";
  os << indent << "Directions: " << this->Directions << "\n";
}

int vtkShellTextureOptimizer::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                          vtkInformationVector* outputVector) {
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output) {
    vtkErrorMacro(<< "vtkShellTextureOptimizer needs a vtkUnstructuredGrid input");
    return 0;
  }
  // 1-2. Validate and convert.
  shellmaps::Shell shell;
  const shellmaps::Status st = shellmaps::grid_to_shell(input, shell);
  if (!st.ok()) {
    vtkErrorMacro(<< st.message << " (is it a shell from vtkShellGenerator?)");
    return 0;
  }
  if (shell.base_vertices <= 0 || shell.base_faces <= 0) {
    vtkErrorMacro(<< "the input has no field data " << shellmaps::arrays::BaseVertices << " / "
                  << shellmaps::arrays::BaseFaces << " (is it a shell from vtkShellGenerator?)");
    return 0;
  }
  this->UpdateProgress(0.05);
  if (this->CheckAbort()) return 1;

  // 3. Run.
  shellmaps::TextureOptimizerOptions o;
  o.iterations = this->Iterations;
  o.seed = static_cast<std::uint64_t>(static_cast<unsigned int>(this->Seed));
  o.all_layers = this->AllLayers;
  o.directions = this->Directions;
  shellmaps::Progress progress;
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.05 + 0.9 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };
  const shellmaps::TextureOptimizerResult r = shellmaps::optimize_texture_space(shell, o, progress);
  if (r.aborted) return 1;
  if (!r.status.ok()) {
    vtkErrorMacro(<< r.status.message);
    return 0;
  }

  // 4. Convert back: the input with the new TextureCorners and the figures.
  output->ShallowCopy(input);
  vtkNew<vtkDoubleArray> tc;
  tc->SetName(shellmaps::arrays::TextureCorners);
  tc->SetNumberOfComponents(12);
  tc->SetNumberOfTuples(r.texture_corners.rows());
  for (Eigen::Index t = 0; t < r.texture_corners.rows(); ++t) tc->SetTypedTuple(t, &r.texture_corners(t, 0));
  output->GetCellData()->RemoveArray(shellmaps::arrays::TextureCorners);
  output->GetCellData()->AddArray(tc);
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData()) fd->DeepCopy(input->GetFieldData());
  set_field(fd, "L2Before", r.before.l2);
  set_field(fd, "L2After", r.after.l2);
  set_field(fd, "LinfBefore", r.before.linf);
  set_field(fd, "LinfAfter", r.after.linf);
  set_field_id(fd, "InvertedBefore", r.before.inverted);
  set_field_id(fd, "InvertedAfter", r.after.inverted);
  set_field_id(fd, "OptimizerIterations", r.iterations);
  set_field_id(fd, "MovedVertices", r.moved_vertices);
  set_field_id(fd, "MovableVertices", r.movable_vertices);
  set_field_id(fd, "AcceptedMoves", r.accepted_moves);
  set_field(fd, "OptimizerTime", r.time_s);
  output->SetFieldData(fd);
  this->UpdateProgress(1.0);
  return 1;
}
