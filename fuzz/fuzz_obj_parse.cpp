// libFuzzer target: parse_obj on arbitrary bytes must never crash or leak; a success
// must give in-range, non-repeated indices, finite data, and survive write_obj.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "readers/parse/mesh_writers.h"
#include "readers/parse/obj_parse.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  shellmaps::TriMesh mesh;
  std::vector<std::string> warnings;
  const shellmaps::Status s =
      shellmaps::parse_obj(std::string_view(reinterpret_cast<const char*>(data), size), mesh, &warnings);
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
  if (mesh.UV.rows() != 0 && !mesh.has_uv()) std::abort();
  for (int i = 0; i < mesh.UV.size(); ++i)
    if (!std::isfinite(mesh.UV.data()[i])) std::abort();
  shellmaps::TriMesh back;
  if (!shellmaps::parse_obj(shellmaps::write_obj(mesh), back).ok() || back.V != mesh.V || back.F != mesh.F ||
      back.UV != mesh.UV)
    std::abort();
  return 0;
}
