#include "readers/read_mesh.h"

#include <unistd.h>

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

#include "core/mesh_cleanup.h"
#include "readers/parse/mesh_writers.h"
#include "readers/parse/obj_parse.h"
#include "readers/parse/off_parse.h"
#include "readers/trimesh_polydata.h"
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
#include "vtkPLYWriter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

namespace shellmaps {

namespace fs = std::filesystem;

namespace {

// Collects every message VTK would print while a reader runs (the pipeline's own
// errors included), so that the caller reports one line instead of VTK's log.
class CaptureOutputWindow : public vtkOutputWindow {
 public:
  static CaptureOutputWindow* New();
  vtkTypeMacro(CaptureOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override {
    if (first_error.empty() && text) first_error = text;
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  std::string first_error;
};
vtkStandardNewMacro(CaptureOutputWindow);

// Installs a CaptureOutputWindow for its lifetime and puts the previous one back.
struct CaptureScope {
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkNew<CaptureOutputWindow> window;
  // vtkLogger also prints each error straight to stderr: silenced for the same time.
  vtkLogger::Verbosity previous_verbosity = vtkLogger::GetCurrentVerbosityCutoff();
  CaptureScope() {
    vtkOutputWindow::SetInstance(window);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~CaptureScope() {
    vtkOutputWindow::SetInstance(previous);
    vtkLogger::SetStderrVerbosity(previous_verbosity);
  }
  CaptureScope(const CaptureScope&) = delete;
  CaptureScope& operator=(const CaptureScope&) = delete;
};

// The readable part of a VTK message: its last non-empty line, without the
// "vtkClass (0x...): " prefix.
std::string clean_vtk_message(const std::string& msg) {
  std::istringstream lines(msg);
  std::string line, last;
  while (std::getline(lines, line))
    if (!line.empty()) last = line;
  const size_t p = last.find("): ");
  if (p != std::string::npos && last.find("(0x") != std::string::npos) last = last.substr(p + 3);
  while (!last.empty() && (last.back() == ' ' || last.back() == '\r')) last.pop_back();
  return last;
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Status file_error(const std::string& path, const Status& s) {
  Status out = s;
  out.message = "'" + path + "': " + s.message;
  return out;
}

Status file_error(const std::string& path, StatusCode code, const std::string& what) {
  return Status::Error(code, "'" + path + "': " + what);
}

// Collects the messages of a VTK algorithm's ErrorEvent / WarningEvent instead of
// letting them go to the output window.
struct VTKMessages {
  std::string error;
  vtkNew<vtkCallbackCommand> callback;
  explicit VTKMessages(vtkAlgorithm* algo) {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long event, void* client, void* data) {
      auto* self = static_cast<VTKMessages*>(client);
      if (event == vtkCommand::ErrorEvent && self->error.empty() && data) {
        const std::string msg = clean_vtk_message(static_cast<const char*>(data));
        self->error = msg.empty() ? "the reader failed" : msg;
      }
    });
    algo->AddObserver(vtkCommand::ErrorEvent, callback);
    algo->AddObserver(vtkCommand::WarningEvent, callback);
  }
};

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

// Counts in a header that a file of `size` bytes cannot hold make VTK's readers try
// giant allocations (and abort): reject them first. Every check below allows at least
// one byte per counted item, so no valid file is refused.
Status check_stl(const std::string& path, const std::string& data) {
  const size_t size = data.size();
  bool text = true;
  for (size_t i = 0; i < size && i < 512; ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if (c == 0 || c > 127) text = false;
  }
  if (size >= 84) {
    uint32_t n = 0;
    for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(data[80 + static_cast<size_t>(k)]);
    if (84 + 50 * static_cast<uint64_t>(n) <= size) return Status::Success();  // a consistent binary STL
    if (!text)
      return file_error(path, StatusCode::InvalidMesh,
                        "binary STL header says " + std::to_string(n) + " triangles, more than the " +
                            std::to_string(size) + "-byte file holds (truncated or not an STL file)");
  }
  if (!text) return file_error(path, StatusCode::InvalidMesh, "not an STL file (binary data, too short for a header)");
  if (data.find("solid") == std::string::npos)
    return file_error(path, StatusCode::InvalidMesh, "not an STL file (no 'solid' keyword)");
  if (data.find("vertex") == std::string::npos)
    return file_error(path, StatusCode::InvalidMesh, "an ASCII STL file without any facet ('vertex' lines)");
  return Status::Success();
}

// Size in bytes of a PLY scalar type, 0 when unknown.
int ply_type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// VTK's PLY reader asserts (aborts) on a body shorter than its header says, so the
// whole body is walked here first: every element, scalar and list entry must be there.
Status check_ply(const std::string& path, const std::string& data) {
  const size_t end = data.find("end_header");
  if (data.compare(0, 3, "ply") != 0 || end == std::string::npos)
    return file_error(path, StatusCode::InvalidMesh, "not a PLY file (bad or missing header)");
  struct Prop {
    int size = 0, count_size = 0;  // count_size > 0: a list
    bool is_signed = true;         // of the (list's) items
    bool face_indices = false;     // face.vertex_indices: checked against the vertex count
  };
  struct Element {
    std::string name;
    unsigned long long count = 0;
    std::vector<Prop> props;
  };
  std::vector<Element> elements;
  std::string format;
  std::istringstream header(data.substr(0, end));
  std::string line;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string kw;
    if (!(words >> kw)) continue;
    if (kw == "format") {
      words >> format;
    } else if (kw == "element") {
      Element e;
      long long count = -1;
      words >> e.name >> count;
      if (count < 0 || static_cast<unsigned long long>(count) > data.size())
        return file_error(path, StatusCode::InvalidMesh,
                          "PLY header says " + std::to_string(count) + " " + e.name + " elements, more than the " +
                              std::to_string(data.size()) + "-byte file holds");
      e.count = static_cast<unsigned long long>(count);
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty()) return file_error(path, StatusCode::InvalidMesh, "PLY property before any element");
      std::string t;
      words >> t;
      Prop pr;
      if (t == "list") {
        std::string ct, it;
        words >> ct >> it;
        pr.count_size = ply_type_size(ct);
        pr.size = ply_type_size(it);
        pr.is_signed = it[0] != 'u';
        std::string name;
        words >> name;
        pr.face_indices = elements.back().name == "face" && (name == "vertex_indices" || name == "vertex_index");
        if (!pr.count_size || !pr.size)
          return file_error(path, StatusCode::InvalidMesh, "PLY list property of unknown type '" + ct + " " + it + "'");
      } else {
        pr.size = ply_type_size(t);
        if (!pr.size) return file_error(path, StatusCode::InvalidMesh, "PLY property of unknown type '" + t + "'");
      }
      elements.back().props.push_back(pr);
    }
  }
  size_t pos = data.find('\n', end);
  pos = pos == std::string::npos ? data.size() : pos + 1;
  const std::string short_body = "the PLY body is shorter than its header says (truncated file?)";
  unsigned long long vertices = 0, faces = 0;
  for (const Element& e : elements) {
    if (e.name == "vertex") vertices = e.count;
    if (e.name == "face") faces = e.count;
  }
  const std::string counts =
      " (the header says " + std::to_string(vertices) + " vertices and " + std::to_string(faces) + " faces)";
  auto bad_index = [&](unsigned long long face, long long index) {
    return file_error(path, Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(face) + ": index " +
                                                                       std::to_string(index) + " out of range" + counts)
                                .at_face(static_cast<int>(std::min<unsigned long long>(face, 1u << 30))));
  };
  if (format == "ascii") {
    // Tokens, in order; every element on its own line is not required.
    auto next_token = [&](std::string_view& tok) {
      while (pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
      if (pos >= data.size()) return false;
      const size_t b = pos;
      while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
      tok = std::string_view(data).substr(b, pos - b);
      return true;
    };
    std::string_view tok;
    for (const Element& e : elements)
      for (unsigned long long i = 0; i < e.count; ++i)
        for (const Prop& pr : e.props) {
          if (!next_token(tok)) return file_error(path, StatusCode::InvalidMesh, short_body);
          if (pr.count_size) {
            const std::string t(tok);
            char* stop = nullptr;
            const long long n = std::strtoll(t.c_str(), &stop, 10);
            if (stop == t.c_str() || n < 0 || static_cast<unsigned long long>(n) > data.size())
              return file_error(path, StatusCode::InvalidMesh, "PLY list with bad length '" + t + "' in " + e.name);
            for (long long k = 0; k < n; ++k) {
              if (!next_token(tok)) return file_error(path, StatusCode::InvalidMesh, short_body);
              if (pr.face_indices) {
                const std::string v(tok);
                const long long index = std::strtoll(v.c_str(), nullptr, 10);
                if (index < 0 || static_cast<unsigned long long>(index) >= vertices) return bad_index(i, index);
              }
            }
          }
        }
    if (next_token(tok))
      return file_error(path, StatusCode::InvalidMesh, "data after the last element" + counts + ": a wrong count?");
    return Status::Success();
  }
  const bool little = format == "binary_little_endian";
  if (!little && format != "binary_big_endian")
    return file_error(path, StatusCode::InvalidMesh, "unknown PLY format '" + format + "'");
  for (const Element& e : elements)
    for (unsigned long long i = 0; i < e.count; ++i)
      for (const Prop& pr : e.props) {
        if (!pr.count_size) {
          if (data.size() - pos < static_cast<size_t>(pr.size))
            return file_error(path, StatusCode::InvalidMesh, short_body);
          pos += static_cast<size_t>(pr.size);
          continue;
        }
        if (data.size() - pos < static_cast<size_t>(pr.count_size))
          return file_error(path, StatusCode::InvalidMesh, short_body);
        unsigned long long n = 0;
        for (int k = 0; k < pr.count_size; ++k) {
          const unsigned char byte = static_cast<unsigned char>(data[pos + static_cast<size_t>(little ? pr.count_size - 1 - k : k)]);
          n = (n << 8) | byte;
        }
        if (pr.count_size > 1 && (n >> (8 * pr.count_size - 1)) & 1)  // a negative signed count
          return file_error(path, StatusCode::InvalidMesh, "PLY list with a negative length in " + e.name);
        pos += static_cast<size_t>(pr.count_size);
        if (n > data.size() || (data.size() - pos) / static_cast<size_t>(pr.size) < n)
          return file_error(path, StatusCode::InvalidMesh, short_body);
        for (unsigned long long k = 0; k < n && pr.face_indices; ++k) {
          unsigned long long raw = 0;
          for (int b = 0; b < pr.size; ++b) {
            const size_t at = pos + static_cast<size_t>(k) * static_cast<size_t>(pr.size) +
                              static_cast<size_t>(little ? pr.size - 1 - b : b);
            raw = (raw << 8) | static_cast<unsigned char>(data[at]);
          }
          long long index = static_cast<long long>(raw);
          if (pr.is_signed && pr.size < 8 && (raw >> (8 * pr.size - 1)) & 1) index -= 1ll << (8 * pr.size);
          if (index < 0 || static_cast<unsigned long long>(index) >= vertices) return bad_index(i, index);
        }
        pos += static_cast<size_t>(n) * static_cast<size_t>(pr.size);
      }
  if (pos < data.size())
    return file_error(path, StatusCode::InvalidMesh,
                      std::to_string(data.size() - pos) + " bytes after the last element" + counts + ": a wrong count?");
  return Status::Success();
}

Status check_legacy_vtk(const std::string& path, const std::string& data) {
  if (data.compare(0, 22, "# vtk DataFile Version") != 0)
    return file_error(path, StatusCode::InvalidMesh, "not a legacy VTK file (no '# vtk DataFile Version' line)");
  size_t pos = 0;
  while (pos < data.size()) {
    size_t eol = data.find('\n', pos);
    if (eol == std::string::npos) eol = data.size();
    std::istringstream words(data.substr(pos, std::min<size_t>(eol - pos, 200)));
    std::string kw;
    if (words >> kw &&
        (kw == "POINTS" || kw == "POLYGONS" || kw == "CELLS" || kw == "TRIANGLE_STRIPS" || kw == "VERTICES" ||
         kw == "LINES" || kw == "CELL_TYPES" || kw == "POINT_DATA" || kw == "CELL_DATA")) {
      long long count = -1;
      words >> count;
      if (count < 0 || static_cast<unsigned long long>(count) > data.size())
        return file_error(path, StatusCode::InvalidMesh,
                          kw + " " + std::to_string(count) + " is more than the " + std::to_string(data.size()) +
                              "-byte file holds");
    }
    pos = eol + 1;
  }
  return Status::Success();
}

// VTK XML: the Number* attributes of pieces and arrays. Compressed data may be far
// smaller than what it holds (zlib stays under ~1:1032, and every item is at least 1
// byte), hence the generous factor.
Status check_vtp(const std::string& path, const std::string& data) {
  const unsigned long long cap = 2048ull * data.size() + 4096;
  for (const char* key : {"NumberOfPoints=\"", "NumberOfPolys=\"", "NumberOfStrips=\"", "NumberOfVerts=\"",
                          "NumberOfLines=\"", "NumberOfTuples=\"", "NumberOfComponents=\""}) {
    const std::string k = key;
    for (size_t p = data.find(k); p != std::string::npos; p = data.find(k, p + 1)) {
      const char* b = data.c_str() + p + k.size();
      char* e = nullptr;
      const unsigned long long n = std::strtoull(b, &e, 10);
      if (e != b && n > cap)
        return file_error(path, StatusCode::InvalidMesh,
                          k.substr(0, k.size() - 2) + " " + std::to_string(n) + " is more than the " +
                              std::to_string(data.size()) + "-byte file can hold");
    }
  }
  return Status::Success();
}

Status read_with_vtk(const std::string& path, const std::string& ext, TriMesh& mesh,
                     std::vector<std::string>* warnings) {
  {
    std::string data;
    Status s = read_text(path, data);
    if (!s.ok()) return s;
    if (ext == ".stl") s = check_stl(path, data);
    else if (ext == ".ply") s = check_ply(path, data);
    else if (ext == ".vtk") s = check_legacy_vtk(path, data);
    else if (ext == ".vtp") s = check_vtp(path, data);
    if (!s.ok()) return s;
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
  Status s = polydata_to_trimesh(poly, mesh, warnings);
  if (!s.ok()) return file_error(path, s);
  // polydata_to_trimesh does not check indices: do it here, naming the face.
  const int nv = mesh.num_vertices();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      if (v < 0 || v >= nv)
        return file_error(path, Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(f) + ": index " +
                                                                           std::to_string(v) + " out of range (" +
                                                                           std::to_string(nv) + " vertices)")
                                    .at_face(f));
    }
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) == mesh.F(f, (c + 1) % 3))
        return file_error(path, Status::Error(StatusCode::InvalidMesh,
                                              "face " + std::to_string(f) + " repeats vertex " +
                                                  std::to_string(mesh.F(f, c)))
                                    .at_face(f)
                                    .at_vertex(mesh.F(f, c)));
  }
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
                 const ReadMeshOptions& options) {
  mesh = TriMesh();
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
    s = ext == ".off" ? parse_off(text, mesh, warnings) : parse_obj(text, mesh, warnings);
    if (!s.ok()) {
      mesh = TriMesh();
      return file_error(path, s);
    }
  } else if (ext == ".ply" || ext == ".stl" || ext == ".vtp" || ext == ".vtk") {
    s = read_with_vtk(path, ext, mesh, warnings);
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
    remove_unreferenced_vertices(mesh);
    if (mesh.num_vertices() != before && warnings)
      warnings->push_back(std::to_string(before - mesh.num_vertices()) + " of " + std::to_string(before) +
                          " vertices are used by no face and were dropped");
  }
  return Status::Success();
}

Status write_mesh(const std::string& path, const TriMesh& mesh) {
  const int nv = mesh.num_vertices();
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= nv)
        return file_error(path, Status::Error(StatusCode::InvalidMesh, "cannot write: face " + std::to_string(f) +
                                                                           " has index " + std::to_string(mesh.F(f, c)) +
                                                                           " out of range")
                                    .at_face(f));
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    return file_error(path, StatusCode::InvalidArgument, "cannot write: folder '" + parent.string() + "' does not exist");
  const std::string ext = lower_extension(path);
  // The temporary keeps the extension: VTK's PLY writer insists on ".ply".
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + ext;
  bool ok = false;
  if (ext == ".obj" || ext == ".off") {
    const std::string text = ext == ".obj" ? write_obj(mesh) : write_off(mesh);
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    ok = static_cast<bool>(out);
  } else if (ext == ".vtp" || ext == ".ply") {
    vtkSmartPointer<vtkPolyData> poly = trimesh_to_polydata(mesh);
    if (ext == ".vtp") {
      vtkNew<vtkXMLPolyDataWriter> w;
      VTKMessages msgs(w);
      w->SetInputData(poly);
      w->SetFileName(tmp.c_str());
      // Inline binary: this VTK build cannot read back appended data past ~4 KB.
      w->SetDataModeToBinary();
      w->SetCompressorTypeToZLib();
      ok = w->Write() == 1 && msgs.error.empty();
    } else {
      vtkNew<vtkPLYWriter> w;
      VTKMessages msgs(w);
      w->SetInputData(poly);
      w->SetFileName(tmp.c_str());
      w->SetFileTypeToBinary();
      ok = w->Write() == 1 && msgs.error.empty();
      if (!msgs.error.empty()) fs::remove(tmp, ec);
    }
  } else {
    return file_error(path, StatusCode::Unsupported,
                      "cannot write extension '" + ext + "' (use .obj, .off, .vtp or .ply)");
  }
  if (!ok) {
    fs::remove(tmp, ec);
    return file_error(path, StatusCode::InvalidArgument, "cannot write: I/O error");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    return file_error(path, StatusCode::InvalidArgument, "cannot write: " + why);
  }
  return Status::Success();
}

}  // namespace shellmaps
