#include "atomic_write.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <system_error>

#include "command.h"
#include "vtkDataObject.h"
#include "vtkDataSetWriter.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"
#include "vtkXMLWriter.h"

namespace shellmap {

namespace fs = std::filesystem;

namespace {

std::string temp_path_for(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

void commit(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError("cannot write '" + path + "': " + ec.message());
  }
}

void check_parent(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw InputError("cannot write '" + path + "': folder '" + parent.string() + "' does not exist");
}

}  // namespace

void write_dataset_atomically(vtkDataObject* data, const std::string& path, XmlCompression compression) {
  check_parent(path);
  const std::string ext = fs::path(path).extension().string();
  const std::string tmp = temp_path_for(path);
  int ok = 0;
  if (ext == ".vtu" || ext == ".vtp") {
    vtkSmartPointer<vtkXMLWriter> w;
    if (ext == ".vtu") w = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    else w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    w->SetInputDataObject(data);
    w->SetFileName(tmp.c_str());
    // Inline binary: this VTK build (ParaView 5.11) fails to read back appended data past ~4 KB.
    w->SetDataModeToBinary();
    if (compression == XmlCompression::LZ4) w->SetCompressorTypeToLZ4();
    else if (compression == XmlCompression::ZLib) w->SetCompressorTypeToZLib();
    else w->SetCompressorTypeToNone();
    ok = w->Write();
  } else if (ext == ".vtk") {
    vtkNew<vtkDataSetWriter> w;
    w->SetInputDataObject(data);
    w->SetFileName(tmp.c_str());
    w->SetFileTypeToBinary();
    ok = w->Write();
  } else {
    throw InputError("cannot write '" + path + "': unsupported extension '" + ext + "' (use .vtu, .vtp or .vtk)");
  }
  if (!ok) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError("cannot write '" + path + "': the writer failed");
  }
  commit(tmp, path);
}

void write_text_atomically(const std::string& text, const std::string& path) {
  check_parent(path);
  const std::string tmp = temp_path_for(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError("cannot write '" + path + "'");
    }
  }
  commit(tmp, path);
}

}  // namespace shellmap
