// libFuzzer target: the header-count checks that stand before VTK's readers (STL, legacy
// VTK, VTK XML .vtp/.vtu; the format picked from the first bytes, as the files themselves
// say; PLY has its own target, fuzz_ply_counts) must never crash, hang or allocate from a count; a refusal must say why.
// This fuzzes the guard that decides what VTK's readers see, not VTK's readers.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "readers/parse/header_counts.h"
#include "readers/parse/vtk_xml_arrays.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  shellmaps::Status s;
  if (text.compare(0, 5, "# vtk") == 0) s = shellmaps::check_legacy_vtk_counts(text);
  else if (text.compare(0, 1, "<") == 0) {
    s = shellmaps::check_vtk_xml_counts(text);
    if (s.ok()) s = shellmaps::check_vtk_xml_arrays(text);
  }
  else s = shellmaps::check_stl_counts(text);
  if (!s.ok() && s.message.empty()) std::abort();
  return 0;
}
