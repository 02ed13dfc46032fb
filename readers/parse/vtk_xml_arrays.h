#pragma once
// The arrays of a VTK XML file (.vtu, .vtp, .vti) checked before VTK's readers see it, for what
// VTK 9.2 trusts (fuzz_vtk_xml_files found the crashes named here):
// - the words it acts on: an array type that is not a VTK word type (Float28) leaves it a null
//   array and vtkXMLReader::ReadXMLInformation dereferences it (SIGSEGV); an unknown format or a
//   component count that is not a positive integer makes it read an empty grid without a word;
//   an unknown header type, byte order or compressor it refuses with a multi-line log, which a
//   one-line message here replaces;
// - every array against its count (field data: its NumberOfTuples; points and point data: the
//   piece's points; cell data and the offsets and types of <Cells>, <Polys>, ...: the piece's
//   cells; times the components): VTK 9.2 segfaults in vtkXMLDataReader::ReadPieceData when a
//   cell-data array cannot be read whole, and in vtkXMLDataParser::ReadBlock on a field-data
//   array of zero compressed blocks. So every array of every format is decoded
//   (readers/parse/vtk_xml_binary.h) and counted: an ASCII array must hold enough numbers of its
//   type, a binary one enough bytes whose base64 does not break off and whose blocks decompress;
//   more values than needed are left to VTK (it ignores them);
// - cell offsets against the connectivity: VTK sizes the connectivity from the last offset and
//   aborts when that allocation fails.
// The check is VTK-free, decodes each checked array once, allocates nothing from a count, and refuses only
// what VTK cannot read. Messages name the piece and the array; callers add the file.
#include <string>

#include "core/base/status.h"

namespace shellmaps {

Status check_vtk_xml_arrays(const std::string& data);

}  // namespace shellmaps
