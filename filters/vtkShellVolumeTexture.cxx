// vtkShellVolumeTexture: a thin adapter from VTK data to core/mapping/volume_sampling.h.
#include "vtkShellVolumeTexture.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/mapping/geometric_texture.h"
#include "core/mapping/volume_sampling.h"
#include "field_data.h"
#include "shell_grid.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkShellVolumeTexture);

vtkShellVolumeTexture::vtkShellVolumeTexture() {
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

void vtkShellVolumeTexture::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ProceduralTexture: " << this->ProceduralTexture << "\n";
  os << indent << "TileSize: " << this->TileSize << "\n";
  os << indent << "SamplingDimensions: " << this->SamplingDimensions[0] << " " << this->SamplingDimensions[1] << " "
     << this->SamplingDimensions[2] << "\n";
  os << indent << "LastErrorMessage: " << this->LastErrorMessage << "\n";
}

int vtkShellVolumeTexture::FillInputPortInformation(int port, vtkInformation* info) {
  if (port == 0) {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  } else {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkShellVolumeTexture::FillOutputPortInformation(int port, vtkInformation* info) {
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkUnstructuredGrid");
  return 1;
}

int vtkShellVolumeTexture::RequestInformation(vtkInformation*, vtkInformationVector**,
                                              vtkInformationVector* outputVector) {
  const int* d = this->SamplingDimensions;
  const int whole[6] = {0, std::max(d[0], 1) - 1, 0, std::max(d[1], 1) - 1, 0, std::max(d[2], 1) - 1};
  outputVector->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  return 1;
}

// The texture image is needed whole (it is read at tile coordinates, not at its own points).
int vtkShellVolumeTexture::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
                                               vtkInformationVector*) {
  if (inputVector[1]->GetNumberOfInformationObjects() > 0) {
    vtkInformation* info = inputVector[1]->GetInformationObject(0);
    if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

int vtkShellVolumeTexture::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                       vtkInformationVector* outputVector) {
  this->LastErrorMessage.clear();
  auto fail = [this](const std::string& message) {
    this->LastErrorMessage = message;
    vtkErrorMacro(<< message);
    return 0;
  };
  // 1. Validate the inputs.
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkImageData* image = this->GetNumberOfInputConnections(1) > 0 ? vtkImageData::GetData(inputVector[1], 0) : nullptr;
  vtkImageData* volume = vtkImageData::GetData(outputVector, 0);
  vtkUnstructuredGrid* shell_out = vtkUnstructuredGrid::GetData(outputVector, 1);
  if (!grid || !volume || !shell_out) return fail("input 0 must be the shell grid (vtkUnstructuredGrid)");
  shellmaps::Shell shell;
  shellmaps::Status st = shellmaps::grid_to_shell(grid, shell);
  if (!st.ok()) return fail("input 0 is not a shell grid: " + st.message);
  if (shell.num_tets() == 0) return fail("input 0 is not a shell grid: it has no tets");
  // 2. Convert: the texture, the frame, the grid over the shell's bounds.
  shellmaps::VolumeTexture texture;
  texture.kind = static_cast<shellmaps::VolumeTextureKind>(this->ProceduralTexture);
  if (image) {
    vtkDataArray* a = image->GetPointData()->GetScalars();
    if (!a && image->GetPointData()->GetNumberOfArrays() > 0) a = image->GetPointData()->GetArray(0);
    if (!a || a->GetNumberOfTuples() != image->GetNumberOfPoints() || image->GetNumberOfPoints() == 0)
      return fail("input 1: the texture image has no point scalars");
    int d[3];
    image->GetDimensions(d);
    texture.kind = shellmaps::VolumeTextureKind::Image;
    texture.nx = std::max(d[0], 2), texture.ny = std::max(d[1], 2), texture.nz = std::max(d[2], 2);
    texture.samples.resize(static_cast<size_t>(texture.nx) * texture.ny * texture.nz);
    for (int k = 0; k < texture.nz; ++k)  // a flat axis is repeated to two samples
      for (int j = 0; j < texture.ny; ++j)
        for (int i = 0; i < texture.nx; ++i) {
          const vtkIdType src = (static_cast<vtkIdType>(std::min(k, d[2] - 1)) * d[1] + std::min(j, d[1] - 1)) * d[0] +
                                std::min(i, d[0] - 1);
          const double v = a->GetComponent(src, 0);
          if (!std::isfinite(v)) return fail("input 1: texture sample " + std::to_string(src) + " is not finite");
          texture.samples[(static_cast<size_t>(k) * texture.ny + j) * texture.nx + i] = static_cast<float>(v);
        }
  }
  shellmaps::TileFrame frame;
  frame.domain = shellmaps::texture_domain(shell.texture_corners);
  frame.tile_size = this->TileSize;
  const Eigen::RowVector3d lo = shell.X.colwise().minCoeff(), hi = shell.X.colwise().maxCoeff();
  if (!lo.allFinite() || !hi.allFinite()) return fail("input 0: the shell's bounds are not finite");
  shellmaps::RegularGrid g;
  double voxels = 1;
  for (int a = 0; a < 3; ++a) {
    if (this->SamplingDimensions[a] < 2)
      return fail("SamplingDimensions must be >= 2 along every axis, got " + std::to_string(this->SamplingDimensions[a]));
    voxels *= this->SamplingDimensions[a];
    g.dims[a] = this->SamplingDimensions[a];
    g.origin[a] = lo[a];
    g.spacing[a] = hi[a] > lo[a] ? (hi[a] - lo[a]) / (g.dims[a] - 1) : 1.0;
  }
  if (voxels > static_cast<double>(1LL << 28))
    return fail("SamplingDimensions ask for " + std::to_string(static_cast<long long>(voxels)) +
                " grid points (more than 2^28)");
  this->UpdateProgress(0.1);
  if (this->CheckAbort()) return 1;
  // 3. Run.
  shellmaps::Progress progress;
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.1 + 0.85 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };
  const shellmaps::VolumeSamples s = shellmaps::sample_volume_texture(shell, g, texture, frame, progress);
  if (s.aborted) return 1;
  if (!s.status.ok()) return fail(s.status.message);
  // 4. Convert back: the image with its texture and ghost arrays, the shell with its texture.
  volume->Initialize();
  volume->SetDimensions(g.dims);
  volume->SetOrigin(g.origin.data());
  volume->SetSpacing(g.spacing.data());
  vtkNew<vtkFloatArray> values;
  values->SetName("VolumeTexture");
  values->SetNumberOfTuples(g.size());
  vtkNew<vtkUnsignedCharArray> ghost;
  ghost->SetName(vtkDataSetAttributes::GhostArrayName());
  ghost->SetNumberOfTuples(g.size());
  for (long long i = 0; i < g.size(); ++i) {
    values->SetValue(i, s.values[static_cast<size_t>(i)]);
    ghost->SetValue(i, s.inside[static_cast<size_t>(i)] ? 0 : vtkDataSetAttributes::HIDDENPOINT);
  }
  volume->GetPointData()->SetScalars(values);
  volume->GetPointData()->AddArray(ghost);
  vtkNew<vtkFieldData> fd;
  shellmaps::set_field_count(fd, "Voxels", g.size());
  shellmaps::set_field_count(fd, "InsideVoxels", s.inside_count);
  volume->SetFieldData(fd);

  shell_out->ShallowCopy(grid);
  vtkNew<vtkFloatArray> at_points;
  at_points->SetName("VolumeTexture");
  at_points->SetNumberOfTuples(shell.num_points());
  at_points->Fill(0.0);
  for (int t = 0; t < shell.num_tets(); ++t)  // at a seam the last tet's texture corner wins
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d uvw = shell.texture_corners.block<1, 3>(t, 3 * c).transpose();
      at_points->SetValue(shell.T(t, c), static_cast<float>(texture.value(frame.tile_coordinates(uvw))));
    }
  shell_out->GetPointData()->AddArray(at_points);
  this->UpdateProgress(1.0);
  return 1;
}
