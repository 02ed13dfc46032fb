#pragma once
// The arrays of a VTK XML file (.vtu, .vtp, .vti) checked before VTK's readers see it, for what
// VTK 9.2 trusts (fuzz_vtk_xml_files found the crashes named here):
// - the words it acts on: an array type that is not a VTK word type (Float28) leaves it a null
//   array and vtkXMLReader::ReadXMLInformation dereferences it (SIGSEGV); an unknown format or a
//   component count that is not a positive integer makes it read an empty grid without a word;
//   an unknown header type, byte order or compressor it refuses with a multi-line log, which a
//   one-line message here replaces;
// - point and cell data against their piece's counts: vtkXMLDataReader::ReadPieceData
//   segfaults when a cell-data array cannot be read whole (an ASCII array with fewer values than
//   the piece's cells times its components, or a value that is not a number; a binary one whose
//   base64 breaks off or whose blocks do not decompress), so cell data of every format is
//   decoded (readers/parse/vtk_xml_binary.h) and counted; VTK refuses short point data
//   cleanly, so only its ASCII arrays are read, for a clearer message; more values than needed
//   are left to VTK (it ignores them);
// - cell offsets against the connectivity: VTK sizes the connectivity from the last offset and
//   aborts when that allocation fails.
// The check is VTK-free, decodes each checked array once, allocates nothing from a count, and refuses only
// what VTK cannot read. Messages name the piece and the array; callers add the file.
#include <string>

#include "core/base/status.h"

namespace shellmaps {

Status check_vtk_xml_arrays(const std::string& data);

}  // namespace shellmaps
