// Tests of core/base/enum_names.h: one name table serves both directions.
#include "core/base/enum_names.h"

#include <gtest/gtest.h>

namespace shellmaps {
namespace {

enum class Colour { Red, Green, Blue, Unlisted };
const EnumName<Colour> kColours[] = {{Colour::Red, "red"}, {Colour::Green, "green"}, {Colour::Blue, "blue"}};

TEST(EnumNames, NamesAndParsesAreInverseOverTheTable) {
  for (const auto& entry : kColours) {
    EXPECT_STREQ(enum_name(kColours, entry.first), entry.second);
    Colour c = Colour::Unlisted;
    ASSERT_TRUE(parse_enum_name(kColours, entry.second, c));
    EXPECT_EQ(c, entry.first);
  }
}

TEST(EnumNames, UnlistedValuesAndNamesAreReported) {
  EXPECT_STREQ(enum_name(kColours, Colour::Unlisted), "unknown");
  Colour c = Colour::Green;
  EXPECT_FALSE(parse_enum_name(kColours, "Red", c));
  EXPECT_FALSE(parse_enum_name(kColours, "", c));
  EXPECT_EQ(c, Colour::Green);
}

}  // namespace
}  // namespace shellmaps
