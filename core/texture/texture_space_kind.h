#pragma once
// The kinds of texture space of a shell (spec §1) and their names, apart from the texture
// corners themselves (core/texture/texture_space.h) so that options can name a kind cheaply.
#include <string>

namespace shellmaps {

enum class TextureSpaceKind {
  Intrinsic,  // each prism's detached right prism (spec §1)
  UV,         // per-corner UVs, w = l H / k, H = h sigma (spec §1)
  LSCM,       // UVs of a least-squares conformal map (core/texture/lscm.h; disk-shaped meshes), then as UV
  Atlas,      // UVs of a multi-chart texture atlas (core/texture/texture_atlas.h; any manifold mesh), then as UV
};

// "intrinsic", "uv", "lscm", "atlas".
const char* to_string(TextureSpaceKind t);
// False (t unchanged) when s names no kind.
bool parse_texture_space(const std::string& s, TextureSpaceKind& t);

}  // namespace shellmaps
