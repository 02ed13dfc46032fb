#pragma once
// The thread counts of the solvers under CHOLMOD, set in code: the BLAS of its supernodal
// factorization (OpenBLAS through Debian's alternatives) and the OpenMP runtime CHOLMOD is
// built with. Their idle threads spin (sched_yield, OpenMP's spin-wait) between calls and
// compete with the project's own std::thread loops on a small machine. Looked up at run time
// (dlsym), so any BLAS works; a BLAS or runtime without the entry point is left alone.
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

// Sets both counts for the lifetime of the object and restores the previous ones after.
class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int threads) : previous_(blas_threads()), previous_omp_(openmp_threads()) {
    if (threads > 0 && previous_ > 0 && threads != previous_) changed_ = set_blas_threads(threads);
    if (threads > 0 && previous_omp_ > 0 && threads != previous_omp_) changed_omp_ = set_openmp_threads(threads);
  }
  ~ScopedBlasThreads() {
    if (changed_) set_blas_threads(previous_);
    if (changed_omp_) set_openmp_threads(previous_omp_);
  }
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  int previous_, previous_omp_;
  bool changed_ = false, changed_omp_ = false;
};

}  // namespace shellmaps
