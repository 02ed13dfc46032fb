// Tests for core/base/blas_threads.h: the count is set, read back and restored.
#include "core/base/blas_threads.h"

#include <gtest/gtest.h>

using namespace shellmaps;

TEST(BlasThreads, ScopedCountIsSetAndRestored) {
  const int before = blas_threads();
  if (before == 0) GTEST_SKIP() << "this BLAS has no thread-count entry points";
  const int other = before == 1 ? 2 : 1;
  {
    ScopedBlasThreads scoped(other);
    EXPECT_EQ(blas_threads(), other);
  }
  EXPECT_EQ(blas_threads(), before);
  EXPECT_FALSE(set_blas_threads(0));
}

TEST(BlasThreads, ScopedOpenMPCountIsSetAndRestored) {
  const int before = openmp_threads();
  if (before == 0) GTEST_SKIP() << "no OpenMP runtime in this process";
  const int other = before == 1 ? 2 : 1;
  {
    ScopedBlasThreads scoped(other);
    EXPECT_EQ(openmp_threads(), other);
  }
  EXPECT_EQ(openmp_threads(), before);
  EXPECT_FALSE(set_openmp_threads(0));
}
