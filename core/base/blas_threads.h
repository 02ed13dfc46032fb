#pragma once
// The thread counts of the solvers under CHOLMOD, set in code: the BLAS of its supernodal
// factorization (OpenBLAS through Debian's alternatives) and the OpenMP runtime CHOLMOD is
// built with. Their idle threads spin (sched_yield, OpenMP's spin-wait) between calls and
// compete with the project's own std::thread loops on a small machine. Looked up at run time
// (dlsym), so any BLAS works; a BLAS or runtime without the entry point is left alone.
// CHOLMOD's supernodal numeric factorization asks for 4 OpenMP threads in a num_threads
// clause (CHOLMOD_OMP_NUM_THREADS, fixed when it is built), which the OpenMP thread count does
// not override: one thread is only had by allowing no active parallel level.
// Spec: none of its own; serves the sparse solves of spec §3.4 (Poisson offset) and §7.
namespace shellmaps {

// The current BLAS thread count, or 0 when the BLAS offers no way to ask.
int blas_threads();

// Sets the BLAS thread count (>= 1); returns false when the BLAS offers no way to set it.
bool set_blas_threads(int threads);

// The calling thread's OpenMP thread count for its next parallel regions, or 0 without an
// OpenMP runtime in the process.
int openmp_threads();

// Sets it (>= 1); false without an OpenMP runtime.
bool set_openmp_threads(int threads);

// The OpenMP runtime's max-active-levels (0: every parallel region runs on the thread that
// meets it, whatever its num_threads clause), or -1 without an OpenMP runtime.
int openmp_max_active_levels();

// Sets it (>= 0); false without an OpenMP runtime.
bool set_openmp_max_active_levels(int levels);

// Sets both counts for the lifetime of the object and restores the previous ones after;
// with one thread, also no active OpenMP level (CHOLMOD's 4-thread regions run serially:
// on bunny 10k at 10% the barrier's 16 factorizations take 1.1 s instead of 2.6 s on 2 cores).
class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int threads)
      : previous_(blas_threads()), previous_omp_(openmp_threads()), previous_levels_(openmp_max_active_levels()) {
    if (threads > 0 && previous_ > 0 && threads != previous_) changed_ = set_blas_threads(threads);
    if (threads > 0 && previous_omp_ > 0 && threads != previous_omp_) changed_omp_ = set_openmp_threads(threads);
    if (threads == 1 && previous_levels_ > 0) changed_levels_ = set_openmp_max_active_levels(0);
  }
  ~ScopedBlasThreads() {
    if (changed_) set_blas_threads(previous_);
    if (changed_omp_) set_openmp_threads(previous_omp_);
    if (changed_levels_) set_openmp_max_active_levels(previous_levels_);
  }
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  int previous_, previous_omp_, previous_levels_;
  bool changed_ = false, changed_omp_ = false, changed_levels_ = false;
};

}  // namespace shellmaps
