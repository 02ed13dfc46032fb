// BLAS and OpenMP thread counts through their entry points, found at run time.
#include "core/base/blas_threads.h"

#include <dlfcn.h>

namespace shellmaps {

int blas_threads() {
  using Get = int (*)();
  auto get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return get ? get() : 0;
}

bool set_blas_threads(int threads) {
  using Set = void (*)(int);
  auto set = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (!set || threads < 1) return false;
  set(threads);
  return true;
}

int openmp_threads() {
  using Get = int (*)();
  auto get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "omp_get_max_threads"));
  return get ? get() : 0;
}

bool set_openmp_threads(int threads) {
  using Set = void (*)(int);
  auto set = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "omp_set_num_threads"));
  if (!set || threads < 1) return false;
  set(threads);
  return true;
}

int openmp_max_active_levels() {
  using Get = int (*)();
  auto get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
  return get ? get() : -1;
}

bool set_openmp_max_active_levels(int levels) {
  using Set = void (*)(int);
  auto set = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
  if (!set || levels < 0) return false;
  set(levels);
  return true;
}

}  // namespace shellmaps
