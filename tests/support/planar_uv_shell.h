#pragma once
// The normal-offset shell of the planar unit patch of nx x nx squares in its UV texture space
// (UVs = x, y): a perfect shell map, (x, y, z) <-> (u, v, w) with w = z H / h and H = h.
#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"

namespace shellmaps::test {

// The normal-offset shell of any mesh with UVs, in its UV texture space.
inline ShellResult uv_shell(const TriMesh& mesh, double height_fraction = 0.1) {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = height_fraction;
  o.texture = TextureSpaceKind::UV;
  return generate_shell(mesh, o);
}

inline ShellResult planar_uv_shell(int nx, double height_fraction = 0.1) {
  return uv_shell(make_planar_patch(nx, nx), height_fraction);
}

}  // namespace shellmaps::test
