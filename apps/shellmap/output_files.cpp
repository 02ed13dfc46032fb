#include "output_files.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "command.h"
#include "readers/write_mesh_file.h"
#include "readers/surface_writers.h"
#include "readers/vtk_messages.h"
#include "readers/xml_writer_settings.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDataSetWriter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"
#include "vtkXMLWriter.h"

namespace shellmap {

namespace fs = std::filesystem;

const std::vector<std::string>& output_extensions(OutputKind kind) {
  static const std::vector<std::string> shell = {".vtu"}, grid = {".vtu"},
                                        surface = {".vtp", ".vtk", ".obj", ".off", ".ply", ".stl", ".glb"},
                                        mapped = {".vtp", ".vtu", ".vtk", ".obj", ".off", ".ply", ".stl", ".glb"},
                                        uv_mesh = {".obj", ".vtp"},
                                        mesh = {".obj", ".off", ".vtp", ".ply"}, image = {".vti"}, any = {};
  switch (kind) {
    case OutputKind::Shell: return shell;
    case OutputKind::Grid: return grid;
    case OutputKind::Surface: return surface;
    case OutputKind::MappedTexture: return mapped;
    case OutputKind::UVMesh: return uv_mesh;
    case OutputKind::Mesh: return mesh;
    case OutputKind::Image: return image;
    case OutputKind::Text: return any;
  }
  return any;
}

std::string extension_list(OutputKind kind) {
  std::string s;
  for (const std::string& e : output_extensions(kind)) s += (s.empty() ? "" : ", ") + e;
  return s;
}

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Temporaries alive now, for the signal handler (fixed storage: async-signal-safe).
constexpr int kMaxTemps = 16;
char g_temp_paths[kMaxTemps][PATH_MAX];
volatile sig_atomic_t g_temp_used[kMaxTemps];

void remove_temps_and_die(int sig) {
  for (int i = 0; i < kMaxTemps; ++i)
    if (g_temp_used[i]) ::unlink(g_temp_paths[i]);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void register_temp(const std::string& path) {
  static bool installed = false;
  if (!installed) {
    struct sigaction sa {};
    sa.sa_handler = remove_temps_and_die;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
    installed = true;
  }
  for (int i = 0; i < kMaxTemps; ++i)
    if (!g_temp_used[i] && path.size() < PATH_MAX) {
      std::memcpy(g_temp_paths[i], path.c_str(), path.size() + 1);
      g_temp_used[i] = 1;
      return;
    }
}

void forget_temp(const std::string& path) {
  for (int i = 0; i < kMaxTemps; ++i)
    if (g_temp_used[i] && path == g_temp_paths[i]) g_temp_used[i] = 0;
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw InputError("cannot write '" + path + "': " + why);
}

// The nearest ancestor of `p` that exists, to say why a folder cannot be used.
std::string blocking_ancestor(const fs::path& p) {
  for (fs::path a = p; !a.empty() && a != a.parent_path(); a = a.parent_path()) {
    struct stat st {};
    if (::stat(a.c_str(), &st) == 0)
      return S_ISDIR(st.st_mode) ? "" : "'" + a.string() + "' is not a folder";
  }
  return "";
}

}  // namespace

OutputFiles::OutputFiles(const std::vector<std::string>& inputs) {
  for (const std::string& in : inputs) {
    struct stat st {};
    if (::stat(in.c_str(), &st) == 0) inputs_.emplace_back(st.st_dev, st.st_ino);
  }
}

OutputFiles::~OutputFiles() {
  for (const Output& o : outputs_)
    if (!o.temp.empty()) {
      ::unlink(o.temp.c_str());
      forget_temp(o.temp);
    }
}

void OutputFiles::add(const std::string& path, OutputKind kind) {
  if (path.empty()) throw UsageError("an output path is empty");
  const std::string ext = lower_extension(path);
  const auto& allowed = output_extensions(kind);
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), ext) == allowed.end())
    throw UsageError("cannot write '" + path + "': unsupported extension '" + ext + "' here (use " +
                     extension_list(kind) + ")");
  const std::string name = fs::path(path).filename().string();
  if (name.empty() || name == "." || name == "..") refuse(path, "is a folder");
  if (name.size() > NAME_MAX) refuse(path, "the file name is longer than " + std::to_string(NAME_MAX) + " bytes");
  if (path.size() >= PATH_MAX) refuse(path, "the path is longer than " + std::to_string(PATH_MAX - 1) + " bytes");

  Output o;
  o.path = path;
  o.destination = path;
  o.kind = kind;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode)) {
      std::error_code ec;
      const fs::path target = fs::canonical(path, ec);
      if (ec) refuse(path, "a symbolic link to nothing (" + ec.message() + ")");
      o.destination = target.string();
      if (::stat(o.destination.c_str(), &st) != 0) refuse(path, std::strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) refuse(path, "is a folder");
    if (!S_ISREG(st.st_mode)) refuse(path, "exists and is not a regular file (a device, pipe or socket); not replaced");
    for (const auto& in : inputs_)
      if (in.first == st.st_dev && in.second == st.st_ino) refuse(path, "it is also an input file; not overwritten");
    if (::access(o.destination.c_str(), W_OK) != 0) refuse(path, "the file is read-only");
  } else if (errno != ENOENT) {
    const std::string why = errno == ENOTDIR ? blocking_ancestor(fs::path(path).parent_path()) : "";
    refuse(path, why.empty() ? std::string(std::strerror(errno)) : why);
  }
  fs::path folder = fs::path(o.destination).parent_path();
  if (folder.empty()) folder = ".";
  struct stat dst {};
  if (::stat(folder.c_str(), &dst) != 0) {
    const std::string why = blocking_ancestor(folder);
    refuse(path, why.empty() ? "folder '" + folder.string() + "' does not exist" : why);
  }
  if (!S_ISDIR(dst.st_mode)) refuse(path, "'" + folder.string() + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) refuse(path, "folder '" + folder.string() + "' is not writable");
  std::error_code ec;
  const fs::path key = fs::weakly_canonical(o.destination, ec);
  for (const Output& other : outputs_)
    if (fs::weakly_canonical(other.destination, ec) == key)
      throw UsageError("'" + path + "' is given as two outputs");
  // The temporary: hidden, in the same folder (so rename replaces atomically), short
  // enough for any valid name, keeping the extension (VTK's PLY writer insists on it).
  const std::string stem = fs::path(o.destination).filename().string().substr(0, 160);
  o.temp = (folder / ("." + stem + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(outputs_.size()) +
                      (ext.size() <= 16 ? ext : std::string())))
               .string();
  outputs_.push_back(o);
}

OutputFiles::Output& OutputFiles::find(const std::string& path) {
  for (Output& o : outputs_)
    if (o.path == path) return o;
  throw std::logic_error("output '" + path + "' was not declared");
}

// STL has no texture coordinates (the format holds triangles and normals only).
static void warn_stl_drops_uvs(const std::string& path) {
  std::cerr << "warning: " << path << ": STL cannot hold texture coordinates, the UVs are not written (use .obj, .ply or .glb)\n";
}

void OutputFiles::write_dataset(const std::string& path, vtkDataObject* data) {
  Output& o = find(path);
  const std::string ext = lower_extension(o.path);
  register_temp(o.temp);
  shellmaps::CaptureScope capture;
  if (ext == ".vtu" && !vtkUnstructuredGrid::SafeDownCast(data))
    refuse(o.path, "the result is not an unstructured grid (use .vtp)");
  if (ext == ".vtp" && !vtkPolyData::SafeDownCast(data)) refuse(o.path, "the result is not a polydata (use .vtu)");
  if (ext == ".vti" && !vtkImageData::SafeDownCast(data)) refuse(o.path, "the result is not an image");
  if (ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl" || ext == ".glb") {
    // Graphics formats: triangles, positions and UVs only (readers/surface_writers.h).
    auto* poly = vtkPolyData::SafeDownCast(data);
    if (!poly) refuse(o.path, "the result is not a surface (use .vtu or .vtk)");
    if (ext == ".stl" && (poly->GetCellData()->GetArray("CornerUV") || poly->GetPointData()->GetTCoords()))
      warn_stl_drops_uvs(o.path);
    const shellmaps::Status st = shellmaps::write_surface_file(o.temp, poly, ext);
    if (!st.ok()) {
      const size_t p = st.message.find("cannot write: ");
      refuse(o.path, p == std::string::npos ? st.message : st.message.substr(p + 14));
    }
    o.written = true;
    return;
  }
  vtkSmartPointer<vtkXMLWriter> xml;
  vtkSmartPointer<vtkDataSetWriter> legacy;
  if (ext == ".vtu") xml = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
  else if (ext == ".vtp") xml = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  else if (ext == ".vti") xml = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  else if (ext == ".vtk") legacy = vtkSmartPointer<vtkDataSetWriter>::New();
  else refuse(o.path, "unsupported extension '" + ext + "'");
  vtkAlgorithm* writer = xml ? static_cast<vtkAlgorithm*>(xml) : static_cast<vtkAlgorithm*>(legacy);
  shellmaps::VTKMessages messages(writer);
  writer->SetInputDataObject(data);
  errno = 0;
  int ok = 0;
  if (xml) {
    xml->SetFileName(o.temp.c_str());
    shellmaps::configure_xml_writer(xml, compression_);
    ok = xml->Write();
  } else {
    legacy->SetFileName(o.temp.c_str());
    legacy->SetFileTypeToBinary();
    ok = legacy->Write();
  }
  std::string error = messages.error;
  if (error.empty() && !capture.window->first_error.empty()) error = shellmaps::clean_vtk_message(capture.window->first_error);
  if (ok != 1 || !error.empty()) {
    const int e = errno;
    ::unlink(o.temp.c_str());
    refuse(o.path, !error.empty() ? error : e ? std::string(std::strerror(e)) : std::string("the writer failed"));
  }
  o.written = true;
}

void OutputFiles::write_text(const std::string& path, const std::string& text) {
  Output& o = find(path);
  register_temp(o.temp);
  const int fd = ::open(o.temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) refuse(o.path, std::strerror(errno));
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = errno;
      ::close(fd);
      ::unlink(o.temp.c_str());
      refuse(o.path, std::strerror(e));
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(o.temp.c_str());
    refuse(o.path, std::strerror(e));
  }
  o.written = true;
}

void OutputFiles::write_mesh(const std::string& path, const shellmaps::TriMesh& mesh) {
  Output& o = find(path);
  register_temp(o.temp);
  if (lower_extension(o.path) == ".stl" && mesh.has_uv()) warn_stl_drops_uvs(o.path);
  const shellmaps::Status st = shellmaps::write_mesh_file(o.temp, mesh, lower_extension(o.path));
  if (!st.ok()) {
    std::string why = st.message;
    const size_t p = why.find("cannot write: ");
    refuse(o.path, p == std::string::npos ? why : why.substr(p + 14));
  }
  o.written = true;
}

void OutputFiles::commit() {
  for (Output& o : outputs_)
    if (!o.written) throw std::logic_error("output '" + o.path + "' was declared but not written");
  // For the tests: a signal arriving once every temporary is written (the worst moment).
  if (const char* sig = std::getenv("SHELLMAP_TEST_SIGNAL_BEFORE_COMMIT")) ::raise(std::atoi(sig));
  // All or nothing: each existing destination is kept under a hard link (a copy where links
  // fail) until every rename has succeeded; a failed rename puts back what was replaced and
  // removes what was new, so no part of the group appears.
  std::vector<std::string> backups(outputs_.size());
  auto drop_backups = [&] {
    for (std::string& b : backups)
      if (!b.empty()) {
        ::unlink(b.c_str());
        forget_temp(b);
      }
  };
  for (size_t i = 0; i < outputs_.size(); ++i) {
    const Output& o = outputs_[i];
    struct stat st {};
    if (::stat(o.destination.c_str(), &st) != 0) continue;  // nothing there to keep
    const std::string b = o.temp + "-old";
    register_temp(b);
    std::error_code ec;
    if (::link(o.destination.c_str(), b.c_str()) != 0 && !fs::copy_file(o.destination, b, ec)) {
      forget_temp(b);
      drop_backups();
      refuse(o.path, "cannot keep the previous file while replacing it (" + ec.message() + "); nothing was replaced");
    }
    backups[i] = b;
  }
  const char* fail_at = std::getenv("SHELLMAP_TEST_FAIL_RENAME");  // for the tests: the n-th rename fails
  for (size_t i = 0; i < outputs_.size(); ++i) {
    Output& o = outputs_[i];
    const bool injected = fail_at && std::atoi(fail_at) == static_cast<int>(i) + 1;
    if (injected) errno = EIO;
    if (injected || ::rename(o.temp.c_str(), o.destination.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      for (size_t j = 0; j < i; ++j) {  // undo the renames done
        if (backups[j].empty()) ::unlink(outputs_[j].destination.c_str());
        else if (::rename(backups[j].c_str(), outputs_[j].destination.c_str()) != 0) forget_temp(backups[j]);  // kept
        else forget_temp(backups[j]);
        backups[j].clear();
      }
      drop_backups();
      refuse(o.path, why + "; none of the " + std::to_string(outputs_.size()) + " outputs was written");
    }
    forget_temp(o.temp);
    o.temp.clear();
  }
  drop_backups();
}

}  // namespace shellmap
