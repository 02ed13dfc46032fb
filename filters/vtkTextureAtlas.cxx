// vtkTextureAtlas: a thin adapter from vtkPolyData to core/texture/texture_atlas.h and back.
#include "vtkTextureAtlas.h"

#include <string>
#include <vector>

#include "field_data.h"
#include "core/texture/texture_atlas.h"
#include "core/stretch/chart_stretch.h"
#include "readers/trimesh_polydata.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkTextureAtlas);

vtkTextureAtlas::vtkTextureAtlas() = default;

void vtkTextureAtlas::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxStretch: " << this->MaxStretch << "\n";
  os << indent << "MaxCharts: " << this->MaxCharts << "\n";
  os << indent << "MaxNormalDeviation: " << this->MaxNormalDeviation << "\n";
  os << indent << "Gutter: " << this->Gutter << "\n";
  os << indent << "RotateCharts: " << (this->RotateCharts ? "on" : "off") << "\n";
}

int vtkTextureAtlas::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                 vtkInformationVector* outputVector) {
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output) {
    vtkErrorMacro(<< "vtkTextureAtlas needs a vtkPolyData input");
    return 0;
  }
  // 1. Validate and 2. convert to plain arrays.
  shellmaps::TriMesh mesh;
  std::vector<std::string> warnings;
  shellmaps::Status st = shellmaps::polydata_to_trimesh(input, mesh, &warnings);
  if (!st.ok()) {
    vtkErrorMacro(<< st.message);
    return 0;
  }
  if (mesh.num_faces() == 0) {
    vtkErrorMacro(<< "the input has no triangles");
    return 0;
  }
  mesh.UV.resize(0, 6);
  this->UpdateProgress(0.05);

  // 3. Run.
  shellmaps::TextureAtlasOptions o;
  o.max_stretch = this->MaxStretch;
  o.max_charts = this->MaxCharts;
  o.max_normal_deviation_deg = this->MaxNormalDeviation;
  o.gutter = this->Gutter;
  o.rotate_charts = this->RotateCharts;
  shellmaps::Progress progress;
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.05 + 0.9 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };
  const shellmaps::TextureAtlas a = shellmaps::compute_texture_atlas(mesh, o, progress);
  if (a.status.code == shellmaps::StatusCode::Aborted) return 1;
  if (!a.status.ok()) {
    vtkErrorMacro(<< a.status.message);
    return 0;
  }
  mesh.UV = a.uv;

  // 4. Convert back.
  output->ShallowCopy(shellmaps::trimesh_to_polydata(mesh));
  vtkNew<vtkIntArray> chart;
  chart->SetName("ChartId");
  chart->SetNumberOfTuples(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) chart->SetValue(f, a.face_chart[f]);
  output->GetCellData()->AddArray(chart);
  const shellmaps::ChartStretch s = shellmaps::compute_chart_stretch(mesh);
  vtkNew<vtkDoubleArray> l2;
  l2->SetName("L2Stretch2D");
  l2->SetNumberOfTuples(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) l2->SetValue(f, s.face_l2[f]);
  output->GetCellData()->AddArray(l2);
  output->GetCellData()->SetActiveScalars("ChartId");
  vtkNew<vtkFieldData> fd;
  shellmaps::set_field_value(fd, "Charts", a.charts);
  shellmaps::set_field_value(fd, "GlobalL2Stretch2D", a.l2_stretch_2d);
  shellmaps::set_field_value(fd, "GlobalLinfStretch2D", a.linf_stretch_2d);
  shellmaps::set_field_value(fd, "PackingEfficiency", a.packing_efficiency);
  output->SetFieldData(fd);
  this->UpdateProgress(1.0);
  return 1;
}
