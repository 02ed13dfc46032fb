#pragma once
// Reading a VTK XML file (.vtp, .vtu) into a dataset with one clear error: the file is
// checked (exists, regular, not empty, header counts the file can hold) before VTK's
// reader sees it, and VTK's own messages are captured instead of printed.
#include <string>

#include "core/base/status.h"
#include "shellmapsReadersModule.h"

class vtkXMLReader;

namespace shellmaps {

// Runs `reader` (a vtkXMLUnstructuredGridReader, vtkXMLPolyDataReader, ...) on `path`.
// `kind` names the expected content in messages ("VTK XML unstructured grid (.vtu)").
// Fails with "'<path>': <problem>" (no such file, empty, not a <kind>, truncated or
// corrupt data as VTK reports it in one line).
SHELLMAPSREADERS_EXPORT Status read_vtk_xml(const std::string& path, vtkXMLReader* reader, const std::string& kind);

}  // namespace shellmaps
