// check_shell_finite names the first NaN / infinite point or texture corner row.
#include "core/validity/finite_values.h"

#include <gtest/gtest.h>

#include <limits>

namespace {

TEST(finite_values, NamesTheFirstNonFinitePointOrTextureCorner) {
  shellmaps::MatrixX3d X = shellmaps::MatrixX3d::Random(5, 3);
  shellmaps::MatrixX12d C = shellmaps::MatrixX12d::Random(4, 12);
  EXPECT_TRUE(shellmaps::check_shell_finite(X, C).ok());
  EXPECT_EQ(shellmaps::first_non_finite_row(X), -1);
  C(2, 7) = std::numeric_limits<double>::infinity();
  C(3, 0) = std::numeric_limits<double>::quiet_NaN();
  shellmaps::Status s = shellmaps::check_shell_finite(X, C);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message, "tet 2 has a non-finite texture corner");
  X(3, 1) = std::numeric_limits<double>::quiet_NaN();
  X(4, 2) = -std::numeric_limits<double>::infinity();
  s = shellmaps::check_shell_finite(X, C);
  EXPECT_EQ(s.message, "point 3 is not finite");  // points first, then corners
  EXPECT_EQ(shellmaps::first_non_finite_row(X), 3);
}

}  // namespace
