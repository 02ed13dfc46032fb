// Tests of core/texture/texture_space_kind.h: the names of the texture-space kinds.
#include "core/texture/texture_space_kind.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace shellmaps {
namespace {

TEST(TextureSpaceKind, EveryNameParsesBackToItsKind) {
  std::set<std::string> names;
  for (TextureSpaceKind t : {TextureSpaceKind::Intrinsic, TextureSpaceKind::UV, TextureSpaceKind::LSCM,
                             TextureSpaceKind::Atlas}) {
    TextureSpaceKind back = t == TextureSpaceKind::UV ? TextureSpaceKind::Atlas : TextureSpaceKind::UV;
    ASSERT_TRUE(parse_texture_space(to_string(t), back)) << to_string(t);
    EXPECT_EQ(back, t);
    names.insert(to_string(t));
  }
  EXPECT_EQ(names, (std::set<std::string>{"intrinsic", "uv", "lscm", "atlas"}));
}

TEST(TextureSpaceKind, UnknownNamesAreRejectedAndLeaveTheValue) {
  for (const char* s : {"", "UV", "auto", "uvw"}) {
    TextureSpaceKind t = TextureSpaceKind::LSCM;
    EXPECT_FALSE(parse_texture_space(s, t)) << s;
    EXPECT_EQ(t, TextureSpaceKind::LSCM);
  }
}

}  // namespace
}  // namespace shellmaps
