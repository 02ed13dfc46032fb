#include "core/texture/texture_space_kind.h"

#include "core/base/enum_names.h"

namespace shellmaps {
namespace {

const EnumName<TextureSpaceKind> kNames[] = {{TextureSpaceKind::Intrinsic, "intrinsic"},
                                             {TextureSpaceKind::UV, "uv"},
                                             {TextureSpaceKind::LSCM, "lscm"},
                                             {TextureSpaceKind::Atlas, "atlas"}};

}  // namespace

const char* to_string(TextureSpaceKind t) { return enum_name(kNames, t); }
bool parse_texture_space(const std::string& s, TextureSpaceKind& t) { return parse_enum_name(kNames, s, t); }

}  // namespace shellmaps
