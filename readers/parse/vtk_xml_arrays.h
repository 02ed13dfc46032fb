#pragma once
// The arrays of a VTK XML file (.vtu, .vtp, .vti) checked before VTK's readers see it, for what
// VTK 9.2 trusts (fuzz_vtk_xml_files found the crashes named here):
// - the words it acts on: an array type that is not a VTK word type (Float28) leaves it a null
//   array and vtkXMLReader::ReadXMLInformation dereferences it (SIGSEGV); an unknown format or a
//   component count that is not a positive integer makes it read an empty grid without a word;
//   an unknown header type, byte order or compressor it refuses with a multi-line log, which a
//   one-line message here replaces;
// - inline ASCII arrays of point and cell data against their piece's counts:
//   vtkXMLDataReader::ReadPieceData segfaults when an ASCII cell-data array holds fewer values
//   than the piece's cells times its components, which a value that is not a number also
//   causes (the parse stops there). Binary and appended arrays carry their own byte counts and
//   VTK refuses short ones cleanly; more values than needed are left to VTK (it ignores them).
// The check is VTK-free, walks the text once, allocates nothing from a count, and refuses only
// what VTK cannot read. Messages name the piece and the array; callers add the file.
#include <string>

#include "core/base/status.h"

namespace shellmaps {

Status check_vtk_xml_arrays(const std::string& data);

}  // namespace shellmaps
