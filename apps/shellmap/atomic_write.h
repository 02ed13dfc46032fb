#pragma once
// Writes a dataset so that nothing half-written is ever left at the destination:
// the writer writes "<path>.tmp-<pid>" and only a complete file is renamed to <path>.
// The writer is chosen by extension (.vtu .vtp .vtk .obj .off .ply .stl). Throws
// InputError naming the path on failure (unsupported extension, I/O error).
#include <string>

class vtkDataObject;

namespace shellmap {

// The compressor of .vtu / .vtp files (VTK's vtkLZ4DataCompressor, vtkZLibDataCompressor or none).
enum class XmlCompression { LZ4, ZLib, None };

void write_dataset_atomically(vtkDataObject* data, const std::string& path,
                              XmlCompression compression = XmlCompression::ZLib);

// Writes text (JSON, CSV) the same way.
void write_text_atomically(const std::string& text, const std::string& path);

}  // namespace shellmap
