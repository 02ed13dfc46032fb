#include "readers/read_mesh.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>

#include "core/mesh/mesh_cleanup.h"
#include "readers/file_status.h"
#include "readers/parse/header_counts.h"
#include "readers/parse/obj_parse.h"
#include "readers/parse/off_parse.h"
#include "readers/parse/ply_counts.h"
#include "readers/parse/vtk_xml_arrays.h"
#include "readers/uv_corner_vertices.h"
#include "readers/trimesh_polydata.h"
#include "readers/vtk_messages.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataSetReader.h"
#include "vtkIdList.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPolyDataReader.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

namespace shellmaps {

namespace fs = std::filesystem;

namespace {

// The 2D cells of an unstructured grid as polydata (legacy .vtk files holding a surface
// as an unstructured grid); fails on 3D cells.
Status grid_surface(vtkUnstructuredGrid* grid, vtkPolyData* out) {
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    const int type = grid->GetCellType(c);
    if (type == VTK_VERTEX || type == VTK_POLY_VERTEX || type == VTK_LINE || type == VTK_POLY_LINE) continue;
    if (type != VTK_TRIANGLE && type != VTK_QUAD && type != VTK_POLYGON)
      return Status::Error(StatusCode::InvalidMesh, "cell " + std::to_string(c) +
                                                        " is not a triangle or polygon: not a surface mesh");
    grid->GetCellPoints(c, ids);
    polys->InsertNextCell(ids);
  }
  out->SetPoints(grid->GetPoints());
  out->SetPolys(polys);
  return Status::Success();
}

Status read_text(const std::string& path, std::string& text);

Status read_with_vtk(const std::string& path, const std::string& ext, TriMesh& mesh,
                     std::vector<std::string>* warnings, InputNumbering& numbering, bool keep_repeated_corners) {
  {
    std::string data;
    Status s = read_text(path, data);
    if (!s.ok()) return s;
    if (ext == ".stl") s = check_stl_counts(data);
    else if (ext == ".ply") s = check_ply_counts(data);
    else if (ext == ".vtk") s = check_legacy_vtk_counts(data);
    else if (ext == ".vtp") {
      s = check_vtk_xml_counts(data);
      if (s.ok()) s = check_vtk_xml_arrays(data);
    }
    if (!s.ok()) return file_error(path, s);
  }
  CaptureScope capture;
  vtkSmartPointer<vtkPolyData> poly;
  std::string error;
  if (ext == ".ply") {
    vtkNew<vtkPLYReader> r;
    VTKMessages msgs(r);
    r->SetFileName(path.c_str());
    if (!r->CanReadFile(path.c_str()))
      return file_error(path, StatusCode::InvalidMesh, "not a PLY file (bad or missing header)");
    r->Update();
    error = msgs.error;
    poly = r->GetOutput();
  } else if (ext == ".stl") {
    vtkNew<vtkSTLReader> r;
    VTKMessages msgs(r);
    r->SetFileName(path.c_str());
    r->MergingOn();
    r->Update();
    error = msgs.error;
    poly = r->GetOutput();
  } else if (ext == ".vtp") {
    vtkNew<vtkXMLPolyDataReader> r;
    VTKMessages msgs(r);
    if (!r->CanReadFile(path.c_str()))
      return file_error(path, StatusCode::InvalidMesh, "not a VTK XML PolyData file");
    r->SetFileName(path.c_str());
    r->Update();
    error = msgs.error;
    poly = r->GetOutput();
  } else {  // .vtk: polydata, or an unstructured grid of surface cells
    vtkNew<vtkDataSetReader> probe;
    probe->SetFileName(path.c_str());
    const int type = probe->ReadOutputType();
    if (type == VTK_POLY_DATA) {
      vtkNew<vtkPolyDataReader> r;
      VTKMessages msgs(r);
      r->SetFileName(path.c_str());
      r->Update();
      error = msgs.error;
      poly = r->GetOutput();
    } else if (type == VTK_UNSTRUCTURED_GRID) {
      vtkNew<vtkUnstructuredGridReader> r;
      VTKMessages msgs(r);
      r->SetFileName(path.c_str());
      r->Update();
      error = msgs.error;
      if (error.empty()) {
        poly = vtkSmartPointer<vtkPolyData>::New();
        Status s = grid_surface(r->GetOutput(), poly);
        if (!s.ok()) return file_error(path, s);
      }
    } else {
      return file_error(path, StatusCode::InvalidMesh,
                        type < 0 ? "not a legacy VTK file (no DATASET line)"
                                 : "holds no polydata or unstructured grid: not a surface mesh");
    }
  }
  if (error.empty() && !capture.window->first_error.empty()) error = clean_vtk_message(capture.window->first_error);
  if (!error.empty()) return file_error(path, StatusCode::InvalidMesh, error);
  if (!poly) return file_error(path, StatusCode::InvalidMesh, "the reader produced nothing");
  Status s = polydata_to_trimesh(poly, mesh, warnings, &numbering);
  if (!s.ok()) return file_error(path, s);
  auto index_error = [&](const Status& e) { return file_error(path, in_input_numbering(e, numbering)); };
  // polydata_to_trimesh does not check indices: do it here, naming the face.
  const int nv = mesh.num_vertices();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      if (v < 0 || v >= nv)
        return index_error(Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(f) + ": index " +
                                                                           std::to_string(v) + " out of range (" +
                                                                           std::to_string(nv) + " vertices)")
                                    .at_face(f));
    }
    for (int c = 0; c < 3 && !keep_repeated_corners; ++c)
      if (mesh.F(f, c) == mesh.F(f, (c + 1) % 3))
        return index_error(Status::Error(StatusCode::InvalidMesh,
                                              "face " + std::to_string(f) + " repeats vertex " +
                                                  std::to_string(mesh.F(f, c)))
                                    .at_face(f)
                                    .at_vertex(mesh.F(f, c)));
  }
  // PLY keeps UVs per vertex, so a UV seam is stored as split vertices: weld them back.
  if (ext == ".ply" && poly->GetPointData()->GetTCoords()) weld_uv_split_vertices(mesh, numbering);
  return Status::Success();
}

Status read_text(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return file_error(path, StatusCode::InvalidArgument, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return file_error(path, StatusCode::InvalidArgument, "read error");
  text = ss.str();
  return Status::Success();
}

}  // namespace

Status read_mesh(const std::string& path, TriMesh& mesh, std::vector<std::string>* warnings) {
  return read_mesh(path, mesh, warnings, ReadMeshOptions());
}

Status read_mesh(const std::string& path, TriMesh& mesh, std::vector<std::string>* warnings,
                 const ReadMeshOptions& options, InputNumbering* numbering) {
  mesh = TriMesh();
  InputNumbering ids;
  if (numbering) *numbering = InputNumbering();
  std::error_code ec;
  if (!fs::exists(path, ec)) return file_error(path, StatusCode::InvalidArgument, "no such file");
  if (!fs::is_regular_file(path, ec)) return file_error(path, StatusCode::InvalidArgument, "not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) return file_error(path, StatusCode::InvalidArgument, "cannot read the file: " + ec.message());
  if (size == 0) return file_error(path, StatusCode::InvalidMesh, "empty file");
  const std::string ext = lower_extension(path);

  Status s;
  if (ext == ".off" || ext == ".obj") {
    std::string text;
    s = read_text(path, text);
    if (!s.ok()) return s;
    s = ext == ".off" ? parse_off(text, mesh, warnings, &ids, options.keep_repeated_corners)
                      : parse_obj(text, mesh, warnings, &ids, options.keep_repeated_corners);
    if (!s.ok()) {
      mesh = TriMesh();
      return file_error(path, s);
    }
  } else if (ext == ".ply" || ext == ".stl" || ext == ".vtp" || ext == ".vtk") {
    s = read_with_vtk(path, ext, mesh, warnings, ids, options.keep_repeated_corners);
    if (!s.ok()) {
      mesh = TriMesh();
      return s;
    }
  } else {
    return file_error(path, StatusCode::Unsupported,
                      "unknown extension '" + ext + "' (use .off, .obj, .ply, .stl, .vtp or .vtk)");
  }
  if (mesh.num_faces() == 0) {
    mesh = TriMesh();
    return file_error(path, StatusCode::InvalidMesh, "the file has no faces");
  }
  for (int v = 0; v < mesh.num_vertices(); ++v)
    for (int c = 0; c < 3; ++c)
      if (std::abs(mesh.V(v, c)) > kMaxCoordinate) {
        std::ostringstream value;
        value << mesh.V(v, c);
        mesh = TriMesh();
        return file_error(path, Status::Error(StatusCode::InvalidMesh,
                                              "vertex " + std::to_string(v) + ": coordinate " + value.str() +
                                                  " overflows (shell computations need |x| <= 1e100)")
                                    .at_vertex(v));
      }
  if (options.drop_unreferenced_vertices) {
    const int before = mesh.num_vertices();
    ids = after_dropping_vertices(ids, remove_unreferenced_vertices(mesh));
    if (mesh.num_vertices() != before && warnings)
      warnings->push_back(std::to_string(before - mesh.num_vertices()) + " of " + std::to_string(before) +
                          " vertices are used by no face and were dropped");
  }
  if (numbering) *numbering = std::move(ids);
  return Status::Success();
}

}  // namespace shellmaps
