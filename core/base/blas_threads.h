#pragma once
// The thread count of the BLAS that CHOLMOD's supernodal factorization calls (OpenBLAS through
// Debian's alternatives), set in code: OpenBLAS's idle threads spin (sched_yield) between calls
// and compete with the project's own std::thread loops on a small machine. Looked up at run
// time (dlsym), so any BLAS works; a BLAS without the entry point is left alone.
// Spec: none of its own; serves the sparse solves of spec §3.4 (Poisson offset) and §7.
namespace shellmaps {

// The current BLAS thread count, or 0 when the BLAS offers no way to ask.
int blas_threads();

// Sets the BLAS thread count (>= 1); returns false when the BLAS offers no way to set it.
bool set_blas_threads(int threads);

// Sets the count for the lifetime of the object and restores the previous one after.
class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int threads) : previous_(blas_threads()) {
    if (threads > 0 && previous_ > 0 && threads != previous_) changed_ = set_blas_threads(threads);
  }
  ~ScopedBlasThreads() {
    if (changed_) set_blas_threads(previous_);
  }
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  int previous_;
  bool changed_ = false;
};

}  // namespace shellmaps
