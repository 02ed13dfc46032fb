#include "readers/write_mesh_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "readers/file_status.h"
#include "readers/parse/mesh_writers.h"
#include "readers/trimesh_polydata.h"
#include "readers/uv_corner_vertices.h"
#include "readers/vtk_messages.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataWriter.h"

namespace shellmaps {

namespace fs = std::filesystem;

Status write_mesh_file(const std::string& path, const TriMesh& mesh, const std::string& format) {
  const int nv = mesh.num_vertices();
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= nv)
        return file_error(path, Status::Error(StatusCode::InvalidMesh, "cannot write: face " + std::to_string(f) +
                                                                           " has index " + std::to_string(mesh.F(f, c)) +
                                                                           " out of range")
                                    .at_face(f));
  const std::string ext = format.empty() ? lower_extension(path) : format;
  std::string error;
  if (ext == ".obj" || ext == ".off") {
    const std::string text = ext == ".obj" ? write_obj(mesh) : write_off(mesh);
    errno = 0;
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) error = errno ? std::strerror(errno) : "write error";
  } else if (ext == ".vtp" || ext == ".ply" || ext == ".stl") {
    CaptureScope capture;
    // PLY keeps UVs per vertex (properties u v): split where corners differ (read_mesh welds them back).
    vtkSmartPointer<vtkPolyData> poly =
        ext == ".ply" && mesh.has_uv() ? uv_split_polydata(mesh) : trimesh_to_polydata(mesh);
    if (vtkDataArray* uv = ext == ".ply" ? poly->GetPointData()->GetTCoords() : nullptr) {
      vtkNew<vtkFloatArray> floats;  // vtkPLYWriter reads texture coordinates as floats only
      floats->DeepCopy(uv);
      floats->SetName(uv->GetName());
      poly->GetPointData()->SetTCoords(floats);
    }
    int ok = 0;
    if (ext == ".vtp") {
      vtkNew<vtkXMLPolyDataWriter> w;
      VTKMessages msgs(w);
      w->SetInputData(poly);
      w->SetFileName(path.c_str());
      // Inline binary: this VTK build cannot read back appended data past ~4 KB.
      w->SetDataModeToBinary();
      w->SetCompressorTypeToZLib();
      ok = w->Write();
      error = msgs.error;
    } else {  // binary PLY or STL: the writers share their interface, not a base class
      auto write_binary = [&](auto* w) {
        VTKMessages msgs(w);
        w->SetInputData(poly);
        w->SetFileName(path.c_str());
        w->SetFileTypeToBinary();
        ok = w->Write();
        error = msgs.error;
      };
      if (ext == ".stl") write_binary(vtkNew<vtkSTLWriter>().GetPointer());
      else write_binary(vtkNew<vtkPLYWriter>().GetPointer());
    }
    if (error.empty() && !capture.window->first_error.empty()) error = clean_vtk_message(capture.window->first_error);
    if (error.empty() && ok != 1) error = "the writer failed";
  } else {
    return file_error(path, StatusCode::Unsupported,
                      "cannot write extension '" + ext + "' (use .obj, .off, .vtp, .ply or .stl)");
  }
  if (!error.empty()) {
    std::error_code ec;
    fs::remove(path, ec);
    return file_error(path, StatusCode::InvalidArgument, "cannot write: " + error);
  }
  return Status::Success();
}

}  // namespace shellmaps
