// Tests of core/base/stopwatch.h.
#include "core/base/stopwatch.h"

#include <gtest/gtest.h>

namespace shellmaps {
namespace {

TEST(Stopwatch, SecondsSinceAPointInThePastAreThatManyOrMore) {
  const SteadyClock::time_point past = SteadyClock::now() - std::chrono::milliseconds(1500);
  const double s = seconds_since(past);
  EXPECT_GE(s, 1.5);
  EXPECT_LT(s, 1.5 + 60);  // not some other unit
  EXPECT_GE(seconds_since(SteadyClock::now()), 0.0);
}

}  // namespace
}  // namespace shellmaps
