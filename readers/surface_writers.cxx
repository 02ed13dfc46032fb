#include "readers/surface_writers.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <tuple>
#include <vector>

#include "core/mesh/mesh_cleanup.h"
#include "readers/write_mesh_file.h"
#include "readers/trimesh_polydata.h"
#include "readers/uv_corner_vertices.h"
#include "readers/vtk_messages.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGLTFWriter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

namespace shellmaps {

namespace fs = std::filesystem;

namespace {

Status path_error(const std::string& path, const std::string& what) {
  return Status::Error(StatusCode::InvalidArgument, "'" + path + "': cannot write: " + what);
}

// Keeps the triangles whose corners are all inside (no "Outside" flag set), then the vertices they use.
void drop_outside(vtkPolyData* surface, TriMesh& mesh) {
  vtkDataArray* outside = surface->GetPointData()->GetArray("Outside");
  if (!outside || outside->GetNumberOfTuples() != mesh.num_vertices()) return;
  std::vector<int> keep;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    bool in = true;
    for (int c = 0; c < 3; ++c) in = in && outside->GetComponent(mesh.F(f, c), 0) == 0;
    if (in) keep.push_back(f);
  }
  if (static_cast<int>(keep.size()) == mesh.num_faces()) return;
  MatrixX3i F(static_cast<Eigen::Index>(keep.size()), 3);
  MatrixX6d UV(mesh.has_uv() ? static_cast<Eigen::Index>(keep.size()) : 0, 6);
  for (size_t i = 0; i < keep.size(); ++i) {
    F.row(static_cast<Eigen::Index>(i)) = mesh.F.row(keep[i]);
    if (UV.rows()) UV.row(static_cast<Eigen::Index>(i)) = mesh.UV.row(keep[i]);
  }
  mesh.F = F;
  mesh.UV = UV;
  remove_unreferenced_vertices(mesh);
}

}  // namespace

Status write_glb(const std::string& path, const TriMesh& mesh) {
  // One glTF vertex per distinct (position, UV) corner.
  vtkSmartPointer<vtkPolyData> poly = uv_split_polydata(mesh);
  // The writer takes buildings made of pieces: a multiblock of multiblocks of polydata.
  vtkNew<vtkMultiBlockDataSet> piece, scene;
  piece->SetBlock(0, poly);
  scene->SetBlock(0, piece);
  CaptureScope capture;
  vtkNew<vtkGLTFWriter> w;
  VTKMessages msgs(w);
  w->SetFileName(path.c_str());  // the .glb extension makes it binary
  w->SetInputData(scene);
  w->SaveTexturesOff();
  w->InlineDataOn();
  const int ok = w->Write();
  std::string error = msgs.error;
  if (error.empty() && !capture.window->first_error.empty()) error = clean_vtk_message(capture.window->first_error);
  std::error_code ec;
  if (error.empty() && (ok != 1 || fs::file_size(path, ec) == 0 || ec)) error = "the glTF writer failed";
  if (!error.empty()) {
    fs::remove(path, ec);
    return path_error(path, error);
  }
  return Status::Success();
}

Status write_surface_file(const std::string& path, vtkPolyData* surface, const std::string& format) {
  std::string ext = format.empty() ? fs::path(path).extension().string() : format;
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".glb")
    return path_error(path, "unsupported extension '" + ext + "' (use " + kSurfaceFormats + ")");
  if (!surface) return path_error(path, "no surface");
  TriMesh mesh;
  Status s = polydata_to_trimesh(surface, mesh);
  if (!s.ok()) return path_error(path, s.message);
  drop_outside(surface, mesh);
  if (mesh.num_faces() == 0)
    return path_error(path, "the surface has no triangle" + std::string(surface->GetPointData()->GetArray("Outside")
                                                                            ? " wholly inside the shell"
                                                                            : "") +
                                " (" + ext + " holds triangles; write points to .vtp)");
  return ext == ".glb" ? write_glb(path, mesh) : write_mesh_file(path, mesh, ext);
}

}  // namespace shellmaps
