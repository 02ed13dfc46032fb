// libFuzzer target: parse_off on arbitrary bytes must never crash, leak or allocate
// from an unchecked header count; a success must give a consistent mesh.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "readers/parse/mesh_writers.h"
#include "readers/parse/off_parse.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  shellmaps::TriMesh mesh;
  std::vector<std::string> warnings;
  const shellmaps::Status s =
      shellmaps::parse_off(std::string_view(reinterpret_cast<const char*>(data), size), mesh, &warnings);
  if (!s.ok()) {
    if (mesh.num_vertices() != 0 || mesh.num_faces() != 0 || s.message.empty()) std::abort();
    return 0;
  }
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      if (v < 0 || v >= mesh.num_vertices() || v == mesh.F(f, (c + 1) % 3)) std::abort();
    }
  for (int i = 0; i < mesh.V.size(); ++i)
    if (!std::isfinite(mesh.V.data()[i])) std::abort();
  // What was read writes and reads back to the same arrays.
  shellmaps::TriMesh back;
  if (!shellmaps::parse_off(shellmaps::write_off(mesh), back).ok() || back.V != mesh.V || back.F != mesh.F)
    std::abort();
  return 0;
}
