// Tests of core/offset/offset_method.h: the method names, once for the library, filters and CLI.
#include "core/offset/offset_method.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace shellmaps {
namespace {

const OffsetMethod kAll[] = {OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Normal,
                             OffsetMethod::DistanceGradient, OffsetMethod::Barrier};

TEST(OffsetMethod, EveryNameParsesBackToItsMethod) {
  std::set<std::string> names;
  for (OffsetMethod m : kAll) {
    OffsetMethod back = m == OffsetMethod::Normal ? OffsetMethod::Barrier : OffsetMethod::Normal;
    ASSERT_TRUE(parse_offset_method(to_string(m), back)) << to_string(m);
    EXPECT_EQ(back, m);
    names.insert(to_string(m));
  }
  EXPECT_EQ(names.size(), 5u);  // distinct
  EXPECT_EQ(names, (std::set<std::string>{"poisson", "poisson-lsq", "normal", "distance-gradient", "barrier"}));
}

TEST(OffsetMethod, UnknownNamesAreRejectedAndLeaveTheValue) {
  for (const char* s : {"", "Poisson", "poisson ", "lsq", "unknown"}) {
    OffsetMethod m = OffsetMethod::DistanceGradient;
    EXPECT_FALSE(parse_offset_method(s, m)) << s;
    EXPECT_EQ(m, OffsetMethod::DistanceGradient);
  }
}

}  // namespace
}  // namespace shellmaps
