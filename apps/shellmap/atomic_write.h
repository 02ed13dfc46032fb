#pragma once
// Writes a dataset so that nothing half-written is ever left at the destination:
// the writer writes "<path>.tmp-<pid>" and only a complete file is renamed to <path>.
// The writer is chosen by extension (.vtu .vtp .vti .vtk). Throws
// InputError naming the path on failure (unsupported extension, I/O error).
#include <string>

class vtkDataObject;

namespace shellmap {

void write_dataset_atomically(vtkDataObject* data, const std::string& path);

// Writes text (JSON, CSV) the same way.
void write_text_atomically(const std::string& text, const std::string& path);

}  // namespace shellmap
