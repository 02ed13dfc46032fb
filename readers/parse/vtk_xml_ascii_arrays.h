#pragma once
// The ASCII arrays of a VTK XML file (.vtu, .vtp) against their piece's counts, checked before
// VTK's readers see the file. VTK 9.2's vtkXMLDataReader::ReadPieceData dereferences freed or
// unset memory (SIGSEGV) when an inline ASCII cell-data array holds fewer values than its
// piece's cells times its components, which a value that is not a number also causes (the
// parse stops there). Binary and appended arrays carry their own byte counts and VTK refuses
// short ones cleanly, so only format="ascii" arrays are read here. The check is VTK-free, walks
// the text once, allocates nothing from a count, and refuses only what VTK cannot read: more
// values than needed are left to VTK (it ignores them), as are arrays outside Point/CellData.
// Messages name the piece, the array and the first bad value; callers add the file.
#include <string>

#include "core/base/status.h"

namespace shellmaps {

Status check_vtk_xml_ascii_arrays(const std::string& data);

}  // namespace shellmaps
