#include "readers/read_vtk_xml.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "readers/parse/header_counts.h"
#include "readers/parse/vtk_xml_arrays.h"
#include "readers/vtk_messages.h"
#include "vtkXMLReader.h"

namespace shellmaps {

Status read_vtk_xml(const std::string& path, vtkXMLReader* reader, const std::string& kind) {
  namespace fs = std::filesystem;
  auto fail = [&](const std::string& what) { return Status::Error(StatusCode::InvalidMesh, "'" + path + "': " + what); };
  std::error_code ec;
  if (!fs::exists(path, ec)) return fail("no such file");
  if (!fs::is_regular_file(path, ec)) return fail("not a regular file");
  {  // the checks hold the whole file; it is released before VTK reads it
    std::string data;
    {
      std::ifstream in(path, std::ios::binary);
      if (!in) return fail("cannot open the file");
      std::ostringstream ss;
      ss << in.rdbuf();
      data = ss.str();
    }
    if (data.empty()) return fail("empty file");
    Status s = check_vtk_xml_counts(data);
    if (s.ok()) s = check_vtk_xml_arrays(data);
    if (!s.ok()) return fail(s.message);
  }
  CaptureScope capture;
  VTKMessages messages(reader);
  if (!reader->CanReadFile(path.c_str())) return fail("not a " + kind);
  reader->SetFileName(path.c_str());
  reader->Update();
  std::string error = messages.error;
  if (error.empty() && !capture.window->first_error.empty()) error = clean_vtk_message(capture.window->first_error);
  if (error.empty() && reader->GetErrorCode() != 0) error = "could not be read as a " + kind;
  if (!error.empty()) return fail(error + " (truncated or corrupt file?)");
  return Status::Success();
}

}  // namespace shellmaps
