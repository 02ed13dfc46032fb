// vtkShellGenerator: converts vtkPolyData to the core TriMesh, runs generate_shell
// (core/generation/shell_generation.h) and converts the shell back (filters/shell_grid.h). RequestData
// follows vtkPolyDataNormals: validate, convert, run, convert back.
#include "vtkShellGenerator.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/shell/face_of_tet.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/mesh_orientation.h"
#include "core/generation/shell_generation.h"
#include "distributed_shell.h"
#include "field_data.h"
#include "gather_pieces.h"
#include "readers/trimesh_polydata.h"
#include "shell_array_names.h"
#include "shell_grid.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkCellData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkShellGenerator);

namespace {

// Method holds an OffsetMethod's value; its name comes from core/offset/offset_method.h.
static_assert(static_cast<int>(shellmaps::OffsetMethod::Poisson) == vtkShellGenerator::POISSON &&
                  static_cast<int>(shellmaps::OffsetMethod::PoissonLsq) == vtkShellGenerator::POISSON_LSQ &&
                  static_cast<int>(shellmaps::OffsetMethod::Normal) == vtkShellGenerator::NORMAL &&
                  static_cast<int>(shellmaps::OffsetMethod::DistanceGradient) == vtkShellGenerator::DISTANCE_GRADIENT &&
                  static_cast<int>(shellmaps::OffsetMethod::Barrier) == vtkShellGenerator::BARRIER,
              "vtkShellGenerator's method codes are the OffsetMethod values");
static_assert(static_cast<int>(shellmaps::TextureSpaceKind::Intrinsic) == vtkShellGenerator::TEXTURE_INTRINSIC &&
                  static_cast<int>(shellmaps::TextureSpaceKind::UV) == vtkShellGenerator::TEXTURE_UV &&
                  static_cast<int>(shellmaps::TextureSpaceKind::LSCM) == vtkShellGenerator::TEXTURE_LSCM &&
                  static_cast<int>(shellmaps::TextureSpaceKind::Atlas) == vtkShellGenerator::TEXTURE_ATLAS,
              "vtkShellGenerator's texture codes are the TextureSpaceKind values");

const char* method_label(int m) {
  if (m < vtkShellGenerator::POISSON || m > vtkShellGenerator::BARRIER) return "unknown";
  return shellmaps::to_string(static_cast<shellmaps::OffsetMethod>(m));
}

}  // namespace

vtkShellGenerator::vtkShellGenerator() {
  const shellmaps::ShellOptions defaults;  // the one home of these defaults
  this->Method = static_cast<int>(defaults.method);
  this->Height = defaults.height;
  this->HeightIsFraction = defaults.height_is_fraction;
  this->Layers = defaults.layers;
  this->BarrierIterations = defaults.barrier.max_iterations;
  this->BarrierTolerance = defaults.barrier.tolerance;
  this->MaxHeightRatio = defaults.max_height_ratio;
  this->SetNumberOfOutputPorts(2);
}

vtkPolyData* vtkShellGenerator::GetOffsetSurface() { return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1)); }

void vtkShellGenerator::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << " (" << method_label(this->Method) << ")\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "HeightIsFraction: " << (this->HeightIsFraction ? "on" : "off") << "\n";
  os << indent << "HeightArrayName: " << (this->HeightArrayName.empty() ? "(none)" : this->HeightArrayName) << "\n";
  os << indent << "Layers: " << this->Layers << "\n";
  os << indent << "TextureSpace: " << this->TextureSpace << "\n";
  os << indent << "PreventIntersections: " << (this->PreventIntersections ? "on" : "off") << "\n";
  os << indent << "BarrierIterations: " << this->BarrierIterations << "\n";
  os << indent << "BarrierTolerance: " << this->BarrierTolerance << "\n";
  os << indent << "Solver: " << (this->Solver == SOLVER_DISTRIBUTED ? "distributed" : "direct") << "\n";
  os << indent << "MaxGatheredFaces: " << this->MaxGatheredFaces << "\n";
  os << indent << "MaxHeightRatio: " << this->MaxHeightRatio << "\n";
  os << indent << "LastErrorMessage: " << this->LastErrorMessage << "\n";
}

int vtkShellGenerator::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkShellGenerator::FillOutputPortInformation(int port, vtkInformation* info) {
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkShellGenerator::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                   vtkInformationVector* outputVector) {
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* grid_out = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* surface_out = vtkPolyData::GetData(outputVector, 1);
  this->LastErrorMessage.clear();
  auto fail = [this](const std::string& message) {
    this->LastErrorMessage = message;
    vtkErrorMacro(<< message);
    return 0;
  };
  if (!grid_out || !surface_out) return fail("vtkShellGenerator needs a vtkPolyData input");
  if (this->Solver == SOLVER_DISTRIBUTED && this->Method == POISSON)
    return this->RequestDistributed(input, grid_out, surface_out);
  // 0. MPI: the solve is global, so the pieces are gathered and the shell is built on rank 0;
  // the other ranks output empty pieces (collective: before any early return).
  vtkSmartPointer<vtkPolyData> whole;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1) {
    whole = shellmaps::gather_pieces_on_root(input, controller);
    if (controller->GetLocalProcessId() != 0) {
      this->UpdateProgress(1.0);
      return 1;
    }
    input = whole;
  }
  if (!input) return fail("vtkShellGenerator needs a vtkPolyData input");

  // 1. Validate the parameters and convert the input (fails on non-finite points, short cells).
  const std::string height_array = this->HeightArrayName == "None" ? std::string() : this->HeightArrayName;
  if (!(this->Height > 0.0) && height_array.empty())
    return fail("height must be > 0, got " + std::to_string(this->Height));
  shellmaps::TriMesh mesh;
  std::vector<std::string> warnings;
  shellmaps::InputNumbering numbering;  // messages and BaseVertexId name the input's ids
  shellmaps::Status st = shellmaps::polydata_to_trimesh(input, mesh, &warnings, &numbering);
  for (const auto& w : warnings) vtkWarningMacro(<< w);
  if (!st.ok()) return fail(st.message);
  auto fail_at = [&](const shellmaps::Status& s) { return fail(shellmaps::in_input_numbering(s.message, numbering)); };
  if (mesh.num_faces() == 0) return fail("the input has no triangles");
  const bool gathered_for_distributed = this->Solver == SOLVER_DISTRIBUTED;  // methods other than poisson
  if (gathered_for_distributed && static_cast<double>(mesh.num_faces()) * this->Layers > this->MaxGatheredFaces)
    return fail("method " + std::string(method_label(this->Method)) + " is solved gathered on rank 0, and " +
                std::to_string(mesh.num_faces()) + " faces x " + std::to_string(this->Layers) +
                " layers exceed MaxGatheredFaces (" + std::to_string(this->MaxGatheredFaces) +
                "): use Method poisson with Solver distributed");
  // 2. Faces against their neighbours flipped, closed components turned outward (refused only
  // when not orientable); then the preconditions of shell generation, naming what is wrong.
  const shellmaps::OrientationRepair orientation = shellmaps::orient_faces(mesh);
  if (!orientation.status.ok()) return fail_at(orientation.status);
  if (orientation.flipped_faces > 0)
    vtkWarningMacro(<< "reoriented " << orientation.flipped_faces << " of " << mesh.num_faces() << " faces ("
                    << orientation.minority_faces << " against the majority of their component, "
                    << orientation.inverted_components << " closed component(s) turned outward)");
  st = shellmaps::validate_for_shell(mesh);
  if (!st.ok()) return fail_at(st);

  shellmaps::ShellOptions options;
  options.method = static_cast<shellmaps::OffsetMethod>(this->Method);
  if (this->Method > BARRIER) return fail("unknown method " + std::to_string(this->Method));
  options.height = this->Height;
  options.height_is_fraction = this->HeightIsFraction;
  options.layers = this->Layers;
  options.prevent_intersections = this->PreventIntersections;
  options.barrier.max_iterations = this->BarrierIterations;
  options.barrier.tolerance = this->BarrierTolerance;
  options.max_height_ratio = this->MaxHeightRatio;
  if (!height_array.empty()) {
    vtkDataArray* a = input->GetPointData()->GetArray(height_array.c_str());
    if (!a) return fail("the input has no point array '" + height_array + "' for the height");
    if (a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() != mesh.num_vertices())
      return fail("the height array '" + height_array + "' must have 1 component per point (" +
                  std::to_string(mesh.num_vertices()) + " points)");
    options.vertex_height.resize(mesh.num_vertices());
    for (int i = 0; i < mesh.num_vertices(); ++i) {
      const double v = a->GetTuple1(i);
      if (!std::isfinite(v) || v <= 0.0)
        return fail("height array '" + height_array + "' is " + std::to_string(v) + " at vertex " +
                    std::to_string(numbering.input_vertex(i)) + ", must be > 0");
      options.vertex_height[i] = v;
    }
  }
  if (this->TextureSpace == TEXTURE_UV && !mesh.has_uv())
    return fail("texture space 'uv' needs per-corner UVs (cell array CornerUV or point texture coordinates)");
  // Auto: the mesh's UVs when it has them, else the stretch-driven atlas, so the shell always
  // has a shared texture domain to map tiles over; intrinsic only when asked for.
  const bool uv = this->TextureSpace == TEXTURE_UV || (this->TextureSpace == TEXTURE_AUTO && mesh.has_uv());
  options.texture = uv ? shellmaps::TextureSpaceKind::UV : shellmaps::TextureSpaceKind::Atlas;
  if (this->TextureSpace == TEXTURE_INTRINSIC) options.texture = shellmaps::TextureSpaceKind::Intrinsic;
  if (this->TextureSpace == TEXTURE_LSCM) options.texture = shellmaps::TextureSpaceKind::LSCM;
  this->UpdateProgress(0.05);
  if (this->CheckAbort()) return 1;

  // 3. Run.
  shellmaps::Progress progress;
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.05 + 0.85 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };
  const shellmaps::ShellResult result = shellmaps::generate_shell(mesh, options, progress);
  if (result.status.code == shellmaps::StatusCode::Aborted) return 1;
  if (!result.status.ok()) return fail_at(result.status);
  this->UpdateProgress(0.9);

  // 4. Convert back: the tet grid of the contract and the offset surface (layer k).
  shellmaps::ShellGridLabels labels;
  labels.method = shellmaps::to_string(options.method);
  labels.texture_space = shellmaps::to_string(options.texture);
  labels.input = &numbering;  // BaseVertexId in the input's numbering
  vtkSmartPointer<vtkUnstructuredGrid> grid = shellmaps::shell_to_grid(result.shell, labels);
  vtkFieldData* fd = grid->GetFieldData();
  shellmaps::set_field_value(fd, "TimeAssemble", result.time.assemble);
  shellmaps::set_field_value(fd, "TimeFactor", result.time.factor);
  shellmaps::set_field_value(fd, "TimeSolve", result.time.solve);
  shellmaps::set_field_value(fd, "TimeTotal", result.time.total);
  shellmaps::set_field_value(fd, "HeightAbsolute", result.height);
  shellmaps::set_field_value(fd, "ReorientedFaces", orientation.flipped_faces);
  if (gathered_for_distributed) shellmaps::set_field_text(fd, "Solver", "direct (gathered on rank 0)");
  shellmaps::set_field_value(fd, "MaxOffsetOverH", result.max_offset_over_h);
  shellmaps::set_field_value(fd, "MeanOffsetOverH", result.mean_offset_over_h);
  shellmaps::set_field_value(fd, "MaxHeightRatio", options.max_height_ratio);
  if (options.method == shellmaps::OffsetMethod::Barrier) {
    shellmaps::set_field_value(fd, "BarrierIterations", result.iterations);
    shellmaps::set_field_value(fd, "EnergyStart", result.energy_start);
    shellmaps::set_field_value(fd, "EnergyEnd", result.energy_end);
    // Never worse than the paper's method: the valid Poisson shell is returned where its L2n is lower.
    shellmaps::set_field_value(fd, "GuardKeptPoisson", result.guard_kept_poisson ? 1 : 0);
    shellmaps::set_field_value(fd, "GuardBarrierL2n", result.guard_barrier_l2n);
    shellmaps::set_field_value(fd, "GuardPoissonL2n", result.guard_poisson_l2n);
  }
  if (this->PreventIntersections) {  // spec §5: the height each point and prism reached
    const Eigen::Index nb = result.shell.base_vertices, nf = result.shell.base_faces;
    vtkNew<vtkDoubleArray> ph, ch;
    ph->SetName("AchievedHeight");
    ph->SetNumberOfTuples(grid->GetNumberOfPoints());
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
      ph->SetValue(i, result.achieved_vertex_height.size() == nb ? result.achieved_vertex_height[i % nb] : 0.0);
    ch->SetName("AchievedHeight");
    ch->SetNumberOfTuples(grid->GetNumberOfCells());
    for (vtkIdType t = 0; t < grid->GetNumberOfCells(); ++t)
      ch->SetValue(t, result.achieved_face_height.size() == nf ? result.achieved_face_height[shellmaps::face_of_tet(result.shell, static_cast<int>(t))] : 0.0);
    grid->GetPointData()->AddArray(ph);
    grid->GetCellData()->AddArray(ch);
    shellmaps::set_field_value(fd, "MinAchievedHeightFraction", result.min_achieved_height_fraction);
    shellmaps::set_field_value(fd, "PreventionIterations", result.prevention_iterations);
    shellmaps::set_field_value(fd, "RedirectedVertices", result.redirected_vertices);
    if (!result.prevention_stop.empty()) shellmaps::set_field_text(fd, "PreventionStop", result.prevention_stop);
  }
  // Spec §10: the pinned vertices (input ids), the faces refined around them, and per point Pinned.
  const shellmaps::TriMesh& base = result.refined_faces > 0 ? result.refined_base : mesh;
  shellmaps::set_field_count(fd, "PinnedVertexCount", static_cast<long long>(result.pinned_vertices.size()));
  shellmaps::set_field_count(fd, "RefinedFaces", result.refined_faces);
  vtkNew<vtkIdTypeArray> pinned_ids;
  pinned_ids->SetName("PinnedVertices");
  for (int v : result.pinned_vertices) pinned_ids->InsertNextValue(numbering.input_vertex(v));
  fd->AddArray(pinned_ids);
  vtkNew<vtkUnsignedCharArray> pinned;
  pinned->SetName("Pinned");
  pinned->SetNumberOfTuples(grid->GetNumberOfPoints());
  pinned->FillValue(0);
  for (int v : result.pinned_vertices)
    for (int l = 0; l <= result.shell.layers; ++l) pinned->SetValue(result.shell.point_id(l, v), 1);
  grid->GetPointData()->AddArray(pinned);
  grid_out->ShallowCopy(grid);

  const int n = base.num_vertices(), k = result.shell.layers;
  shellmaps::TriMesh top;
  top.V = result.shell.X.middleRows(static_cast<Eigen::Index>(k) * n, n);
  top.F = base.F;
  top.UV = base.UV;
  surface_out->ShallowCopy(shellmaps::trimesh_to_polydata(top, &numbering));  // InputVertexId unless refined
  this->UpdateProgress(1.0);
  return 1;
}

int vtkShellGenerator::RequestDistributed(vtkPolyData* input, vtkUnstructuredGrid* grid_out, vtkPolyData* surface_out) {
  // Parameter checks first: they agree on every rank, so no rank is left in a collective call.
  auto fail = [this](const std::string& message) {
    this->LastErrorMessage = message;
    vtkErrorMacro(<< message);
    return 0;
  };
  if (!shellmaps::distributed_solver_available())
    return fail("Solver 'distributed' is unavailable: this build has no PETSc (install petsc-dev and rebuild)");
  if (this->TextureSpace > TEXTURE_INTRINSIC)
    return fail("Solver 'distributed' builds the intrinsic texture space only (TextureSpace auto or intrinsic)");
  const std::string height_array = this->HeightArrayName == "None" ? std::string() : this->HeightArrayName;
  if (!(this->Height > 0.0) && height_array.empty())
    return fail("height must be > 0, got " + std::to_string(this->Height));
  shellmaps::DistributedShellSettings settings;
  settings.height = this->Height;
  settings.height_is_fraction = this->HeightIsFraction;
  settings.height_array = height_array;
  settings.layers = this->Layers;
  settings.max_height_ratio = this->MaxHeightRatio;
  settings.prevent_intersections = this->PreventIntersections;  // spec §5 across the ranks
  this->UpdateProgress(0.05);
  shellmaps::Progress progress;  // the loop reduces the abort flag over the ranks
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.05 + 0.9 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };
  shellmaps::DistributedShellFigures figures;
  const shellmaps::Status st = shellmaps::distributed_shell(
      input, vtkMultiProcessController::GetGlobalController(), settings, grid_out, surface_out, figures, progress);
  if (st.code == shellmaps::StatusCode::Aborted) return 1;
  if (!st.ok()) return fail(st.message);
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (figures.reoriented_faces > 0 && (!controller || controller->GetLocalProcessId() == 0))
    vtkWarningMacro(<< "reoriented " << figures.reoriented_faces << " faces (" << figures.minority_faces
                    << " against the majority of their component, " << figures.inverted_components
                    << " closed component(s) turned outward)");
  this->UpdateProgress(1.0);
  return 1;
}
