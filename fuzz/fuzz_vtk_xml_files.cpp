// libFuzzer target: whole VTK XML files (.vtu shells, .vtp meshes) through the reader path
// the CLI takes: read_shell_file (header counts, VTK's reader with its messages captured,
// connectivity, non-finite points and texture corners) then grid_to_shell and the stretch
// of every tet (shellmap stretch / check / optimize / map); read_mesh then the mesh checks
// (shellmap info / generate); read_vtk_xml with VTK's image reader (a volume texture, shellmap
// volume). Nothing may crash, hang or allocate from a count; a refusal must say why. The
// format is picked from the file's own type attribute.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "apps/shellmap/command.h"
#include "apps/shellmap/shell_file.h"
#include "core/mesh/mesh_checks.h"
#include "core/stretch/tet_stretch.h"
#include "filters/shell_grid.h"
#include "readers/read_mesh.h"
#include "readers/read_vtk_xml.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataReader.h"

namespace {

void read_shell(const std::string& path) {
  try {
    auto reader = shellmap::read_shell_file(path);
    shellmaps::Shell shell;
    const shellmaps::Status st = shellmaps::grid_to_shell(reader->GetOutput(), shell);
    if (!st.ok()) {
      if (st.message.empty()) std::abort();
      return;
    }
    (void)shellmaps::compute_tet_stretch(shell);
  } catch (const shellmap::InputError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
}

void read_surface(const std::string& path) {
  shellmaps::TriMesh mesh;
  const shellmaps::Status st = shellmaps::read_mesh(path, mesh);
  if (!st.ok()) {
    if (st.message.empty()) std::abort();
    return;
  }
  (void)shellmaps::check_mesh(mesh);
  (void)shellmaps::validate_for_shell(mesh);
}

void read_image(const std::string& path) {
  vtkNew<vtkXMLImageDataReader> reader;
  const shellmaps::Status st = shellmaps::read_vtk_xml(path, reader, "VTK XML image file (.vti)");
  if (!st.ok() && st.message.empty()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const bool grid = text.find("type=\"UnstructuredGrid\"") != std::string::npos;
  const bool image = !grid && text.find("type=\"ImageData\"") != std::string::npos;
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    return std::string(tmp && *tmp ? tmp : "/tmp");
  }();
  const std::string path = dir + "/fuzz_vtk_xml_files-" + std::to_string(::getpid()) + (grid ? ".vtu" : image ? ".vti" : ".vtp");
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  if (grid) read_shell(path);
  else if (image) read_image(path);
  else read_surface(path);
  std::remove(path.c_str());
  return 0;
}
