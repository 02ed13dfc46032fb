#include "core/texture/texture_space_kind.h"

namespace shellmaps {

const char* to_string(TextureSpaceKind t) {
  switch (t) {
    case TextureSpaceKind::Intrinsic: return "intrinsic";
    case TextureSpaceKind::UV: return "uv";
    case TextureSpaceKind::LSCM: return "lscm";
    case TextureSpaceKind::Atlas: return "atlas";
  }
  return "unknown";
}

bool parse_texture_space(const std::string& s, TextureSpaceKind& t) {
  for (TextureSpaceKind c : {TextureSpaceKind::Intrinsic, TextureSpaceKind::UV, TextureSpaceKind::LSCM,
                             TextureSpaceKind::Atlas})
    if (s == to_string(c)) {
      t = c;
      return true;
    }
  return false;
}

}  // namespace shellmaps
