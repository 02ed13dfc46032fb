#include "core/solve/sparse_cholesky.h"

#include <mutex>
#include <string>

#include <cholmod.h>

#include "core/solve/cholmod_views.h"

namespace shellmaps {

namespace {
// METIS (under CHOLMOD's orderings) draws from one process-wide random generator it seeds per
// call: two orderings at once on two threads would interleave its draws and make the orderings,
// and the solves' rounding, depend on timing. One ordering at a time keeps them reproducible.
std::mutex& metis_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

static_assert(sizeof(SuiteSparse_long) == sizeof(std::int64_t), "CHOLMOD long must be 64-bit");

struct SparseCholesky::Impl {
  cholmod_common c;
  cholmod_factor* L = nullptr;
  Impl() {
    cholmod_l_start(&c);
    c.print = 0;                          // errors come back as Status, never printed
    c.error_handler = nullptr;
    c.supernodal = CHOLMOD_SUPERNODAL;    // supernodal L L^T
  }
  ~Impl() {
    if (L) cholmod_l_free_factor(&L, &c);
    cholmod_l_finish(&c);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
};

namespace {

// One line for a CHOLMOD failure: out of memory and too large said in words.
std::string cholmod_failure(const char* step, int status) {
  if (status == CHOLMOD_OUT_OF_MEMORY)
    return std::string("out of memory in the sparse Cholesky ") + step + " (the system is too large for this machine's memory)";
  if (status == CHOLMOD_TOO_LARGE)
    return std::string("the system is too large for the sparse Cholesky ") + step + " (integer overflow)";
  return std::string("CHOLMOD ") + step + " failed (status " + std::to_string(status) + ")";
}

// A CHOLMOD view of the stored triangle of A (no copy).
cholmod_sparse view(const SparseMatrixL& A, SparseCholesky::Triangle tri) {
  return cholmod_sparse_view(A, tri == SparseCholesky::Triangle::Upper ? 1 : -1);
}

Status check_shape(const SparseMatrixL& A) {
  if (A.rows() != A.cols())
    return Status::Error(StatusCode::InvalidArgument, "sparse Cholesky: matrix is " + std::to_string(A.rows()) +
                                                          " x " + std::to_string(A.cols()) + ", not square");
  if (!A.isCompressed())
    return Status::Error(StatusCode::InvalidArgument, "sparse Cholesky: matrix is not compressed");
  return Status::Success();
}

}  // namespace

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&& o) noexcept
    : impl_(std::move(o.impl_)),
      rows_(o.rows_),
      factorized_(o.factorized_),
      ordering_(o.ordering_),
      amalgamation_(o.amalgamation_) {
  o.rows_ = 0;
  o.factorized_ = false;
}
SparseCholesky& SparseCholesky::operator=(SparseCholesky&& o) noexcept {
  if (this != &o) {
    impl_ = std::move(o.impl_);
    rows_ = o.rows_;
    factorized_ = o.factorized_;
    ordering_ = o.ordering_;
    amalgamation_ = o.amalgamation_;
    o.rows_ = 0;
    o.factorized_ = false;
  }
  return *this;
}

void SparseCholesky::set_ordering(Ordering o) { ordering_ = o; }

bool SparseCholesky::analyzed() const { return impl_ && impl_->L != nullptr; }

double SparseCholesky::factor_nonzeros() const {
  if (!impl_ || !impl_->L || !factorized_) return 0;
  return impl_->c.lnz;
}

double SparseCholesky::factor_stored_entries() const {
  if (!impl_ || !impl_->L) return 0;
  return static_cast<double>(impl_->L->is_super ? impl_->L->xsize : impl_->L->nzmax);
}

namespace {
// CHOLMOD's relaxed amalgamation (cholmod_common nrelax / zrelax) for `a`.
void set_relaxation(cholmod_common& c, SparseCholesky::Amalgamation a) {
  const bool wide = a == SparseCholesky::Amalgamation::Wide;
  const size_t nrelax[3] = {wide ? 8u : 4u, wide ? 32u : 16u, wide ? 96u : 48u};
  const double zrelax[3] = {0.8, 0.1, 0.05};
  for (int i = 0; i < 3; ++i) {
    c.nrelax[i] = nrelax[i];
    c.zrelax[i] = zrelax[i];
  }
}
}  // namespace

Status SparseCholesky::analyze(const SparseMatrixL& A, Triangle tri) {
  if (!impl_) impl_ = std::make_unique<Impl>();
  Status s = check_shape(A);
  if (!s.ok()) return s;
  if (impl_->L) cholmod_l_free_factor(&impl_->L, &impl_->c);
  factorized_ = false;
  rows_ = A.rows();
  cholmod_common& c = impl_->c;
  if (ordering_ == Ordering::Auto) {
    c.nmethods = 0;
  } else {
    c.nmethods = 1;
    c.method[0].ordering = ordering_ == Ordering::AMD     ? CHOLMOD_AMD
                           : ordering_ == Ordering::METIS ? CHOLMOD_METIS
                                                          : CHOLMOD_NESDIS;
    c.postorder = 1;
  }
  set_relaxation(c, amalgamation_);
  cholmod_sparse a = view(A, tri);
  {
    const std::lock_guard<std::mutex> lock(metis_mutex());  // METIS seeds a process-wide generator
    impl_->L = cholmod_l_analyze(&a, &impl_->c);
  }
  if (!impl_->L || impl_->c.status < CHOLMOD_OK)
    return Status::Error(StatusCode::NumericalFailure,
                         cholmod_failure("analyze", impl_->c.status));
  return Status::Success();
}

Status SparseCholesky::analyze(const SparseMatrixL& A, Triangle tri, const std::vector<std::int64_t>& perm) {
  if (!impl_) impl_ = std::make_unique<Impl>();
  Status s = check_shape(A);
  if (!s.ok()) return s;
  if (static_cast<Eigen::Index>(perm.size()) != A.rows())
    return Status::Error(StatusCode::InvalidArgument, "sparse Cholesky: permutation has " +
                                                          std::to_string(perm.size()) + " entries for " +
                                                          std::to_string(A.rows()) + " columns");
  std::vector<char> seen(perm.size(), 0);
  for (std::int64_t p : perm) {
    if (p < 0 || p >= A.rows() || seen[p])
      return Status::Error(StatusCode::InvalidArgument, "sparse Cholesky: not a permutation (entry " +
                                                            std::to_string(p) + ")");
    seen[p] = 1;
  }
  if (impl_->L) cholmod_l_free_factor(&impl_->L, &impl_->c);
  factorized_ = false;
  rows_ = A.rows();
  cholmod_common& c = impl_->c;
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_GIVEN;
  c.postorder = 1;
  set_relaxation(c, amalgamation_);
  cholmod_sparse a = view(A, tri);
  impl_->L = cholmod_l_analyze_p(&a, const_cast<SuiteSparse_long*>(reinterpret_cast<const SuiteSparse_long*>(perm.data())),
                                 nullptr, 0, &c);
  if (!impl_->L || c.status < CHOLMOD_OK)
    return Status::Error(StatusCode::NumericalFailure, cholmod_failure("analyze", c.status));
  return Status::Success();
}

Status SparseCholesky::metis_ordering(const SparseMatrixL& A, Triangle tri, std::vector<std::int64_t>& perm) {
  Status s = check_shape(A);
  if (!s.ok()) return s;
  Impl impl;
  cholmod_sparse a = view(A, tri);
  perm.assign(static_cast<size_t>(A.rows()), 0);
  bool ordered;
  {
    const std::lock_guard<std::mutex> lock(metis_mutex());
    ordered = cholmod_l_metis(&a, nullptr, 0, 1, reinterpret_cast<SuiteSparse_long*>(perm.data()), &impl.c);
  }
  if (!ordered)
    return Status::Error(StatusCode::NumericalFailure, "METIS ordering failed (status " +
                                                           std::to_string(impl.c.status) + ")");
  return Status::Success();
}

Status SparseCholesky::factorize(const SparseMatrixL& A, Triangle tri) {
  if (!analyzed()) return Status::Error(StatusCode::InvalidArgument, "sparse Cholesky: factorize before analyze");
  Status s = check_shape(A);
  if (!s.ok()) return s;
  if (A.rows() != rows_)
    return Status::Error(StatusCode::InvalidArgument, "sparse Cholesky: matrix size " + std::to_string(A.rows()) +
                                                          " differs from the analyzed " + std::to_string(rows_));
  factorized_ = false;
  cholmod_sparse a = view(A, tri);
  const int ok = cholmod_l_factorize(&a, impl_->L, &impl_->c);
  if (impl_->c.status == CHOLMOD_OUT_OF_MEMORY || impl_->c.status == CHOLMOD_TOO_LARGE)
    return Status::Error(StatusCode::NumericalFailure, cholmod_failure("factorize", impl_->c.status));
  if (!ok || impl_->c.status == CHOLMOD_NOT_POSDEF || impl_->L->minor < impl_->L->n) {
    const long col = impl_->L ? static_cast<long>(impl_->L->minor) : -1;
    Status e = Status::Error(StatusCode::NumericalFailure,
                             impl_->c.status == CHOLMOD_NOT_POSDEF || (impl_->L && impl_->L->minor < impl_->L->n)
                                 ? "matrix is not positive definite (CHOLMOD stopped at column " +
                                       std::to_string(col) + ")"
                                 : cholmod_failure("factorize", impl_->c.status));
    if (col >= 0 && col < rows_) e.at_vertex(static_cast<int>(col));
    return e;
  }
  factorized_ = true;
  return Status::Success();
}

Status SparseCholesky::compute(const SparseMatrixL& A, Triangle tri) {
  Status s = analyze(A, tri);
  return s.ok() ? factorize(A, tri) : s;
}

Status SparseCholesky::analyze(const Eigen::SparseMatrix<double>& A, Triangle tri) {
  SparseMatrixL B = A.cast<double>();
  B.makeCompressed();
  return analyze(B, tri);
}
Status SparseCholesky::factorize(const Eigen::SparseMatrix<double>& A, Triangle tri) {
  SparseMatrixL B = A.cast<double>();
  B.makeCompressed();
  return factorize(B, tri);
}
Status SparseCholesky::compute(const Eigen::SparseMatrix<double>& A, Triangle tri) {
  SparseMatrixL B = A.cast<double>();
  B.makeCompressed();
  return compute(B, tri);
}

Status SparseCholesky::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const {
  if (!factorized_) return Status::Error(StatusCode::InvalidArgument, "sparse Cholesky: solve before factorize");
  if (B.rows() != rows_)
    return Status::Error(StatusCode::InvalidArgument, "sparse Cholesky: right-hand side has " +
                                                          std::to_string(B.rows()) + " rows, expected " +
                                                          std::to_string(rows_));
  if (B.cols() == 0) {
    X.resize(rows_, 0);
    return Status::Success();
  }
  cholmod_dense b = cholmod_dense_view(B);
  cholmod_dense* x = cholmod_l_solve(CHOLMOD_A, impl_->L, &b, &impl_->c);
  if (!x) return Status::Error(StatusCode::NumericalFailure, cholmod_failure("solve", impl_->c.status));
  X = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x->x), B.rows(), B.cols());
  cholmod_l_free_dense(&x, &impl_->c);
  return Status::Success();
}

}  // namespace shellmaps
