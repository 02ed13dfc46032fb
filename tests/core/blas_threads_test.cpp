// Tests for core/base/blas_threads.h: the count is set, read back and restored.
#include "core/base/blas_threads.h"

#include <atomic>

#include <dlfcn.h>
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

namespace {
// The team size of an OpenMP region asking for 4 threads in its num_threads clause, as
// CHOLMOD's supernodal factorization does; libgomp's entry point (GOMP_parallel), 0 without.
int team_of_four() {
  using Fn = void (*)(void*);
  using Parallel = void (*)(Fn, void*, unsigned, unsigned);
  using Get = int (*)();
  auto parallel = reinterpret_cast<Parallel>(dlsym(RTLD_DEFAULT, "GOMP_parallel"));
  static Get get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "omp_get_num_threads"));
  if (!parallel || !get) return 0;
  std::atomic<int> team{0};
  parallel([](void* d) { static_cast<std::atomic<int>*>(d)->store(get()); }, &team, 4, 0);
  return team.load();
}
}  // namespace

TEST(BlasThreads, OneThreadRunsFixedSizeOpenMPRegionsSerially) {
  const int levels = openmp_max_active_levels();
  if (levels < 0 || team_of_four() == 0) GTEST_SKIP() << "no libgomp in this process";
  if (levels > 0) {
    EXPECT_EQ(team_of_four(), 4);
  }
  {
    ScopedBlasThreads scoped(1);
    EXPECT_EQ(openmp_max_active_levels(), 0);
    EXPECT_EQ(team_of_four(), 1);
  }
  EXPECT_EQ(openmp_max_active_levels(), levels);
  EXPECT_FALSE(set_openmp_max_active_levels(-1));
}
