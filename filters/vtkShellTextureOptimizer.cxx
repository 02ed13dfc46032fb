// vtkShellTextureOptimizer: a thin adapter from the shell grid to core/texture/texture_optimizer.h (spec §7).
#include "vtkShellTextureOptimizer.h"

#include <string>

#include "field_data.h"
#include "core/texture/texture_optimizer.h"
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
  shellmaps::set_field_value(fd, "L2Before", r.before.l2);
  shellmaps::set_field_value(fd, "L2After", r.after.l2);
  shellmaps::set_field_value(fd, "LinfBefore", r.before.linf);
  shellmaps::set_field_value(fd, "LinfAfter", r.after.linf);
  shellmaps::set_field_count(fd, "InvertedBefore", r.before.inverted);
  shellmaps::set_field_count(fd, "InvertedAfter", r.after.inverted);
  shellmaps::set_field_count(fd, "OptimizerIterations", r.iterations);
  shellmaps::set_field_count(fd, "MovedVertices", r.moved_vertices);
  shellmaps::set_field_count(fd, "MovableVertices", r.movable_vertices);
  shellmaps::set_field_count(fd, "AcceptedMoves", r.accepted_moves);
  shellmaps::set_field_value(fd, "OptimizerTime", r.time_s);
  output->SetFieldData(fd);
  this->UpdateProgress(1.0);
  return 1;
}
