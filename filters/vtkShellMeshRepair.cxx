// vtkShellMeshRepair: validate, convert, repair (core/mesh/mesh_repair.h), convert back with counts.
#include "vtkShellMeshRepair.h"

#include <string>
#include <utility>
#include <vector>

#include "core/mesh/mesh_repair.h"
#include "field_data.h"
#include "readers/trimesh_polydata.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkShellMeshRepair);

void vtkShellMeshRepair::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "SelfIntersections: " << (this->SelfIntersections ? "on" : "off") << "\n";
}

int vtkShellMeshRepair::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                    vtkInformationVector* outputVector) {
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    output->Initialize();
    return 0;
  };
  if (!input) return fail("vtkShellMeshRepair needs a vtkPolyData input");
  shellmaps::TriMesh mesh;
  std::vector<std::string> warnings;
  const shellmaps::Status st = shellmaps::polydata_to_trimesh(input, mesh, &warnings);
  for (const auto& w : warnings) vtkWarningMacro(<< w);
  if (!st.ok()) return fail(st.message);
  if (mesh.num_faces() == 0) return fail("the input has no triangles");
  this->UpdateProgress(0.1);
  shellmaps::MeshRepairOptions options;
  options.merge_tolerance = this->MergeTolerance;
  options.remove_self_intersections = this->SelfIntersections;
  const shellmaps::MeshRepairReport r = shellmaps::repair_mesh(mesh, options);
  if (!r.status.ok()) return fail(r.status.message);
  this->UpdateProgress(0.9);
  output->ShallowCopy(shellmaps::trimesh_to_polydata(mesh));
  const std::pair<const char*, int> counts[] = {
      {"MergedVertices", r.merged_vertices},      {"CollapsedFaces", r.collapsed_faces},
      {"DuplicateFaces", r.duplicate_faces},      {"NonManifoldEdges", r.non_manifold_edges},
      {"NonManifoldVertices", r.non_manifold_vertices}, {"SplitVertices", r.split_vertices},
      {"ReorientedFaces", r.reoriented_faces},    {"ZeroAreaFaces", r.zero_area_faces},
      {"UnreferencedVertices", r.unreferenced_vertices}, {"SelfIntersectingFaces", r.crossing.intersecting_faces},
      {"UnitedParts", r.crossing.united_parts},            {"CutFaces", r.crossing.cut_faces},
      {"FillFaces", r.crossing.fill_faces},                {"OpenHoles", r.crossing.open_holes}};
  for (const auto& [name, value] : counts) shellmaps::set_field_value(output->GetFieldData(), name, value);
  this->UpdateProgress(1.0);
  return 1;
}
